#include "app/studies/calibration/search/space_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/studies/calibration/search/gauss_newton.hpp"
#include "app/studies/calibration/search/reach_carry.hpp"

namespace triax::studies::calibration {

namespace {
double max_step(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}
}  // namespace

Candidate space_mapping(SearchProblem& problem, const SpaceMapping& m, Candidate scr) {
  const Objective& obj = problem.objective();
  const Log& log = problem.log();
  Candidate full_best;  // the best full point, and the screen point it was measured at
  Candidate centre;
  CarriedProblem carried(problem, *m.screen);  // passes every point through until given a Jacobian
  double radius = 1;                           // the trust region about the centre
  // The offset of every residual (full - screen) at one point, 0 where one is missing.
  auto offset = [&](const Candidate& full, const Candidate& screen) {
    Eigen::VectorXd d = full.r - screen.r;
    for (Eigen::Index k = 0; k < d.size(); ++k)
      if (!std::isfinite(d[k])) d[k] = 0;
    return d;
  };
  double predicted = kInf;    // the corrected screen level's objective where the full one goes
  int stalled = 0;            // rounds in a row that gained < 2 % on the full sample
  RoundClock clock(problem);  // a round: its full point and its steps
  for (int round = 1; round <= m.max_rounds && !problem.out_of_time(); ++round) {
    if (!clock.fits_another("mapping round " + std::to_string(round))) break;
    clock.start();
    problem.enter_phase("full", m.full->name);
    const Candidate f = problem.evaluate("full", *m.full, {scr.u}).front();
    if (!f.ok && full_best.id < 0) {
      log("full: candidate %lld failed on the full sample; mapping ends", (long long)f.id);
      break;
    }
    const bool better = f.ok && (full_best.id < 0 || f.objective < full_best.objective);
    stalled = full_best.id >= 0 && !(f.objective <= 0.98 * full_best.objective) ? stalled + 1 : 0;
    if (better) {
      // The trust region: doubled when the full level gained 3/4 of what the corrected
      // screen promised over a step that filled it; half the step when it gained < 1/4.
      if (full_best.id >= 0 && std::isfinite(predicted) && predicted < full_best.objective) {
        const double rho = (full_best.objective - f.objective) / (full_best.objective - predicted);
        const double moved = max_step(scr.u, centre.u);
        if (rho > 0.75 && moved > 0.9 * radius) radius = std::min(1.0, 2 * radius);
        if (rho < 0.25) radius = std::max(m.min_radius, 0.5 * moved);
      }
      full_best = f;
      centre = scr;
    } else {
      // Worse on the full sample than the centre: back to the centre, half as far.
      radius = 0.5 * max_step(scr.u, centre.u);
      log("mapping round %d: full candidate %lld (error %.4g) is worse than %lld (%.4g): back "
          "to it, trust region %.3g",
          round, (long long)f.id, f.ok ? f.objective : kInf, (long long)full_best.id,
          full_best.objective, radius);
      scr = centre;
      if (radius < m.min_radius) {
        log("mapping round %d: the trust region is below %g; mapping ends", round, m.min_radius);
        break;
      }
    }
    if (full_best.max_term <= 1) break;  // every term within its tolerance on the full sample
    if (stalled >= m.max_stalled) {
      log("mapping round %d: %d rounds without gain on the full sample; mapping ends", round,
          stalled);
      break;
    }
    // Carried screen points follow the Jacobian as it is now (the centre too, if it was one).
    if (m.carry_reach > 0 && m.jacobian && m.jacobian->size() > 0 &&
        m.jacobian->cwiseAbs().sum() > 0)
      carried.extrapolate_with(*m.jacobian, m.carry_reach, &scr);
    if (scr.u == centre.u) centre = scr;
    const Eigen::VectorXd shift = offset(full_best, centre);
    std::string offsets;
    for (size_t s = 0; s < obj.size(); ++s)
      if (obj.counts(s, m.measures, m.screen->elastic) && shift[s] != 0) {
        char buf[48];
        std::snprintf(buf, sizeof buf, " %s@%g:%+.2f", term_name(obj.terms()[s]),
                      obj.target().rows[obj.terms()[s].row].sigma3 / 1e3, shift[s]);
        offsets += buf;
      }
    log("mapping round %d: full - screen residual offsets (in tolerances)%s", round,
        offsets.c_str());
    problem.enter_phase("mapped", m.screen->name);
    GaussNewtonStep step;
    step.phase = "mapped";
    step.level = m.screen;
    step.params = m.params;
    step.measures = m.measures;
    step.max_iterations = m.steps_per_round;
    step.jacobian = m.jacobian;
    step.shift = &shift;
    step.centre = &centre.u;
    step.radius = radius;
    const Candidate next = gauss_newton(carried, step, scr);
    if (!next.ok || next.u == scr.u) {
      log("mapping round %d: no better point on the corrected screen level; mapping ends", round);
      break;
    }
    predicted = next.objective;
    if (next.level == m.screen->name) {
      bool ok = false;
      predicted = obj.value(next.r + shift, m.measures, m.screen->elastic, &ok);
      if (!ok) predicted = kInf;
    }
    scr = next;
    clock.stop();
  }
  return full_best;
}

}  // namespace triax::studies::calibration
