#include "app/studies/calibration/search/residual_model.hpp"

#include <algorithm>
#include <cmath>

namespace triax::studies::calibration {

Eigen::VectorXd ResidualModel::basis(const Eigen::VectorXd& u) const {
  const Eigen::Index n = centre_.size();
  const Eigen::VectorXd d = u - centre_;
  Eigen::VectorXd b(1 + (order_ >= 1 ? n : 0) + (order_ >= 2 ? n : 0));
  b[0] = 1;
  if (order_ >= 1) b.segment(1, n) = d;
  if (order_ >= 2) b.segment(1 + n, n) = d.cwiseProduct(d);
  return b;
}

Eigen::MatrixXd ResidualModel::basis_gradient(const Eigen::VectorXd& u) const {
  const Eigen::Index n = centre_.size();
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(basis(u).size(), n);
  if (order_ >= 1) g.block(1, 0, n, n).setIdentity();
  if (order_ >= 2)
    for (Eigen::Index j = 0; j < n; ++j) g(1 + n + j, j) = 2 * (u[j] - centre_[j]);
  return g;
}

ResidualModel::ResidualModel(const std::vector<ResidualSample>& data, const std::vector<int>& terms,
                             const Eigen::VectorXd& centre, double radius)
    : centre_(centre) {
  const Eigen::Index n = centre.size();
  // The fewest points any term has decides the order for all (one basis for every term).
  size_t fewest = data.size();
  for (int t : terms) {
    size_t k = 0;
    for (const ResidualSample& s : data)
      if (std::isfinite(s.r[t])) ++k;
    fewest = std::min(fewest, k);
  }
  // Enough points over the unknowns for a regression: 2n + 1 unknowns need 2n + 3.
  order_ = fewest >= size_t(2 * n + 3) ? 2 : fewest >= size_t(n + 2) ? 1 : 0;
  const Eigen::Index nb = basis(centre).size();
  coef_ = Eigen::MatrixXd::Zero(Eigen::Index(terms.size()), nb);
  for (size_t k = 0; k < terms.size(); ++k) {
    const int t = terms[k];
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nb, nb);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nb);
    double wsum = 0;
    for (const ResidualSample& s : data) {
      if (!std::isfinite(s.r[t])) continue;
      const double d = (s.u - centre).norm() / radius;
      // A floor keeps far points in: they steady the fit where the local ones are few.
      const double w = std::max(std::exp(-d * d), 1e-3);
      const Eigen::VectorXd b = basis(s.u);
      A += w * b * b.transpose();
      rhs += w * s.r[t] * b;
      wsum += w;
    }
    if (wsum == 0) continue;
    // Ridge on the slopes and (stronger) on the curvatures: a sparse design must not give a
    // wild quadratic.
    for (Eigen::Index j = 1; j < nb; ++j) A(j, j) += wsum * (j <= n ? 1e-6 : 1e-3);
    coef_.row(Eigen::Index(k)) = A.ldlt().solve(rhs).transpose();
    if (!coef_.row(Eigen::Index(k)).allFinite()) coef_.row(Eigen::Index(k)).setZero();
  }
}

Eigen::VectorXd ResidualModel::value(const Eigen::VectorXd& u) const {
  Eigen::VectorXd v = coef_ * basis(u);
  for (const ResidualModel& c : corrections_) v += c.value(u);
  return v;
}

Eigen::MatrixXd ResidualModel::jacobian(const Eigen::VectorXd& u) const {
  Eigen::MatrixXd J = coef_ * basis_gradient(u);
  for (const ResidualModel& c : corrections_) J += c.jacobian(u);
  return J;
}

void ResidualModel::add(const ResidualModel& d) {
  corrections_.push_back(d);
}

Eigen::VectorXd minimise_in_box(const ResidualModel& m, const Eigen::VectorXd& lo,
                                const Eigen::VectorXd& hi,
                                const std::vector<Eigen::VectorXd>& starts) {
  Eigen::VectorXd best = starts.front().cwiseMax(lo).cwiseMin(hi);
  double fbest = m.sum_of_squares(best);
  for (const Eigen::VectorXd& s : starts) {
    Eigen::VectorXd u = s.cwiseMax(lo).cwiseMin(hi);
    double f = m.sum_of_squares(u), mu = 1e-3;
    for (int it = 0; it < 60; ++it) {
      const Eigen::VectorXd r = m.value(u);
      const Eigen::MatrixXd J = m.jacobian(u);
      Eigen::MatrixXd A = J.transpose() * J;
      const Eigen::VectorXd g = J.transpose() * r;
      const double scale = std::max(A.diagonal().maxCoeff(), 1e-12);
      for (Eigen::Index d = 0; d < A.rows(); ++d) A(d, d) += mu * scale;
      const Eigen::VectorXd step = -A.ldlt().solve(g);
      if (!step.allFinite()) break;
      const Eigen::VectorXd v = (u + step).cwiseMax(lo).cwiseMin(hi);
      const double fv = m.sum_of_squares(v);
      if (fv < f) {
        const double moved = (v - u).cwiseAbs().maxCoeff();
        u = v;
        f = fv;
        mu = std::max(mu / 4, 1e-9);
        if (moved < 1e-7) break;
      } else {
        mu *= 8;
        if (mu > 1e8) break;
      }
    }
    if (f < fbest) {
      fbest = f;
      best = u;
    }
  }
  return best;
}

}  // namespace triax::studies::calibration
