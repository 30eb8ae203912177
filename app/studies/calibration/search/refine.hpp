// Derivative-free joint refinement (NLopt BOBYQA; Sbplx for one parameter) on all free
// parameters at one level, in unit coordinates, from the best point so far: what the
// Gauss-Newton steps leave (couplings, a noisy objective near the optimum).
#pragma once
#include "app/studies/calibration/search/problem.hpp"

namespace triax::studies::calibration {

// At most `max_evaluations` candidates (0: none); stops when the problem runs out of time,
// or before a candidate that would end past the budget (the last one's time).
// Returns the best candidate met (`start` when none was better, or nothing was run).
Candidate refine(SearchProblem& problem, const Level& L, Candidate start, int max_evaluations);

}  // namespace triax::studies::calibration
