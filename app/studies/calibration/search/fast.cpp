#include "app/studies/calibration/search/fast.hpp"

#include <cmath>

#include "app/studies/calibration/search/blended_level.hpp"
#include "app/studies/calibration/search/gauss_newton.hpp"
#include "app/studies/calibration/search/space_mapping.hpp"

namespace triax::studies::calibration {

namespace {
bool elastic_term(const ErrorTerm& t) {
  return t.curve < 0 && (t.m == Measure::E || t.m == Measure::Nu);
}
Candidate better_full(const Candidate& a, const Candidate& b) {
  if (!a.ok || !a.full) return b;
  if (!b.ok || !b.full) return a;
  return b.objective < a.objective ? b : a;
}
}  // namespace

Candidate fast_search(SearchProblem& problem, const FastSearch& s, Candidate cur,
                      Eigen::MatrixXd* jacobian) {
  const Objective& obj = problem.objective();
  const Log& log = problem.log();
  const Level &fe = *s.full_elastic, &screen = *s.screen, &full = *s.full;
  cur.id = -1;
  if (!s.elastic_params.empty() && !s.elastic_measures.empty()) {
    log("phase elastic: %zu parameters against E/nu at the %s level", s.elastic_params.size(),
        fe.name.c_str());
    problem.enter_phase("elastic", fe.name);
    const Candidate c = gauss_newton(
        problem, {"elastic", &fe, s.elastic_params, s.elastic_measures, 6, nullptr}, cur);
    if (c.ok) cur = c;
  }
  Candidate best;
  if (problem.out_of_time()) return best;

  log("phase anchor: that point on the %s and %s levels (the screen's bias)", full.name.c_str(),
      screen.name.c_str());
  problem.enter_phase("anchor", full.name);
  const std::vector<Candidate> a =
      problem.evaluate_levels("anchor", {&full, &screen}, {cur.u, cur.u});
  best = better_full(best, a[0]);
  // The bias on the strength terms; E and nu come from the full sample on the blended level.
  Eigen::VectorXd shift = Eigen::VectorXd::Zero(Eigen::Index(obj.size()));
  if (a[0].ok && a[1].ok && a[1].level == screen.name)
    for (size_t k = 0; k < obj.size(); ++k) {
      const double d = a[0].r[Eigen::Index(k)] - a[1].r[Eigen::Index(k)];
      if (!elastic_term(obj.terms()[k]) && std::isfinite(d)) shift[Eigen::Index(k)] = d;
    }
  Candidate at = a[1].ok ? a[1] : cur;
  if (!s.strength_params.empty() && !s.strength_measures.empty() && !problem.out_of_time()) {
    log("phase strength: %zu parameters against phi/psi at the %s level, shifted by the anchor",
        s.strength_params.size(), screen.name.c_str());
    problem.enter_phase("strength", screen.name);
    const Candidate c = gauss_newton(
        problem, {"strength", &screen, s.strength_params, s.strength_measures, 4, nullptr, &shift},
        at);
    if (c.ok) at = c;
  }
  if (problem.out_of_time()) return best;

  BlendedProblem blended(problem, fe, screen);
  const Level& B = blended.blend();
  Eigen::MatrixXd local;
  Eigen::MatrixXd* jac = jacobian ? jacobian : &local;
  log("phase joint: %zu parameters on the blended level (E, nu at %s; the rest at %s, shifted)",
      s.all_params.size(), fe.name.c_str(), screen.name.c_str());
  problem.enter_phase("joint", B.name);
  at.id = -1;  // not yet evaluated on the blended level
  Candidate joint =
      gauss_newton(blended, {"joint", &B, s.all_params, s.all_measures, 3, jac, &shift}, at);
  if (joint.ok && joint.level != B.name && !problem.out_of_time())
    joint = blended.evaluate("joint", B, {joint.u}).front();
  if (!joint.ok || problem.out_of_time()) return best;

  SpaceMapping m;
  m.screen = &B;
  m.full = &full;
  m.params = s.all_params;
  m.measures = s.all_measures;
  m.jacobian = jac;
  m.max_rounds = s.max_rounds;
  return better_full(best, space_mapping(blended, m, joint));
}

}  // namespace triax::studies::calibration
