// The fast strategy (`--strategy fast`): E and nu always measured on the full sample, by
// shears to the elastic strain (full_elastic: a fourteenth of a full test on Labenne), phi
// and psi on the screen sample shifted by what full points show of its bias.
//   elastic  Gauss-Newton on the elastic keys (kn, alpha) against E, nu at full_elastic
//   anchor   that point on the full and the screen level in one batch: the screen's bias on
//            every strength term (full - screen), and the first full point
//   strength Gauss-Newton on the strength keys (mu, beta, eta) against phi, psi on the screen
//            level plus that bias
//   rounds   each round one batch: the point on the full level, and the blended level's
//            forward differences around it (search/blended_level.hpp: E, nu from
//            full_elastic, the rest from the screen); the bias there (full - blended), then
//            Gauss-Newton on every free key against every measure on the blended level plus
//            that bias, with that Jacobian. The Jacobian is measured afresh every round: the
//            full tests alone would leave a worker idle (3 tests for 2 workers), and a
//            Broyden-updated Jacobian drifts until it finds no better point (on Labenne a
//            fresh one took the full objective from 4.72 to 3.63 where the updated one had
//            stopped).
// It ends when every term is within its tolerance on the full sample, after two rounds that
// gain < 2 % there, when Gauss-Newton finds no better point, after max_rounds or at the
// budget: no derivative-free refinement on the full level, which the staged strategy
// spends most of its budget in.
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "app/studies/calibration/search/problem.hpp"

namespace triax::studies::calibration {

struct FastSearch {
  const Level* full_elastic = nullptr;
  const Level* screen = nullptr;  // must be another sample than the full one
  const Level* full = nullptr;
  std::vector<int> elastic_params, strength_params, all_params;
  std::vector<Measure> elastic_measures, strength_measures, all_measures;
  int max_rounds = 12;  // full points at most
};

// From `start` (only its u). Returns the best full-level candidate met (id -1 when none
// completed).
Candidate fast_search(SearchProblem& problem, const FastSearch& s, Candidate start);

}  // namespace triax::studies::calibration
