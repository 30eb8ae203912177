// The paper's Fig. 11 at the calibrated point: each free parameter moved alone to the ends
// of a +-0.1 step in unit coordinates (the bounds' log/linear scale), the others at their
// calibrated values, at one level, every target pressure: the screen level (full strain)
// when it can grow every point's sample, else the full level (a porosity the small screen
// sample cannot reach). Writes DIR/figures/sensitivity.csv: one row per test, the moved key
// ("" for the centre), the level, the free keys' values, sigma3, E, nu, phi, psi and
// whether it completed. The runs are central differences of every error term on every
// free parameter: the identifiability analysis reads them (identifiability.hpp).
#pragma once
#include <filesystem>
#include <vector>

#include "app/studies/calibration/evaluation.hpp"

namespace triax::studies::calibration {

struct SensitivityRuns {
  std::string level;                   // where they ran
  Candidate centre;                    // the calibrated point at that level
  std::vector<Candidate> minus, plus;  // per free parameter (id -1: not run, at a bound)
};

SensitivityRuns write_sensitivity(Evaluation& ev, Levels& levels, const Candidate& best,
                                  const std::filesystem::path& dir);

}  // namespace triax::studies::calibration
