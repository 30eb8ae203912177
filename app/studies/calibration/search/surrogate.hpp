// The surrogate strategy (`--strategy surrogate`): a least-squares trust region on modelled
// residuals (POUNDERS / DFO-LS style) over every candidate a level has measured, in two
// fidelities.
//   design   a maximin Latin hypercube (search/design.hpp) on the screen level in a box
//            around the start (less the points the farm has already measured there: a
//            reach design, a resumed run)
//   screen   the trust region on the screen level: each residual modelled by
//            ResidualModel around the best point, the modelled sum of squares minimised in
//            the box of half-width delta, the point run with (batch - 1) space-filling
//            points in the same box (the farm's other workers), delta doubled after a step
//            the model predicted well, halved after one that gained nothing
//   full     the same on the full sample, its residuals modelled as the screen model plus
//            a discrepancy fitted to (full - screen model) at the full points (constant,
//            then linear): the screen data shape the model, the few full points correct it
// Each stage ends when delta falls below its floor, after two steps that gain < 2 %, or at
// its candidate budget; the screen stage also once every term is within its tolerance there
// (its optimum is only the full stage's start).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "app/studies/calibration/search/problem.hpp"

namespace triax::studies::calibration {

struct SurrogateSearch {
  const Level* screen = nullptr;  // the design and first trust region; may be the full one
  const Level* full = nullptr;
  std::vector<Measure> measures;  // the table measures that count
  int batch = 2;                  // candidates per batch (the evaluator's workers)
  int design_points = 0;          // screen candidates of the design at least (0: 2n + 2)
  double design_radius = 0.25;    // the design box's half-width around the start (unit)
  int screen_candidates = 0;      // trust-region candidates on the screen (0: 3n + 4)
  int full_candidates = 0;        // on the full level (0: n + 4)
  uint64_t seed = 1;              // the design and the space-filling points
  // Per free parameter, a grid step in unit coordinates every point is rounded to (0 or
  // missing: none): a sample key's distinct values each grow a sample, so they are reused.
  std::vector<double> grid;
  std::vector<Candidate> history;  // candidates already measured (any level)
};

// From `start` (its u: the base config's point, part of the design). Returns the best
// candidate at the full level (the screen's when the full level never completed a test).
Candidate surrogate_search(SearchProblem& problem, const SurrogateSearch& s, Candidate start);

}  // namespace triax::studies::calibration
