// A surrogate of the residual vector over the unit box, fitted to every candidate a level
// has measured: each error term on its own, by weighted least squares around a centre
// (Gaussian weights of the distance, so the model is local where the data are dense and
// global where they are not), on the basis 1, (u - c)_j and, with enough points, (u - c)_j^2.
// A regression, not an interpolant: DEM residuals are noisy (a screen sample's phi moves by
// tenths of a degree between neighbouring sets), and a model through every point would
// chase that noise.
#pragma once
#include <Eigen/Dense>
#include <vector>

namespace triax::studies::calibration {

struct ResidualSample {
  Eigen::VectorXd u;  // unit coordinates
  Eigen::VectorXd r;  // residual per term (NaN: not measured; that term skips the point)
};

class ResidualModel {
 public:
  ResidualModel() = default;
  // Fits every term of `terms` (indices into the residual vector) around `centre`; `radius`
  // is the weights' length scale in unit coordinates.
  ResidualModel(const std::vector<ResidualSample>& data, const std::vector<int>& terms,
                const Eigen::VectorXd& centre, double radius);

  // The modelled residual of each term (in the order of `terms`) and its Jacobian.
  Eigen::VectorXd value(const Eigen::VectorXd& u) const;
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& u) const;
  // Sum of squares of the modelled residuals.
  double sum_of_squares(const Eigen::VectorXd& u) const { return value(u).squaredNorm(); }
  // Adds a per-term correction model (the discrepancy between two levels): value + d(u).
  void add(const ResidualModel& d);
  bool empty() const { return coef_.rows() == 0; }
  size_t terms() const { return size_t(coef_.rows()); }

 private:
  Eigen::VectorXd basis(const Eigen::VectorXd& u) const;
  Eigen::MatrixXd basis_gradient(const Eigen::VectorXd& u) const;  // basis x dims
  Eigen::VectorXd centre_;
  Eigen::MatrixXd coef_;  // terms x basis
  int order_ = 0;         // 0 constant, 1 linear, 2 with the squares
  std::vector<ResidualModel> corrections_;
};

// Minimises the modelled sum of squares over the box [lo, hi] by projected
// Levenberg-Marquardt from each start; returns the best point found.
Eigen::VectorXd minimise_in_box(const ResidualModel& m, const Eigen::VectorXd& lo,
                                const Eigen::VectorXd& hi,
                                const std::vector<Eigen::VectorXd>& starts);

}  // namespace triax::studies::calibration
