#include "app/studio/calibrate_report.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/studies/calibration/parameter_space.hpp"
#include "app/studio/calibrate_state.hpp"
#include "app/studio/studio_app.hpp"

namespace triax::studio {

std::string calibration_summary(const StudioApp& app) {
  if (!app.calibrate || !app.calibrate->view) return "calibration none";
  const CalibratePanelState& s = *app.calibrate;
  const CalibrationProgress& v = *s.view;
  char b[96];
  std::snprintf(b, sizeof b, "%.6g", v.best_objective);
  return std::string("calibration state=") + calibration_state_name(v.state) +
         " exit=" + std::to_string(v.exit_code) +
         " candidates=" + std::to_string(v.candidates.size()) +
         " tests=" + std::to_string(v.tests.size()) + " best=" + b +
         " applied=" + (s.applied ? "1" : "0") + " dir=" + s.session->setup().out_dir;
}

std::string calibration_report_json(const StudioApp& app) {
  if (!app.calibrate || !app.calibrate->view) return "";
  const CalibratePanelState& s = *app.calibrate;
  const CalibrationProgress& v = *s.view;
  using json = nlohmann::json;
  auto num = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  json j;
  j["state"] = calibration_state_name(v.state);
  j["exit_code"] = v.exit_code;
  j["out_dir"] = s.session->setup().out_dir;
  j["candidates"] = v.candidates.size();
  j["tests"] = v.tests.size();
  j["best_candidate"] = v.best_candidate;
  j["best_objective"] = num(v.best_objective);
  j["verified"] = v.verified;
  j["within_tolerance"] = v.within_tolerance;
  json cal = json::object(), before = json::object(), edit = json::object();
  for (size_t p = 0; p < v.params.size(); ++p) {
    if (p < v.calibrated.size()) cal[v.params[p].key] = v.calibrated[p];
    try {
      edit[v.params[p].key] = studies::config_number(app.edit, v.params[p].key);
    } catch (const std::exception&) {
    }
  }
  for (const auto& [k, val] : s.before_values) before[k] = val;
  j["calibrated"] = cal;
  j["applied"] = s.applied;
  j["before_apply"] = before;
  j["edit"] = edit;  // the Parameters panel's values now
  j["error"] = v.error;
  return ", \"calibration\": " + j.dump();
}

}  // namespace triax::studio
