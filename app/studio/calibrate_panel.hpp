// The Calibrate panel: `triax calibrate` inside the studio. A "Calibrate" tab in the
// bottom-right window (start / stop / apply, the state) and the calibration workspace, a
// window over the middle and right columns: the target table, the free parameters and their
// bounds, jobs, budget, screening, output folder; the live table of DEM tests, the best
// error against the candidate, the best candidate's curves over the lab values and E, nu,
// phi, psi against sigma3. "Apply" puts the calibrated set into the edited config (the
// Parameters panel), so the next Run uses it. This file only draws: what it edits and
// controls is calibrate_state.hpp, the calibration runs in a CalibrateSession, and the
// scripted mode (--calibrate) is in script_runner.hpp.
#pragma once
#include <imgui.h>

#include "app/studio/calibrate_state.hpp"  // what it draws; poll_calibration, apply

namespace triax::studio {

class StudioApp;

void draw_calibrate_tab(StudioApp& app);
void draw_calibrate_window(StudioApp& app, ImVec2 pos, ImVec2 size);  // when open

}  // namespace triax::studio
