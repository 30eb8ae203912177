// What the studio says of its calibration when it ends (the scripted mode's stdout line and
// the --report JSON), from the Calibrate panel's state.
#pragma once
#include <string>

namespace triax::studio {

class StudioApp;

// "calibration state=done exit=0 candidates=9 tests=14 best=0.000434 applied=1 dir=..."
std::string calibration_summary(const StudioApp& app);
// `, "calibration": {...}` for the --report JSON ("" when no calibration was started).
std::string calibration_report_json(const StudioApp& app);

}  // namespace triax::studio
