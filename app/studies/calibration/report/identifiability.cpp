#include "app/studies/calibration/report/identifiability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace triax::studies::calibration {

using json = nlohmann::json;

namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

json jnum(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

std::string fmtg(double v, int digits = 4) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// Where |y + j d|^2 <= cap: the two roots in d of a quadratic (d unbounded on a side where
// j cannot reach the cap within any move the bounds allow).
void quadratic_range(const Eigen::VectorXd& y, const Eigen::VectorXd& j, double cap, double* lo,
                     double* hi) {
  const double a = j.squaredNorm(), b = j.dot(y), c = y.squaredNorm();
  // Moving across the whole unit range changes the objective by less than 1e-9 of the cap:
  // the targets do not see this parameter (or this combination) at all.
  if (a <= 1e-9 * std::max(cap, 1e-12)) {
    *lo = -kUnbounded;
    *hi = kUnbounded;
    return;
  }
  const double disc = std::max(b * b - a * (c - cap), 0.0);
  *lo = (-b - std::sqrt(disc)) / a;
  *hi = (-b + std::sqrt(disc)) / a;
}

// min |y + A d|^2 over lo <= d <= hi (a convex quadratic in a box: coordinate descent from
// d = 0, which is feasible).
double box_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& y,
                         const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(A.cols());
  Eigen::VectorXd e = y;
  for (int sweep = 0; sweep < 5000; ++sweep) {
    double moved = 0;
    for (Eigen::Index k = 0; k < A.cols(); ++k) {
      const double a = A.col(k).squaredNorm();
      if (a <= 0) continue;
      const double next = std::clamp(d[k] - A.col(k).dot(e) / a, lo[k], hi[k]);
      e += A.col(k) * (next - d[k]);
      moved = std::max(moved, std::abs(next - d[k]));
      d[k] = next;
    }
    if (moved < 1e-13) break;
  }
  return e.squaredNorm();
}

// The profile range of parameter p: the moves of p from the result for which the others,
// re-fitted within their bounds, keep |r + J du|^2 <= cap; clipped to p's own bounds.
void profile_range(const Eigen::MatrixXd& J, const Eigen::VectorXd& r, double cap,
                   const std::vector<double>& u, Eigen::Index p, double* lo, double* hi) {
  const Eigen::Index n = J.cols();
  Eigen::MatrixXd others(J.rows(), n - 1);
  Eigen::VectorXd olo(n - 1), ohi(n - 1);
  for (Eigen::Index q = 0, c = 0; q < n; ++q)
    if (q != p) {
      others.col(c) = J.col(q);
      olo[c] = -u[q];
      ohi[c] = 1 - u[q];
      ++c;
    }
  auto F = [&](double dp) {
    const Eigen::VectorXd y = r + J.col(p) * dp;
    return n > 1 ? box_least_squares(others, y, olo, ohi) : y.squaredNorm();
  };
  // F is convex and F(0) <= cap: bisection towards each bound.
  auto edge = [&](double bound) {
    if (F(bound) <= cap) return bound;
    double in = 0, out = bound;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (in + out);
      (F(mid) <= cap ? in : out) = mid;
    }
    return in;
  };
  *lo = edge(-u[p]);
  *hi = edge(1 - u[p]);
}

}  // namespace

Identifiability analyse_identifiability(const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                                        double weight_sum, const std::vector<double>& u) {
  Identifiability id;
  const Eigen::Index n = J.cols();
  id.terms = static_cast<int>(J.rows());
  if (J.rows() == 0 || n == 0 || weight_sum <= 0 || !J.allFinite() || !r.allFinite()) {
    id.why = "no complete Jacobian";
    return id;
  }
  id.valid = true;
  id.objective = r.squaredNorm() / weight_sum;
  id.limit = std::max(1.0, 2 * id.objective);
  const double cap = id.limit * weight_sum;  // on |r + J du|^2
  const double rise = (id.limit - id.objective) * weight_sum;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  for (Eigen::Index k = 0; k < n; ++k) {
    IdentifiedDirection d;
    d.singular_value = k < s.size() ? s[k] : 0.0;
    d.loading = svd.matrixV().col(k);
    Eigen::Index big = 0;
    d.loading.cwiseAbs().maxCoeff(&big);
    if (d.loading[big] < 0) d.loading = -d.loading;
    d.half_width = d.singular_value > 0 ? std::sqrt(rise) / d.singular_value : kUnbounded;
    d.pinned = d.half_width < 0.5;
    id.directions.push_back(d);
  }
  for (Eigen::Index p = 0; p < n; ++p) {
    ParameterRange pr;
    quadratic_range(r, J.col(p), cap, &pr.alone_lo, &pr.alone_hi);
    std::vector<double> uu(u.begin(), u.end());
    uu.resize(n, 0.5);
    profile_range(J, r, cap, uu, p, &pr.profile_lo, &pr.profile_hi);
    const double at = p < Eigen::Index(u.size()) ? u[p] : 0.5;
    const bool below = at + pr.profile_lo > 1e-9, above = at + pr.profile_hi < 1 - 1e-9;
    pr.verdict = below && above ? "pinned"
                 : below        ? "pinned below"
                 : above        ? "pinned above"
                                : "free";
    id.parameters.push_back(pr);
  }
  return id;
}

Identifiability identifiability_from_sensitivity(const Objective& objective,
                                                 const SensitivityRuns& runs) {
  const Candidate& c = runs.centre;
  const size_t n = runs.minus.size();
  Identifiability bad;
  if (!c.ok || c.r.size() != Eigen::Index(objective.size())) {
    bad.why = "the sensitivity centre did not complete";
    return bad;
  }
  // Per parameter the two points of its difference quotient (the centre when at a bound).
  std::vector<const Candidate*> lo(n), hi(n);
  for (size_t p = 0; p < n; ++p) {
    lo[p] = runs.minus[p].id >= 0 && runs.minus[p].ok ? &runs.minus[p] : &c;
    hi[p] = runs.plus[p].id >= 0 && runs.plus[p].ok ? &runs.plus[p] : &c;
    if (lo[p] == hi[p] || hi[p]->u[p] == lo[p]->u[p]) {
      bad.why = "no completed move of parameter " + std::to_string(p);
      return bad;
    }
  }
  std::vector<int> rows;
  double wsum = 0;
  for (size_t s = 0; s < objective.size(); ++s) {
    bool all = std::isfinite(c.r[s]);
    for (size_t p = 0; p < n && all; ++p)
      all = std::isfinite(lo[p]->r[s]) && std::isfinite(hi[p]->r[s]);
    if (!all) continue;
    rows.push_back(int(s));
    wsum += objective.terms()[s].weight;
  }
  Eigen::MatrixXd J(rows.size(), n);
  Eigen::VectorXd r(rows.size());
  for (size_t a = 0; a < rows.size(); ++a) {
    r[a] = c.r[rows[a]];
    for (size_t p = 0; p < n; ++p)
      J(a, p) = (hi[p]->r[rows[a]] - lo[p]->r[rows[a]]) / (hi[p]->u[p] - lo[p]->u[p]);
  }
  return analyse_identifiability(J, r, wsum, c.u);
}

json identifiability_json(const Identifiability& id, const ParameterSpace& space,
                          const std::vector<double>& u, const std::string& level) {
  json j;
  if (!id.valid) {
    j["valid"] = false;
    j["why"] = id.why;
    return j;
  }
  j["valid"] = true;
  j["level"] = level;
  j["method"] =
      "linearised: SVD of the Jacobian of the normalised residuals (terms in their tolerances, "
      "weighted) on the free parameters in unit coordinates, from the sensitivity runs' "
      "central differences";
  j["terms"] = id.terms;
  j["objective"] = id.objective;
  j["objective_limit"] = id.limit;
  json dirs = json::array();
  for (const IdentifiedDirection& d : id.directions) {
    json load = json::object();
    for (size_t p = 0; p < space.size(); ++p) load[space.params()[p].name] = d.loading[p];
    dirs.push_back({{"singular_value", d.singular_value},
                    {"loadings", load},
                    {"half_width_unit", jnum(d.half_width)},
                    {"pinned", d.pinned}});
  }
  j["directions"] = dirs;
  json params = json::array();
  json pinned = json::array(), free = json::array();
  for (size_t p = 0; p < space.size() && p < id.parameters.size(); ++p) {
    const ParameterRange& pr = id.parameters[p];
    auto value = [&](double du) {
      std::vector<double> v = u;
      v[p] = std::clamp(u[p] + du, 0.0, 1.0);
      return space.from_unit(v)[p];
    };
    const std::string& name = space.params()[p].name;
    params.push_back({{"name", name},
                      {"key", space.params()[p].key},
                      {"verdict", pr.verdict},
                      {"value", space.from_unit(u)[p]},
                      {"alone", {value(pr.alone_lo), value(pr.alone_hi)}},
                      {"others_refitted", {value(pr.profile_lo), value(pr.profile_hi)}},
                      {"alone_unit", {jnum(pr.alone_lo), jnum(pr.alone_hi)}},
                      {"others_refitted_unit", {jnum(pr.profile_lo), jnum(pr.profile_hi)}}});
    (pr.verdict == "free" ? free : pinned).push_back(name);
  }
  j["parameters"] = params;
  j["pinned"] = pinned;
  j["free"] = free;
  return j;
}

std::vector<std::string> identifiability_lines(const Identifiability& id,
                                               const ParameterSpace& space,
                                               const std::vector<double>& u) {
  std::vector<std::string> out;
  if (!id.valid) {
    out.push_back("identifiability: not computed (" + id.why + ")");
    return out;
  }
  out.push_back("identifiability (linearised at the result, objective " + fmtg(id.objective) +
                ", limit " + fmtg(id.limit) + "):");
  for (const IdentifiedDirection& d : id.directions) {
    std::string combo;
    for (size_t p = 0; p < space.size(); ++p)
      if (std::abs(d.loading[p]) >= 0.2)
        combo += (combo.empty()      ? ""
                  : d.loading[p] < 0 ? " - "
                                     : " + ") +
                 fmtg(combo.empty() ? d.loading[p] : std::abs(d.loading[p]), 2) + " " +
                 space.params()[p].name;
    out.push_back("  " + std::string(d.pinned ? "pinned" : "free  ") + "  sigma " +
                  fmtg(d.singular_value, 3) + "  " + combo);
  }
  for (size_t p = 0; p < space.size() && p < id.parameters.size(); ++p) {
    const ParameterRange& pr = id.parameters[p];
    auto value = [&](double du) {
      std::vector<double> v = u;
      v[p] = std::clamp(u[p] + du, 0.0, 1.0);
      return fmtg(space.from_unit(v)[p]);
    };
    out.push_back("  " + space.params()[p].name + ": " + pr.verdict + ", within tolerance " +
                  value(pr.alone_lo) + " .. " + value(pr.alone_hi) + " alone, " +
                  value(pr.profile_lo) + " .. " + value(pr.profile_hi) +
                  " with the others refitted");
  }
  return out;
}

}  // namespace triax::studies::calibration
