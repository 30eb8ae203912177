// What a running calibration tells an observer (the studio's Calibrate panel): each DEM
// test as it ends, each candidate once all its pressures are in, the phase it enters, its
// log lines and the verification series. All callbacks run on the calibration's own thread
// (run_calibration's caller), serialised, between DEM tests; they must be quick (copy and
// return) and must not throw. Nothing here changes which tests run: a calibration with an
// observer takes the same path and writes the same files as one without.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "app/studies/calibration/target_curves.hpp"
#include "app/studies/calibration/target_table.hpp"
#include "engine/curve.hpp"
#include "engine/triaxial_test.hpp"

namespace triax::studies {

// One DEM test of the calibration (a row of DIR/calibration.csv).
struct CalibrationTestEvent {
  int64_t evaluation = 0;  // the row's index in calibration.csv
  int64_t candidate = 0;
  std::string phase, level;
  std::string source;          // run (this session), journal (an earlier one), reused (asked twice)
  std::string key;             // job_key(): the same test has the same key
  std::vector<double> params;  // the free keys' values (config units)
  double sigma3 = 0;           // Pa
  bool ok = false;             // the test reached its end
  std::string error;           // why not ("stopped" when cut short by the stop flag)
  TestSummary summary;
  // Raw errors against the target row: E and nu relative (sim/lab - 1), phi and psi in
  // degrees (sim - lab); NaN where the row has no target or the level does not measure it.
  std::array<double, kMeasures> error_terms{};
  // Against the target curves (--target-curves): the RMS misfits of q and epsv as fractions
  // of the measured curves' scales; NaN where there is no such curve.
  std::array<double, kCurveQuantities> curve_terms{std::numeric_limits<double>::quiet_NaN(),
                                                   std::numeric_limits<double>::quiet_NaN()};
  double wall_seconds = 0;
  double elapsed = 0;  // s of calibration time when it ended
  // The q-eps1 / epsv-eps1 curve, when CalibrationEvents::keep_curves and the test ran in
  // this session (journal replays and reuses have none: match them by `key`).
  std::vector<CurvePoint> curve;
};

// A candidate parameter set, evaluated at one level (all target pressures).
struct CalibrationCandidateEvent {
  int64_t candidate = 0;
  std::string phase, level;
  std::vector<double> x;  // the free keys' values
  bool ok = false;        // every test completed and measured what the level needs
  // At the level that decides the result (the full-strain levels when phi/psi are targeted,
  // the elastic ones otherwise): only such candidates compete for the best.
  bool decisive = false;
  double objective = 0;     // mean square normalised error (inf when !ok)
  double largest_term = 0;  // max |normalised term| (1 = at the tolerance)
  // What the calibration would return if it ended now: the best decisive candidate on the
  // full sample, else at any level (-1: none yet); its objective (inf: none) and values.
  int64_t best_candidate = -1;
  double best_objective = 0;
  std::vector<double> best_x;
  double elapsed = 0;
};

// The verification series of the calibrated set (what `triax series` of calibrated.toml
// gives), one entry per target pressure.
struct CalibrationVerificationRow {
  double sigma3 = 0;  // Pa
  bool completed = false;
  std::string error;
  TestSummary summary;
  std::vector<CurvePoint> curve;
};

struct CalibrationEvents {
  std::function<void(const std::string& phase, const std::string& level)> on_phase;
  std::function<void(const CalibrationTestEvent&)> on_test;
  std::function<void(const CalibrationCandidateEvent&)> on_candidate;
  std::function<void(const std::vector<double>& x,
                     const std::vector<CalibrationVerificationRow>& rows)>
      on_verified;
  std::function<void(const std::string& line)> on_message;  // the log lines (also when quiet)
  bool keep_curves = false;  // ask the evaluator for each test's curve (on_test gets it)
};

}  // namespace triax::studies
