// A calibration run from the studio: `triax calibrate`'s code path (app/studies
// run_calibration over the local evaluation farm) on a background thread. The worker turns
// the calibration's events into an immutable CalibrationProgress and publishes a new one
// under a short lock after each event; the GUI thread takes the latest (a shared_ptr copy)
// once a frame. Stop sets the same flag Ctrl-C sets in the CLI: running DEM tests stop at a
// step boundary, the best so far is written (DIR/calibrated.toml, report.json, not
// verified) and the state ends as Stopped with exit code 3. No ImGui here.
#pragma once
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/studies/calibration/calibration.hpp"
#include "app/studies/calibration/parameter_space.hpp"
#include "engine/triaxial_config.hpp"

namespace triax::studio {

// What the panel's Start collects: the edited config and `triax calibrate`'s options (the
// same struct the CLI fills; quiet, stop, events and the thread count are the session's).
struct CalibrationSetup : studies::CalibrationOptions {
  TriaxConfig base;  // the studio's edited config (config_origin: its file, "" when none)
};

enum class CalibrationState { Running, Done, Stopped, Failed };
const char* calibration_state_name(CalibrationState s);  // running, done, stopped, failed

using SharedCurve = std::shared_ptr<const std::vector<CurvePoint>>;

struct CalibrationTestRow {
  int64_t evaluation = 0, candidate = 0;
  std::string phase, level, source;
  std::vector<double> params;
  double sigma3 = 0;  // Pa
  bool ok = false;
  std::string error;
  MacroParameters macro;
  std::array<double, studies::kMeasures> error_terms{};  // rel, rel, deg, deg
  std::array<double, studies::kCurveQuantities> curve_terms{
      NAN, NAN};  // q, epsv misfits (target curves)
  double wall_seconds = 0;
  SharedCurve curve;  // null where none is known (journal replays)
};

struct CalibrationCandidatePoint {
  int64_t id = 0;
  std::string phase, level;
  std::vector<double> x;
  bool ok = false, decisive = false;
  double objective = 0, largest_term = 0;
  double best_objective = 0;  // of the calibration's choice after this candidate
};

struct CalibrationVerifyRow {
  double sigma3 = 0;
  bool completed = false;
  MacroParameters macro;
  SharedCurve curve;
};

// One published state of the calibration; never changed once published.
struct CalibrationProgress {
  static constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<studies::FreeParameter> params;  // resolved keys, bounds, start values
  std::vector<CalibrationTestRow> tests;       // every DEM test so far (calibration.csv)
  std::vector<CalibrationCandidatePoint> candidates;
  int64_t best_candidate = -1;  // the calibration's choice so far
  double best_objective = inf;
  std::vector<double> best_x;
  std::string phase, level;                        // the current one
  std::string last_message;                        // the latest log line
  std::vector<CalibrationVerifyRow> verification;  // after the search
  std::vector<double> verified_x;
  CalibrationState state = CalibrationState::Running;
  int exit_code = -1;  // when ended: 0 done, 3 stopped (best written), 1 failed, 2 bad input
  bool verified = false, within_tolerance = false;
  std::vector<double> calibrated;  // the free keys' result (done or stopped)
  int64_t runs = 0, replayed = 0;
  std::string error;  // why it failed
  double wall_seconds = 0;
  uint64_t serial = 0;  // bumped on every publication
};

class CalibrateSession {
 public:
  // Checks the target file and the free parameters / bounds first (throws
  // studies::TargetError or ConfigError naming the line, column or key), then starts.
  explicit CalibrateSession(CalibrationSetup setup);
  ~CalibrateSession();  // stops and joins
  CalibrateSession(const CalibrateSession&) = delete;
  CalibrateSession& operator=(const CalibrateSession&) = delete;

  void stop() { stop_.store(true); }
  bool stop_requested() const { return stop_.load(); }
  bool finished() const { return finished_.load(); }
  const CalibrationSetup& setup() const { return setup_; }
  // The table with the curves' pressures added, and the curves (empty when none).
  const studies::TargetTable& target() const { return targets_.table; }
  const studies::TargetCurves& curves() const { return targets_.curves; }
  // The latest published state (never null).
  std::shared_ptr<const CalibrationProgress> progress() const;

 private:
  void run();
  void publish();  // worker: work_ -> a new immutable snapshot

  CalibrationSetup setup_;
  studies::CalibrationTargets targets_;
  std::atomic<bool> stop_{false}, finished_{false};
  CalibrationProgress work_;  // the worker's copy (worker thread only)
  mutable std::mutex mu_;
  std::shared_ptr<const CalibrationProgress> published_;  // under mu_
  std::thread thread_;
};

}  // namespace triax::studio
