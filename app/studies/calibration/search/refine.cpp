#include "app/studies/calibration/search/refine.hpp"

#include <algorithm>
#include <nlopt.hpp>

namespace triax::studies::calibration {

Candidate refine(SearchProblem& problem, const Level& L, Candidate start, int max_evaluations) {
  const unsigned n = static_cast<unsigned>(problem.dimensions());
  if (max_evaluations <= 0 || problem.out_of_time() || !start.ok || start.objective < 1e-4)
    return start;
  nlopt::opt o(n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX, n);
  o.set_lower_bounds(std::vector<double>(n, 0.0));
  o.set_upper_bounds(std::vector<double>(n, 1.0));
  o.set_maxeval(max_evaluations);
  o.set_xtol_abs(1e-3);
  o.set_ftol_rel(1e-3);
  o.set_initial_step(0.04);
  Candidate best = start;
  struct Ctx {
    SearchProblem* problem;
    const Level* L;
    Candidate* best;
    nlopt::opt* o;
    RoundClock clock;  // a round: one evaluation
  } ctx{&problem, &L, &best, &o, RoundClock(problem)};
  o.set_min_objective(
      [](const std::vector<double>& u, std::vector<double>&, void* data) -> double {
        Ctx& c = *static_cast<Ctx*>(data);
        // No evaluation that would end past the budget (the last one's time).
        if (c.problem->out_of_time() || !c.clock.fits_another("refine")) {
          c.o->force_stop();
          return c.best->objective;
        }
        c.clock.start();
        Candidate cand = c.problem->evaluate("refine", *c.L, {u}).front();
        c.clock.stop();
        if (cand.ok && cand.objective < c.best->objective) *c.best = cand;
        return cand.ok ? cand.objective : 1e6;
      },
      &ctx);
  std::vector<double> u = start.u;
  for (double& v : u) v = std::clamp(v, 0.0, 1.0);
  double f = 0;
  try {
    o.optimize(u, f);
  } catch (const std::exception&) {
    // forced stop (budget) or a round-off stop: the best so far is kept
  }
  return best;
}

}  // namespace triax::studies::calibration
