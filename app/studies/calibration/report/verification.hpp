// The independent check of a calibrated set: what `triax series --config DIR/calibrated.toml
// --pressures ...` does (the sample generated once from the calibrated config, one test per
// target pressure from copies of it), the tests run `workers` at once. Writes
// DIR/verification/ (per pressure a run folder through app/session: results.h5, results.xdmf,
// curve.csv, summary.json; target_curve.csv with curves; envelope.json) and tells the observer
// (on_verified).
#pragma once
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "app/studies/calibration/log.hpp"
#include "app/studies/calibration/objective.hpp"
#include "app/studies/calibration/options.hpp"

namespace triax::studies::calibration {

struct Verification {
  bool completed = false;  // every test reached its end
  int64_t tests = 0;       // DEM tests run (0 when the sample could not be prepared)
  // report.json's "verification": per_target, worst_abs_error, within_tolerance, ...
  // (empty when the sample could not be prepared)
  nlohmann::json report = nlohmann::json::object();
};

// `calibrated`: the base config with the calibrated values. Reads opt.stop,
// opt.threads_per_test and opt.events.
Verification verify(const TriaxConfig& calibrated, const std::vector<double>& x,
                    const Objective& objective, const std::filesystem::path& dir,
                    const CalibrationOptions& opt, int workers, const Log& log);

}  // namespace triax::studies::calibration
