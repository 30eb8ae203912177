// Output space mapping between the screen and the full level. The screen sample misses the
// full one by an offset that changes slowly over the parameters (Labenne, 2,129 against
// 10,648 spheres at one point: E +40..50 %, phi +2 deg, psi +4.5 deg on the screen), too
// large for the screen optimum to be the full one. Each round runs the screen point on the
// full sample, takes the offset of every residual there (full - screen), and moves by
// Gauss-Newton on the screen level with that offset added: the search runs on cheap screen
// tests, the full sample only measures where it went. A trust region about the best full
// point (the centre) keeps the moves where the offset holds: a full point worse than the
// centre is not moved from; the next round starts at the centre again, half as far, and the
// region grows again when the full level gains what the corrected screen promised (Bakr
// et al.'s trust-region aggressive space mapping, zeroth order). Ends when the full point is
// within every tolerance, when the corrected screen problem has no better point, after
// max_stalled rounds without gain on the full sample, when the region is below min_radius,
// after max_rounds, or before a round that would end past the budget (the last round's
// time). Screen points the screen sample cannot grow are
// carried from its nearest sample (search/reach_carry.hpp) rather than run on the full one.
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "app/studies/calibration/search/gauss_newton.hpp"
#include "app/studies/calibration/search/problem.hpp"

namespace triax::studies::calibration {

struct SpaceMapping {
  const Level* screen = nullptr;
  const Level* full = nullptr;
  std::vector<int> params;
  std::vector<Measure> measures;
  Eigen::MatrixXd* jacobian = nullptr;  // the screen level's (in/out), as gauss_newton's
  int max_rounds = 12;
  int steps_per_round = 5;   // Gauss-Newton iterations on the corrected screen level
  int max_stalled = 3;       // rounds in a row without a 2 % gain on the full sample
  double min_radius = 0.01;  // the trust region (unit coordinates) the mapping ends below
  // Screen points the screen sample cannot grow (a free porosity below its reach) are
  // carried from its nearest sample along the Jacobian up to this far (unit coordinates,
  // search/reach_carry.hpp) instead of running on the full sample; 0: never.
  double carry_reach = kDifferenceStep;
};

// From a candidate evaluated at the screen level. Returns the best full-level candidate met
// (id -1 when the first full test failed).
Candidate space_mapping(SearchProblem& problem, const SpaceMapping& m, Candidate at_screen);

}  // namespace triax::studies::calibration
