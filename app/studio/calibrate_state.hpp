// What the Calibrate panel edits and controls, without ImGui: the options of `triax
// calibrate` (one studies::CalibrationOptions, the CLI's struct), the free-parameter fields
// with their bounds, the target files as loaded, the CalibrateSession and its latest
// progress snapshot. The panel (calibrate_panel.cpp) draws this; the scripted mode
// (script_runner.cpp) fills it from --calibrate* flags.
#pragma once
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/plots/figures_reach.hpp"
#include "app/studies/calibration/options.hpp"
#include "app/studies/calibration/target_curves.hpp"
#include "app/studies/calibration/target_table.hpp"
#include "app/studio/calibrate_session.hpp"

namespace triax::studio {

class StudioApp;

// One free parameter (the paper's five, the Hertz-Mindlin grains', the porosity) with its
// bound fields.
struct FreeField {
  const char* name;   // short name (--free)
  const char* label;  // shown
  const char* tip;
  bool on = true;
  double lo = 0, hi = 0;          // shown (config units: Pa, -, deg)
  double def_lo = 0, def_hi = 0;  // the CLI's defaults for the current base
  double start = NAN;             // the base config's value
  bool log_scale = false;         // as ParameterSpace searches it
  std::string key = "";           // the config key (resolved once)
};

struct CalibratePanelState {
  CalibratePanelState();
  // The fields: target_path, curves_path, jobs, budget, screening, refinement, elastic
  // strain, sensitivity, out_dir (empty: a new folder per calibration). free and bounds are
  // made from `fields` at Start.
  studies::CalibrationOptions options;
  std::vector<FreeField> fields;
  // The target files as last loaded (shown before a start; errors with line and column).
  std::string loaded_path, loaded_curves;
  studies::TargetTable target;
  studies::TargetCurves curves;
  std::string target_error, curves_error;

  std::unique_ptr<CalibrateSession> session;
  std::shared_ptr<const CalibrationProgress> view;
  bool window_open = false;
  bool finished_seen = false;
  std::chrono::steady_clock::time_point started;
  int serial = 0;
  // Apply: what it changed (the report and the tab say it).
  bool applied = false;
  std::vector<std::pair<std::string, double>> applied_values;  // key, value
  std::vector<std::pair<std::string, double>> before_values;   // key, value before
  size_t shown_rows = 0;  // the table's row count last frame (follow the end)
  // The calibration's reach (DIR/reach.json, written before the search): its figure and
  // verdicts, read again when the file changes.
  std::optional<plots::ReachData> reach;
  std::filesystem::file_time_type reach_time{};
  // Called by poll_calibration each frame while a session exists (`ended`: it has just
  // ended); the scripted mode's Stop-after and Apply-when-done.
  std::function<void(StudioApp&, bool ended)> on_poll;
};

// The state (created on first use, its default bounds following the edited config).
CalibratePanelState& calibrate_state(StudioApp& app);
void load_target(CalibratePanelState& s);
void load_curves(CalibratePanelState& s);
// The law's own elastic keys: kn and alpha for the linear law, the grains' E and nu for
// Hertz-Mindlin (where kn and alpha are unused); mu, beta, eta for both.
bool shown_for(const FreeField& f, const TriaxConfig& base);
// Sets the free fields to `free` and `bounds` (as --free / --bounds name them).
void set_free_fields(CalibratePanelState& s, const TriaxConfig& base,
                     const std::vector<std::string>& free, const std::vector<std::string>& bounds);
// The fields as `triax calibrate` arguments: bounds only where they differ from the defaults
// (so that the same fields give exactly the CLI's run without --bounds).
CalibrationSetup setup_from_fields(const StudioApp& app, const CalibratePanelState& s);

bool calibration_busy(const CalibratePanelState& s);
// Starts a session (opens the workspace); false + app.say on bad input.
bool launch_calibration(StudioApp& app, CalibrationSetup setup);
void poll_calibration(StudioApp& app);  // every frame: the latest progress, the end
// "done, verified within tolerance", "stopped (exit 3): ...", ...
const char* calibration_outcome_text(const CalibrationProgress& v);
// The values Apply would use: the result when there is one, else the best so far.
const std::vector<double>* apply_values(const CalibrationProgress& v);
// Puts the calibrated set (or the best so far) into app.edit; false when there is none.
bool apply_calibration(StudioApp& app);
bool calibration_finished(const StudioApp& app);

}  // namespace triax::studio
