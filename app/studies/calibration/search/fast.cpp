#include "app/studies/calibration/search/fast.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "app/studies/calibration/search/blended_level.hpp"
#include "app/studies/calibration/search/gauss_newton.hpp"

namespace triax::studies::calibration {

namespace {
Candidate better_full(const Candidate& a, const Candidate& b) {
  if (!a.ok || !a.full) return b;
  if (!b.ok || !b.full) return a;
  return b.objective < a.objective ? b : a;
}
}  // namespace

Candidate fast_search(SearchProblem& problem, const FastSearch& s, Candidate cur) {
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
  const int n = static_cast<int>(problem.dimensions());
  const double h = kDifferenceStep;
  Eigen::MatrixXd J;
  Candidate c = at;  // the round's centre on the blended level (id -1: not yet evaluated)
  c.id = -1;
  int stalled = 0;            // rounds in a row that gained < 2 % on the full sample
  RoundClock clock(problem);  // a round: its batch and its steps
  for (int round = 1; round <= s.max_rounds && !problem.out_of_time(); ++round) {
    // A round is the search's unit of work: one that would end past the budget is not
    // started (on Labenne a round is ~3 minutes; one started at 11:58 of a 12-minute budget
    // took the search to 13:50).
    if (!clock.fits_another("round " + std::to_string(round))) break;
    clock.start();
    // One batch: the full point, the centre on the blended level (unless measured) and the
    // blended level's forward differences around it. The full tests alone would leave a
    // worker idle (3 tests for 2 workers); the Jacobian is measured afresh every round,
    // since a Broyden-updated one drifts and stops finding better points.
    std::vector<const Level*> levels{&full};
    std::vector<std::vector<double>> pts{c.u};
    const bool centre = c.id < 0 || c.level != B.name;
    if (centre) levels.push_back(&B), pts.push_back(c.u);
    std::vector<double> du(n, 0);
    for (int p : s.all_params) {
      std::vector<double> u = c.u;
      du[p] = u[p] + h <= 1 ? h : -h;
      u[p] += du[p];
      levels.push_back(&B);
      pts.push_back(u);
    }
    log("round %d: the full point, and the blended level's Jacobian around it", round);
    problem.enter_phase("round", full.name);
    const std::vector<Candidate> res = blended.evaluate_levels("round", levels, pts);
    const Candidate& f = res[0];
    if (centre) c = res[1];
    if (!f.ok) {
      log("round %d: candidate %lld failed on the full sample; the search ends", round,
          (long long)f.id);
      break;
    }
    stalled = best.ok && best.full && f.objective > 0.98 * best.objective ? stalled + 1 : 0;
    best = better_full(best, f);
    if (f.max_term <= 1) break;  // every term within its tolerance on the full sample
    if (stalled >= 2) {
      log("round %d: two rounds without gain on the full sample; the search ends", round);
      break;
    }
    if (!c.ok || c.level != B.name) {
      log("round %d: the centre is out of the blended level's reach; the search ends", round);
      break;
    }
    // The Jacobian of the blended level's residuals, and the bias at the full point.
    J = Eigen::MatrixXd::Zero(Eigen::Index(obj.size()), n);
    const size_t first = centre ? 2 : 1;
    for (size_t k = 0; k < s.all_params.size(); ++k) {
      const Candidate& d = res[first + k];
      const int p = s.all_params[k];
      if (!d.ok || d.level != c.level) continue;  // refused: no difference quotient
      for (Eigen::Index t = 0; t < J.rows(); ++t)
        if (std::isfinite(d.r[t]) && std::isfinite(c.r[t])) J(t, p) = (d.r[t] - c.r[t]) / du[p];
    }
    // Points the screen cannot grow take their strength part from its nearest sample,
    // carried along this Jacobian up to one difference step (the centre too, if it was).
    blended.extrapolate_with(J, h, &c);
    Eigen::VectorXd bias = f.r - c.r;
    for (Eigen::Index k = 0; k < bias.size(); ++k)
      if (!std::isfinite(bias[k])) bias[k] = 0;
    std::string offsets;
    for (size_t k = 0; k < obj.size(); ++k)
      if (bias[Eigen::Index(k)] != 0) {
        char buf[48];
        std::snprintf(buf, sizeof buf, " %s@%g:%+.2f", term_name(obj.terms()[k]),
                      obj.target().rows[obj.terms()[k].row].sigma3 / 1e3, bias[Eigen::Index(k)]);
        offsets += buf;
      }
    log("round %d: full - blended residual offsets (in tolerances)%s", round, offsets.c_str());
    problem.enter_phase("mapped", B.name);
    const Candidate next =
        gauss_newton(blended, {"mapped", &B, s.all_params, s.all_measures, 4, &J, &bias}, c);
    if (!next.ok || next.u == c.u) {
      log("round %d: no better point on the corrected blended level; the search ends", round);
      break;
    }
    c = next;
    clock.stop();
  }
  return best;
}

}  // namespace triax::studies::calibration
