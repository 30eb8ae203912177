// The fast strategy (`--strategy fast`): E and nu always measured on the full sample, by
// shears to the elastic strain (full_elastic: a fourteenth of a full test on Labenne), phi
// and psi on the screen sample shifted by what full points show of its bias.
//   elastic  Gauss-Newton on the elastic keys (kn, alpha) against E, nu at full_elastic
//   anchor   that point on the full and the screen level in one batch: the screen's bias on
//            every strength term (full - screen), and the first full point
//   strength Gauss-Newton on the strength keys (mu, beta, eta) against phi, psi on the screen
//            level plus that bias
//   joint    Gauss-Newton on every free key against every measure on the blended level
//            (search/blended_level.hpp: E, nu from full_elastic, the rest from the screen)
//            plus the bias
//   full     output space mapping (search/space_mapping.hpp) from the blended level: every
//            round measures the bias again at a full point
// It ends with the mapping (every term within tolerance, no better point on the corrected
// blended level, two rounds without gain, max_rounds) or at the budget: no derivative-free
// refinement on the full level, which the staged strategy spends most of its budget in.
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
  int max_rounds = 8;  // space mapping rounds
};

// From `start` (only its u). Returns the best full-level candidate met (id -1 when none
// completed); `jacobian` (may be null) receives the blended level's.
Candidate fast_search(SearchProblem& problem, const FastSearch& s, Candidate start,
                      Eigen::MatrixXd* jacobian = nullptr);

}  // namespace triax::studies::calibration
