// The paper's Fig. 11 at the calibrated point: each free parameter moved alone to the ends
// of a +-0.1 step in unit coordinates (the bounds' log/linear scale), the others at their
// calibrated values, at one level (the screen level, full strain), every target pressure.
// Writes DIR/figures/sensitivity.csv: one row per test, the moved key ("" for the centre),
// the level, the free keys' values, sigma3, E, nu, phi, psi and whether it completed.
#pragma once
#include <filesystem>

#include "app/studies/calibration/evaluation.hpp"

namespace triax::studies::calibration {

void write_sensitivity(Evaluation& ev, const Level& L, const Candidate& best,
                       const std::filesystem::path& dir);

}  // namespace triax::studies::calibration
