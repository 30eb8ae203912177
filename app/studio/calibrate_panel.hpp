// The Calibrate panel (issue 12): `triax calibrate` inside the studio. A "Calibrate" tab in
// the bottom-right window (start / stop / apply, the state) and the calibration workspace, a
// window over the middle and right columns: the target table, the free parameters and their
// bounds, jobs, budget, screening, output folder; the live table of DEM tests, the best
// error against the candidate, the best candidate's curves over the lab values and E, nu,
// phi, psi against sigma3. "Apply" puts the calibrated set into the edited config (the
// Parameters panel), so the next Run uses it. The calibration runs in a CalibrateSession.
#pragma once
#include <imgui.h>

#include <cstdint>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace triax::studio {

class StudioApp;
struct CalibratePanelState;

// The scripted mode's --calibrate* options (main.cpp).
struct CalibrateRequest {
  std::string target;  // --calibrate TARGET.csv
  std::string curves;  // --calibrate-curves CURVES.csv (either, or both: a calibration)
  std::vector<std::string> free{"kn", "alpha", "mu", "beta", "eta"};
  std::vector<std::string> bounds;
  std::string out;  // empty: studio-out/calibration-<time>
  int jobs = 2;
  double budget_minutes = 60;
  int64_t screen_count = -1;
  int refine_evaluations = 60;
  double elastic_strain = 0.01;
  bool no_sensitivity = false;
  bool apply = false;      // Apply when it has ended (done or stopped with a result)
  double stop_after = -1;  // press Stop this many seconds after the start
  bool requested() const { return !target.empty() || !curves.empty(); }
};
void add_calibrate_options(CLI::App& cli, CalibrateRequest& r);

// Starts a calibration of the edited config (opens the workspace); false + app.message on
// bad input (target file line/column, free key, bound).
bool start_calibration(StudioApp& app, const CalibrateRequest& r);
void poll_calibration(StudioApp& app);  // every frame: the latest progress, the end
void draw_calibrate_tab(StudioApp& app);
void draw_calibrate_window(StudioApp& app, ImVec2 pos, ImVec2 size);  // when open
// Puts the calibrated set (or the best so far) into app.edit; false when there is none.
bool apply_calibration(StudioApp& app);
bool calibration_finished(const StudioApp& app);
// "calibration state=done exit=0 candidates=9 tests=14 best=0.000434 applied=1 dir=..."
std::string calibration_summary(const StudioApp& app);
// `, "calibration": {...}` for the --report JSON ("" when no calibration was started).
std::string calibration_report_json(const StudioApp& app);

}  // namespace triax::studio
