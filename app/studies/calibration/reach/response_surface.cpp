#include "app/studies/calibration/reach/response_surface.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace triax::studies::calibration {

namespace {
size_t terms(ResponseSurface::Kind k, size_t d) {
  switch (k) {
    case ResponseSurface::Kind::Linear:
      return d + 1;
    case ResponseSurface::Kind::LinearSquares:
      return 2 * d + 1;
    case ResponseSurface::Kind::Quadratic:
      return (d + 1) * (d + 2) / 2;
    case ResponseSurface::Kind::None:
      return 0;
  }
  return 0;
}
}  // namespace

Eigen::VectorXd ResponseSurface::basis(Kind k, const std::vector<double>& u) {
  const size_t d = u.size();
  Eigen::VectorXd b(terms(k, d));
  size_t i = 0;
  b[i++] = 1;
  // Centred coordinates keep the normal equations well conditioned.
  for (size_t a = 0; a < d; ++a) b[i++] = u[a] - 0.5;
  if (k == Kind::LinearSquares)
    for (size_t a = 0; a < d; ++a) b[i++] = (u[a] - 0.5) * (u[a] - 0.5);
  if (k == Kind::Quadratic)
    for (size_t a = 0; a < d; ++a)
      for (size_t c = a; c < d; ++c) b[i++] = (u[a] - 0.5) * (u[c] - 0.5);
  return b;
}

const char* ResponseSurface::kind_name() const {
  switch (kind_) {
    case Kind::None:
      return "none";
    case Kind::Linear:
      return "linear";
    case Kind::LinearSquares:
      return "linear+squares";
    case Kind::Quadratic:
      return "quadratic";
  }
  return "?";
}

ResponseSurface ResponseSurface::fit(const std::vector<std::vector<double>>& u,
                                     const std::vector<double>& y) {
  ResponseSurface s;
  std::vector<size_t> use;
  for (size_t i = 0; i < u.size() && i < y.size(); ++i)
    if (std::isfinite(y[i])) use.push_back(i);
  if (use.empty()) return s;
  const size_t d = u[use[0]].size(), n = use.size();
  s.points_ = n;
  Kind k = Kind::None;
  if (n >= 2 * terms(Kind::Quadratic, d))
    k = Kind::Quadratic;
  else if (d > 1 && n >= 2 * terms(Kind::LinearSquares, d))
    k = Kind::LinearSquares;
  else if (n >= terms(Kind::Linear, d) + 2)
    k = Kind::Linear;
  if (k == Kind::None) return s;
  const size_t m = terms(k, d);
  Eigen::MatrixXd X(n, m);
  Eigen::VectorXd Y(n);
  for (size_t i = 0; i < n; ++i) {
    X.row(i) = basis(k, u[use[i]]).transpose();
    Y[i] = y[use[i]];
  }
  // A tiny ridge: a design of distinct Latin-hypercube bins is never singular, but a
  // design whose tests partly failed can be.
  const Eigen::MatrixXd A = X.transpose() * X + 1e-10 * Eigen::MatrixXd::Identity(m, m);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
  s.coef_ = ldlt.solve(X.transpose() * Y);
  const Eigen::MatrixXd Ainv_Xt = ldlt.solve(X.transpose());
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    const double h = X.row(i).dot(Ainv_Xt.col(i));
    const double r = Y[i] - X.row(i).dot(s.coef_);
    const double loo = h < 1 - 1e-9 ? r / (1 - h) : std::numeric_limits<double>::infinity();
    sum += loo * loo;
  }
  s.kind_ = k;
  s.loo_rms_ = std::sqrt(sum / double(n));
  return s;
}

double ResponseSurface::predict(const std::vector<double>& u) const {
  if (!usable()) return std::numeric_limits<double>::quiet_NaN();
  return basis(kind_, u).dot(coef_);
}

std::vector<std::vector<double>> halton_points(size_t n, size_t dims) {
  static const unsigned primes[] = {2,  3,  5,  7,  11, 13, 17, 19, 23, 29, 31,
                                    37, 41, 43, 47, 53, 59, 61, 67, 71, 73};
  if (dims > std::size(primes)) throw std::invalid_argument("halton_points: at most 21 dimensions");
  std::vector<std::vector<double>> out(n, std::vector<double>(dims));
  for (size_t i = 0; i < n; ++i)
    for (size_t a = 0; a < dims; ++a) {
      const unsigned b = primes[a];
      double f = 1, r = 0;
      for (size_t k = i + 20; k > 0; k /= b) {
        f /= b;
        r += f * double(k % b);
      }
      out[i][a] = r;
    }
  return out;
}

}  // namespace triax::studies::calibration
