#include "app/studio/calibrate_state.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "app/formats/config_file.hpp"
#include "app/studies/calibration/parameter_space.hpp"
#include "app/studio/studio_app.hpp"

namespace triax::studio {

namespace {

using Clock = std::chrono::steady_clock;

std::string fmtg(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// The CLI's default bounds for the edited config (ParameterSpace), refreshed when the base
// values change; fields the user did not touch follow them.
void refresh_default_bounds(CalibratePanelState& s, const TriaxConfig& base) {
  std::vector<std::string> names, keys;
  for (FreeField& f : s.fields) {
    if (f.key.empty()) f.key = studies::ParameterSpace::resolve_key(f.name);
    names.push_back(f.name);
    keys.push_back(f.key);
  }
  const std::vector<double> now = studies::config_numbers(base, keys);
  bool same = true;
  for (size_t k = 0; k < s.fields.size(); ++k) same = same && now[k] == s.fields[k].start;
  if (same) return;
  try {
    const studies::ParameterSpace space(base, names, {});
    for (size_t k = 0; k < s.fields.size(); ++k) {
      FreeField& f = s.fields[k];
      const studies::FreeParameter& p = space.params()[k];
      const bool untouched = f.lo == f.def_lo && f.hi == f.def_hi;
      f.def_lo = p.lo;
      f.def_hi = p.hi;
      f.log_scale = p.log_scale;
      if (untouched) f.lo = f.def_lo, f.hi = f.def_hi;
      f.start = now[k];  // unclamped, as the config has it
    }
  } catch (const std::exception&) {
    // An invalid edit in progress: keep the previous defaults.
  }
}

std::string new_out_dir(const StudioApp& app, int serial) {
  char stamp[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
  return (std::filesystem::path(app.results_dir) /
          ("calibration-" + std::string(stamp) + "-" + std::to_string(serial)))
      .string();
}

}  // namespace

CalibratePanelState::CalibratePanelState()
    : fields{{"kn", "kn (Pa)", "Normal contact stiffness modulus: sets E nearly linearly"},
             {"alpha", "alpha", "Shear / normal stiffness ratio: sets nu"},
             {"mu", "mu (deg)", "Inter-particle friction angle: the peak and the dilatancy"},
             {"beta", "beta", "Rolling stiffness coefficient: the peak (and E)"},
             {"eta", "eta", "Plastic moment coefficient: the post-peak"},
             {"young", "E grain", "Hertz-Mindlin: Young's modulus of the grains (Pa): sets E"},
             {"poisson", "nu grain", "Hertz-Mindlin: Poisson ratio of the grains: Ks/Kn, so nu"},
             {"porosity", "porosity",
              "The sample's, not a micro parameter: each candidate grows its own sample\n"
              "(looser: lower nu, phi, psi and E)",
              false}} {
  options.jobs = 2;  // the studio's default: two DEM tests at once
}

CalibratePanelState& calibrate_state(StudioApp& app) {
  if (!app.calibrate) {
    app.calibrate = std::make_shared<CalibratePanelState>();
    app.calibrate->options.target_path = app.assets_dir + "/reference/labenne_sand_experiment.csv";
  }
  refresh_default_bounds(*app.calibrate, app.edit);
  return *app.calibrate;
}

void load_target(CalibratePanelState& s) {
  s.loaded_path = s.options.target_path;
  s.target = {};
  s.target_error.clear();
  if (s.options.target_path.empty()) return;  // curves alone
  try {
    s.target = studies::load_target_table(s.options.target_path);
  } catch (const std::exception& e) {
    s.target_error = e.what();
  }
}

void load_curves(CalibratePanelState& s) {
  s.loaded_curves = s.options.curves_path;
  s.curves = {};
  s.curves_error.clear();
  if (s.options.curves_path.empty()) return;
  try {
    s.curves = studies::load_target_curves(s.options.curves_path);
  } catch (const std::exception& e) {
    s.curves_error = e.what();
  }
}

bool shown_for(const FreeField& f, const TriaxConfig& base) {
  const bool hertz = base.material.contact_law == ContactLaw::HertzMindlin;
  const std::string n = f.name;
  if (n == "kn" || n == "alpha") return !hertz;
  if (n == "young" || n == "poisson") return hertz;
  return true;
}

void set_free_fields(CalibratePanelState& s, const TriaxConfig& base,
                     const std::vector<std::string>& free, const std::vector<std::string>& bounds) {
  for (FreeField& f : s.fields) f.on = std::find(free.begin(), free.end(), f.name) != free.end();
  try {  // and the bounds asked (a bad one is refused, with its message, at the start)
    const studies::ParameterSpace space(base, free, bounds);
    for (const studies::FreeParameter& p : space.params())
      for (FreeField& f : s.fields)
        if (f.key == p.key) f.lo = p.lo, f.hi = p.hi;
  } catch (const std::exception&) {
  }
}

CalibrationSetup setup_from_fields(const StudioApp& app, const CalibratePanelState& s) {
  CalibrationSetup c;
  static_cast<studies::CalibrationOptions&>(c) = s.options;
  c.base = app.edit;
  c.config_origin = app.config_path;
  c.free.clear();
  c.bounds.clear();
  for (const FreeField& f : s.fields) {
    if (!f.on || !shown_for(f, app.edit)) continue;
    c.free.push_back(f.name);
    if (f.lo != f.def_lo || f.hi != f.def_hi) {
      char b[128];
      std::snprintf(b, sizeof b, "%s=%.17g:%.17g", f.name, f.lo, f.hi);
      c.bounds.push_back(b);
    }
  }
  return c;
}

bool calibration_busy(const CalibratePanelState& s) {
  return s.session && !s.finished_seen;
}

bool launch_calibration(StudioApp& app, CalibrationSetup setup) {
  CalibratePanelState& s = calibrate_state(app);
  if (calibration_busy(s)) {
    app.say("a calibration is already running: stop it first", true);
    return false;
  }
  s.session.reset();
  s.reach.reset();  // the next calibration's reach, when it has written one
  s.reach_time = {};
  ++s.serial;
  if (setup.out_dir.empty()) setup.out_dir = new_out_dir(app, s.serial);
  try {
    s.session = std::make_unique<CalibrateSession>(setup);
  } catch (const std::exception& e) {
    app.say(std::string("cannot start the calibration: ") + e.what(), true);
    return false;
  }
  s.view = s.session->progress();
  s.finished_seen = false;
  s.applied = false;
  s.applied_values.clear();
  s.before_values.clear();
  s.shown_rows = 0;
  s.started = Clock::now();
  s.window_open = true;
  std::string what;
  for (const std::string& f : setup.free) what += (what.empty() ? "" : ", ") + f;
  app.say("calibration of " + what + " started (" + std::to_string(setup.jobs) +
          " tests at once) in " + setup.out_dir);
  return true;
}

const char* calibration_outcome_text(const CalibrationProgress& v) {
  switch (v.state) {
    case CalibrationState::Running:
      return "running";
    case CalibrationState::Done:
      return v.within_tolerance ? "done, verified within tolerance"
                                : "done, verified (NOT within tolerance)";
    case CalibrationState::Stopped:
      return "stopped (exit 3): best so far written, not verified";
    case CalibrationState::Failed:
      return "failed";
  }
  return "";
}

const std::vector<double>* apply_values(const CalibrationProgress& v) {
  if (!v.calibrated.empty()) return &v.calibrated;
  if (!v.best_x.empty()) return &v.best_x;
  return nullptr;
}

void poll_calibration(StudioApp& app) {
  if (!app.calibrate || !app.calibrate->session) return;
  CalibratePanelState& s = *app.calibrate;
  const bool finished = s.session->finished();  // first: the progress then holds the end
  s.view = s.session->progress();
  // The reach's verdicts, once its files are there (before the search starts).
  {
    const std::filesystem::path rj =
        std::filesystem::path(s.session->setup().out_dir) / "reach.json";
    std::error_code ec;
    const auto t = std::filesystem::last_write_time(rj, ec);
    if (!ec && t != s.reach_time) {
      try {
        s.reach = plots::read_reach(s.session->setup().out_dir);
        s.reach_time = t;
      } catch (const std::exception&) {
        // reach.csv not written yet: next frame
      }
    }
  }
  const bool ended = finished && !s.finished_seen;
  if (ended) {
    s.finished_seen = true;
    const CalibrationProgress& v = *s.view;
    std::string m = std::string("calibration ") + calibration_outcome_text(v) + ": " +
                    std::to_string(v.tests.size()) + " DEM tests, " +
                    std::to_string(v.candidates.size()) + " candidates; " +
                    s.session->setup().out_dir;
    if (!v.calibrated.empty()) m += "/calibrated.toml";
    if (!v.error.empty()) m += ": " + v.error;
    app.say(m, v.state == CalibrationState::Failed);
  }
  if (s.on_poll) s.on_poll(app, ended);
}

bool apply_calibration(StudioApp& app) {
  if (!app.calibrate || !app.calibrate->view) return false;
  CalibratePanelState& s = *app.calibrate;
  const CalibrationProgress& v = *s.view;
  const std::vector<double>* vals = apply_values(v);
  if (!vals || vals->size() != v.params.size()) {
    app.say("nothing to apply: no candidate has completed yet", true);
    return false;
  }
  std::vector<std::string> sets;
  std::vector<std::pair<std::string, double>> before, after;
  for (size_t p = 0; p < v.params.size(); ++p) {
    char b[160];
    std::snprintf(b, sizeof b, "%s=%.17g", v.params[p].key.c_str(), (*vals)[p]);
    sets.push_back(b);
    after.push_back({v.params[p].key, (*vals)[p]});
    before.push_back({v.params[p].key, studies::config_number(app.edit, v.params[p].key)});
  }
  try {
    TriaxConfig c = parse_config(to_toml(app.edit), "calibrated set", sets);
    c.test.threads = app.edit.test.threads;
    app.edit = c;
  } catch (const std::exception& e) {
    app.say(std::string("cannot apply: ") + e.what(), true);
    return false;
  }
  s.applied = true;
  s.applied_values = after;
  s.before_values = before;
  std::string a;
  for (const auto& [k, val] : after) a += (a.empty() ? "" : ", ") + k + " = " + fmtg(val, 6);
  const char* which = v.state == CalibrationState::Done ? "the calibrated set"
                      : v.calibrated.empty()            ? "the best so far"
                                                        : "the best so far (not verified)";
  app.say("applied " + std::string(which) + " to the parameters: " + a + " (Run uses it)");
  return true;
}

bool calibration_finished(const StudioApp& app) {
  return app.calibrate && app.calibrate->session && app.calibrate->finished_seen;
}

}  // namespace triax::studio
