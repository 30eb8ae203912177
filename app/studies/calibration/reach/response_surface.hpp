// A cheap surrogate of one measure over a design, in unit coordinates: a least-squares
// polynomial (full quadratic when the design has at least twice its terms, else linear
// plus squares, else linear), with its leave-one-out error so a caller knows whether to
// trust it. It only interpolates a design that spans the unit cube; the reach evaluates it
// inside the bounds (halton_points), never outside.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace triax::studies::calibration {

class ResponseSurface {
 public:
  enum class Kind { None, Linear, LinearSquares, Quadratic };
  // Fits y(u) over the points with a finite y. Kind::None when there are too few of them
  // (fewer than the linear model's terms + 2).
  static ResponseSurface fit(const std::vector<std::vector<double>>& u,
                             const std::vector<double>& y);

  Kind kind() const { return kind_; }
  const char* kind_name() const;  // "none", "linear", "linear+squares", "quadratic"
  bool usable() const { return kind_ != Kind::None; }
  double predict(const std::vector<double>& u) const;  // NaN when not usable
  // Root mean square of the leave-one-out residuals (the model refitted without each point,
  // from the hat matrix), in y's units; NaN when not usable.
  double loo_rms() const { return loo_rms_; }
  size_t points() const { return points_; }

 private:
  static Eigen::VectorXd basis(Kind k, const std::vector<double>& u);
  Kind kind_ = Kind::None;
  Eigen::VectorXd coef_;
  double loo_rms_ = 0;
  size_t points_ = 0;
};

// n points of a Halton sequence in [0, 1]^dims (the first primes as bases, the first 20
// terms skipped): dense, deterministic, evenly spread, cheap for any n.
std::vector<std::vector<double>> halton_points(size_t n, size_t dims);

}  // namespace triax::studies::calibration
