// The farm a calibration or a reach runs its DEM tests on (`--jobs J` local workers or the
// MPI ranks), shared by `triax calibrate` and `triax reach`: J tests at once share the cores,
// each with cores/J engine threads unless -j says; Ctrl-C stops at a step boundary.
#pragma once
#include <memory>

#include "app/cli/config_options.hpp"
#include "app/studies/calibration/options.hpp"
#include "app/studies/farm.hpp"

namespace triax {

// Sets co.threads_per_test and co.stop, then makes the farm. On an MPI worker rank it serves
// rank 0 until the work is done and returns null: the command then returns. Throws
// CLI::RuntimeError(1) when the farm cannot be made.
std::unique_ptr<studies::Farm> calibration_farm(studies::CalibrationOptions& co,
                                                const ConfigOptions& config);

}  // namespace triax
