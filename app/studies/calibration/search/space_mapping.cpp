#include "app/studies/calibration/search/space_mapping.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "app/studies/calibration/search/gauss_newton.hpp"
#include "app/studies/calibration/search/reach_carry.hpp"

namespace triax::studies::calibration {

Candidate space_mapping(SearchProblem& problem, const SpaceMapping& m, Candidate scr) {
  const Objective& obj = problem.objective();
  const Log& log = problem.log();
  Candidate full_best;
  CarriedProblem carried(problem, *m.screen);  // passes every point through until given a Jacobian
  int stalled = 0;        // rounds in a row that gained < 2 % on the full sample
  double last_round = 0;  // seconds the last round took (its full point and its steps)
  for (int round = 1; round <= m.max_rounds && !problem.out_of_time(); ++round) {
    if (!fits_another(problem, last_round, "mapping round " + std::to_string(round))) break;
    const double round_start = problem.seconds_left();
    problem.enter_phase("full", m.full->name);
    const Candidate f = problem.evaluate("full", *m.full, {scr.u}).front();
    if (!f.ok) {
      log("full: candidate %lld failed on the full sample; mapping ends", (long long)f.id);
      break;
    }
    stalled = full_best.id >= 0 && f.objective > 0.98 * full_best.objective ? stalled + 1 : 0;
    if (full_best.id < 0 || f.objective < full_best.objective) full_best = f;
    if (f.max_term <= 1) break;  // every term within its tolerance on the full sample
    if (stalled >= 2) {
      log("mapping round %d: two rounds without gain on the full sample; mapping ends", round);
      break;
    }
    // Carried screen points follow the Jacobian as it is now (the centre too, if it was one).
    if (m.carry_reach > 0 && m.jacobian && m.jacobian->size() > 0 &&
        m.jacobian->cwiseAbs().sum() > 0)
      carried.extrapolate_with(*m.jacobian, m.carry_reach, &scr);
    Eigen::VectorXd shift = f.r - scr.r;
    for (Eigen::Index k = 0; k < shift.size(); ++k)
      if (!std::isfinite(shift[k])) shift[k] = 0;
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
    const Candidate next = gauss_newton(carried, step, scr);
    if (!next.ok || next.u == scr.u) {
      log("mapping round %d: no better point on the corrected screen level; mapping ends", round);
      break;
    }
    scr = next;
    if (std::isfinite(round_start)) last_round = round_start - problem.seconds_left();
  }
  return full_best;
}

}  // namespace triax::studies::calibration
