#include "app/studies/calibration/search/reach_carry.hpp"

#include <algorithm>
#include <cmath>

namespace triax::studies::calibration {

namespace {
std::vector<double> clamped(std::vector<double> u) {
  for (double& v : u) v = std::clamp(v, 0.0, 1.0);
  return u;
}
}  // namespace

double max_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (size_t p = 0; p < a.size() && p < b.size(); ++p) d = std::max(d, std::abs(a[p] - b[p]));
  return d;
}

void rescore(const Objective& obj, Candidate& c, bool elastic, bool ok) {
  const std::vector<Measure> all = measures_at(elastic);
  c.objective = ok ? obj.value(c.r, all, elastic, &ok) : kInf;
  c.ok = ok;
  if (!ok) c.objective = kInf;
  c.max_term = kNan;
  for (size_t k = 0; k < obj.size(); ++k)
    if (obj.counts(k, all, elastic) && std::isfinite(c.r[Eigen::Index(k)]))
      c.max_term = std::isnan(c.max_term) ? std::abs(c.r[Eigen::Index(k)])
                                          : std::max(c.max_term, std::abs(c.r[Eigen::Index(k)]));
}

Eigen::VectorXd ReachCarry::masked(Eigen::VectorXd v) const {
  for (Eigen::Index k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k]) || (!rows_.empty() && !rows_[size_t(k)])) v[k] = 0;
  return v;
}

void ReachCarry::set(const Eigen::MatrixXd& jacobian, double reach, const Objective& objective,
                     Candidate* centre, bool elastic) {
  if (centre && centre->ok && jacobian_.rows() == jacobian.rows() &&
      jacobian_.cols() == jacobian.cols()) {
    if (const auto it = steps_.find(clamped(centre->u)); it != steps_.end()) {
      centre->r += masked((jacobian - jacobian_) * it->second);
      rescore(objective, *centre, elastic, true);
    }
  }
  jacobian_ = jacobian;
  reach_ = reach;
}

std::vector<double> ReachCarry::from(SearchProblem& inner, const Level& L,
                                     const std::vector<double>& u0, Eigen::VectorXd& carry) {
  const std::vector<double> u = clamped(u0);
  if (jacobian_.rows() != Eigen::Index(inner.objective().size()) ||
      jacobian_.cols() != Eigen::Index(u.size()))
    return {};
  std::vector<double> at = inner.nearest_in_reach(L, u);
  if (at.size() != u.size() || max_distance(at, u) > reach_ || !inner.reaches(L, at)) return {};
  Eigen::VectorXd d(Eigen::Index(u.size()));
  for (size_t p = 0; p < u.size(); ++p) d[Eigen::Index(p)] = u[p] - at[p];
  carry = masked(jacobian_ * d);
  steps_[u] = d;
  ++carried_;
  return at;
}

std::vector<Candidate> CarriedProblem::evaluate(const std::string& phase, const Level& L,
                                                const std::vector<std::vector<double>>& us) {
  if (&L != &level_) return inner_.evaluate(phase, L, us);
  std::vector<std::vector<double>> pts = us;
  std::vector<Eigen::VectorXd> carry(us.size());
  for (size_t k = 0; k < us.size(); ++k) {
    if (inner_.reaches(L, us[k])) continue;
    const std::vector<double> at = carry_.from(inner_, L, us[k], carry[k]);
    if (at.empty()) continue;  // to the wrapped problem as it is: the level above
    inner_.log()(
        "%s: a point out of the %s sample's reach; measured on the nearest %s sample there is "
        "(%.3g away in unit coordinates) and carried along the Jacobian",
        phase.c_str(), L.name.c_str(), L.name.c_str(), max_distance(at, us[k]));
    pts[k] = at;
  }
  std::vector<Candidate> out = inner_.evaluate(phase, L, pts);
  for (size_t k = 0; k < out.size(); ++k) {
    if (carry[k].size() != out[k].r.size() || out[k].level != L.name) continue;
    // The point asked for, with the residuals carried there; its id, tests and x stay those
    // of the candidate measured (the tables list what was run).
    out[k].u = clamped(us[k]);
    out[k].r += carry[k];
    rescore(inner_.objective(), out[k], L.elastic, out[k].ok);
  }
  return out;
}

}  // namespace triax::studies::calibration
