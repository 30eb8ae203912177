#include "app/studies/calibration/search/blended_level.hpp"

#include <algorithm>
#include <cmath>

namespace triax::studies::calibration {

bool elastic_term(const ErrorTerm& t) {
  return t.curve < 0 && (t.m == Measure::E || t.m == Measure::Nu);
}

namespace {
// The rows a blended point's carry moves: the strength terms (E and nu are the full
// sample's own).
std::vector<bool> strength_rows(const Objective& obj) {
  std::vector<bool> rows(obj.size());
  for (size_t k = 0; k < obj.size(); ++k) rows[k] = !elastic_term(obj.terms()[k]);
  return rows;
}
}  // namespace

BlendedProblem::BlendedProblem(SearchProblem& inner, const Level& elastic, const Level& strength)
    : ForwardingProblem(inner),
      elastic_(elastic),
      strength_(strength),
      carry_(strength_rows(inner.objective())) {
  blend_.name = strength.name + "+" + elastic.name;
  blend_.elastic = false;
  blend_.full = false;
  blend_.sample_name = strength.sample_name;
}

Candidate BlendedProblem::merge(const Candidate& e, const Candidate& s,
                                const Eigen::VectorXd& carry) const {
  const Objective& obj = inner_.objective();
  Candidate c = s;
  c.u = e.u;
  c.x = e.x;
  if (carry.size() == c.r.size()) c.r += carry;
  // A strength part the screen could not grow ran on the full sample: no screen bias there.
  c.level = s.full ? s.level : blend_.name;
  c.full = false;
  c.elastic = false;
  for (size_t k = 0; k < obj.size(); ++k)
    if (elastic_term(obj.terms()[k])) c.r[Eigen::Index(k)] = e.r[Eigen::Index(k)];
  rescore(obj, c, false, e.ok && s.ok);
  c.elapsed = std::max(e.elapsed, s.elapsed);
  return c;
}

std::vector<Candidate> BlendedProblem::evaluate_levels(const std::string& phase,
                                                       const std::vector<const Level*>& levels,
                                                       const std::vector<std::vector<double>>& us) {
  // Every blended point becomes its two parts; the rest pass through; one batch for all.
  std::vector<const Level*> asked;
  std::vector<std::vector<double>> pts;
  std::vector<std::pair<size_t, size_t>> slot(us.size());  // (first part, second part or npos)
  constexpr size_t none = static_cast<size_t>(-1);
  std::vector<bool> refused(us.size(), false);
  std::vector<Eigen::VectorXd> carry(us.size());
  for (size_t k = 0; k < us.size(); ++k) {
    std::vector<double> at = us[k];  // where the strength part is measured
    if (levels[k] == &blend_ && !inner_.reaches(strength_, us[k])) {
      at = carry_.from(inner_, strength_, us[k], carry[k]);
      if (at.empty()) {
        refused[k] = true;
        inner_.log()("%s: a blended point out of the %s sample's reach; refused, not run",
                     phase.c_str(), strength_.name.c_str());
        continue;
      }
      inner_.log()(
          "%s: a blended point out of the %s sample's reach; its strength part measured on "
          "the nearest %s sample there is (%.3g away in unit coordinates) and carried along "
          "the Jacobian",
          phase.c_str(), strength_.name.c_str(), strength_.name.c_str(), max_distance(at, us[k]));
    }
    if (levels[k] == &blend_) {
      slot[k] = {asked.size(), asked.size() + 1};
      asked.push_back(&elastic_);
      asked.push_back(&strength_);
      pts.push_back(us[k]);
      pts.push_back(at);
    } else {
      slot[k] = {asked.size(), none};
      asked.push_back(levels[k]);
      pts.push_back(us[k]);
    }
  }
  const std::vector<Candidate> res = inner_.evaluate_levels(phase, asked, pts);
  std::vector<Candidate> out;
  out.reserve(us.size());
  for (size_t k = 0; k < us.size(); ++k) {
    if (refused[k]) {
      Candidate c;
      c.phase = phase;
      c.level = blend_.name;
      c.u = us[k];
      for (double& v : c.u) v = std::clamp(v, 0.0, 1.0);
      c.r = Eigen::VectorXd::Constant(Eigen::Index(inner_.objective().size()), kNan);
      out.push_back(c);  // id -1, not ok, objective inf
    } else {
      out.push_back(slot[k].second == none
                        ? res[slot[k].first]
                        : merge(res[slot[k].first], res[slot[k].second], carry[k]));
    }
  }
  return out;
}

std::vector<Candidate> BlendedProblem::evaluate(const std::string& phase, const Level& L,
                                                const std::vector<std::vector<double>>& us) {
  return evaluate_levels(phase, std::vector<const Level*>(us.size(), &L), us);
}

}  // namespace triax::studies::calibration
