// Parameters: every micro parameter, the sample and the test, with units, ranges and
// tooltips; presets; load/save TOML. SI inside, kPa/MPa/%/deg here at the edge.
// Parameters safe mid-run (mu, beta, eta, damping, strain rate) are sent to the running
// test at once; other changes ask for a restart.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/formats/config_file.hpp"
#include "app/formats/results_file.hpp"
#include "app/studio/studio_app.hpp"

namespace triax::studio {

namespace {

constexpr float kInputWidth = 118;

// A double shown as si * scale in [lo, hi] display units; returns true when edited.
bool field(const char* label, double* si, double scale, double lo, double hi, const char* fmt,
           const char* tip, bool live = false) {
  double v = *si * scale;
  ImGui::SetNextItemWidth(kInputWidth);
  // Values follow the typing; the range clamp and the "changed" report (which sends live
  // commands) wait until the field is left, so typing "0.3" is not clamped at "0".
  if (ImGui::InputDouble(label, &v, 0, 0, fmt)) *si = v / scale;
  const bool changed = ImGui::IsItemDeactivatedAfterEdit();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s\nrange %g .. %g%s", tip, lo, hi,
                      live ? "\napplies to a running test at the next step boundary" : "");
  if (live) {
    ImGui::SameLine();
    ImGui::TextColored({0.4f, 0.85f, 0.5f, 1}, "live");
  }
  if (changed) *si = std::clamp(*si * scale, lo, hi) / scale;
  return changed;
}

bool int_field(const char* label, int64_t* value, int64_t lo, int64_t hi, const char* tip) {
  ImGui::SetNextItemWidth(kInputWidth);
  ImGui::InputScalar(label, ImGuiDataType_S64, value);
  const bool changed = ImGui::IsItemDeactivatedAfterEdit();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s\nrange %lld .. %lld", tip, static_cast<long long>(lo),
                      static_cast<long long>(hi));
  if (changed) *value = std::clamp(*value, lo, hi);
  return changed;
}

// The config with the live parameters taken from `live`: equal TOML means that only
// live parameters differ.
bool needs_restart(const TriaxConfig& edit, const TriaxConfig& running) {
  TriaxConfig a = edit;
  a.material.mu_deg = running.material.mu_deg;
  a.material.beta = running.material.beta;
  a.material.eta = running.material.eta;
  a.material.damping = running.material.damping;
  a.test.strain_rate = running.test.strain_rate;
  try {
    return to_toml(a) != to_toml(running);
  } catch (const std::exception&) {
    return false;
  }
}

void load_preset(StudioApp& app, const char* file, const char* what) {
  const std::string path = app.assets_dir + "/configs/" + file;
  try {
    app.edit = load_config_file(path);
    app.config_path = path;
    app.say(std::string("preset: ") + what + " (" + path + ")");
  } catch (const std::exception& e) {
    app.say(std::string("preset ") + what + ": " + e.what(), true);
  }
}

}  // namespace

bool apply_preset(StudioApp& app, const std::string& name) {
  if (name == "labenne") {
    load_preset(app, "labenne.toml", "Labenne sand (paper)");
  } else if (name == "quick") {
    load_preset(app, "quick.toml", "quick sample");
  } else if (name == "labenne-calibrated") {
    load_preset(app, "labenne_calibrated.toml", "Labenne sand, calibrated (linear law)");
  } else if (name == "labenne-hertz-calibrated") {
    load_preset(app, "labenne_hertz_calibrated.toml", "Labenne sand, calibrated (Hertz-Mindlin)");
  } else if (name == "no-rolling") {  // as the "No rolling (b=0)" button
    app.edit.material.beta = 0;
    app.say("beta = 0: no rolling resistance (same sample and seed)");
  } else {
    return false;
  }
  return true;
}

void draw_parameters_panel(StudioApp& app, ImVec2 pos, ImVec2 size) {
  place_window(pos, size);
  if (!ImGui::Begin("Parameters", nullptr, kTiledWindow)) {
    ImGui::End();
    return;
  }
  TriaxConfig& c = app.edit;
  const RunState rs = app.live.status.state;
  const bool active = rs == RunState::Running || rs == RunState::Paused;

  // Presets and files.
  if (ImGui::Button("Labenne")) load_preset(app, "labenne.toml", "Labenne sand (paper)");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The paper's Table 2 micro parameters and its 10,648-sphere sample");
  ImGui::SameLine();
  if (ImGui::Button("Quick")) load_preset(app, "quick.toml", "quick sample");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("A small sample (~1,500 spheres), about a minute");
  ImGui::SameLine();
  if (ImGui::Button("No rolling (b=0)")) {
    c.material.beta = 0;
    app.say("beta = 0: no rolling resistance (same sample and seed)");
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "The current parameters with beta = 0: keep a run with beta = 0.12,\n"
        "then run this one to see the lower peak without rolling resistance");
  if (ImGui::Button("Calibrated"))
    load_preset(app, "labenne_calibrated.toml", "Labenne sand, calibrated (linear law)");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Labenne sand calibrated by triax calibrate against the lab table (linear law,\n"
        "porosity free): docs/calibration.md gives the command and its verification");
  ImGui::SameLine();
  if (ImGui::Button("Calibrated HM"))
    load_preset(app, "labenne_hertz_calibrated.toml", "Labenne sand, calibrated (Hertz-Mindlin)");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Labenne sand calibrated under the Hertz-Mindlin law (porosity free):\n"
        "docs/calibration.md gives the command and its verification");
  ImGui::SetNextItemWidth(-110);
  ImGui::InputTextWithHint("##cfgpath", "config.toml", &app.config_path);
  ImGui::SameLine();
  if (ImGui::Button("Load")) {
    try {
      app.edit = load_config_file(app.config_path);
      app.say("loaded " + app.config_path);
    } catch (const std::exception& e) {
      app.say(e.what(), true);
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Save")) {
    try {
      validate_config(c);
      write_text_file(app.config_path, to_toml(c));
      app.say("saved " + app.config_path);
    } catch (const std::exception& e) {
      app.say(e.what(), true);
    }
  }
  if (active && needs_restart(c, app.live.config)) {
    ImGui::TextColored({1, 0.75f, 0.3f, 1}, "Changed parameters need a restart.");
    ImGui::SameLine();
    if (ImGui::SmallButton("Restart")) app.start_run();
  }

  ImGui::BeginChild("params", ImVec2(0, 0), false);
  ImGui::PushItemWidth(kInputWidth);
  Material& m = c.material;
  if (ImGui::CollapsingHeader("Material (contact law)", ImGuiTreeNodeFlags_DefaultOpen)) {
    int law = m.contact_law == ContactLaw::HertzMindlin ? 1 : 0;
    ImGui::SetNextItemWidth(kInputWidth);
    if (ImGui::Combo("contact law", &law, "linear\0Hertz-Mindlin\0"))
      m.contact_law = law == 1 ? ContactLaw::HertzMindlin : ContactLaw::Linear;
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "linear: the paper's springs Kn, Ks = alpha Kn (eqs. 5-7)\n"
          "Hertz-Mindlin: Fn = 4/3 E* sqrt(R*) Un^1.5, Ks = 8 G* sqrt(R* Un) from the grains'\n"
          "E and nu; mu, beta, eta act alike (kr = beta Ks r^2 with the current Ks)");
    const bool hertz = m.contact_law == ContactLaw::HertzMindlin;
    if (hertz) {
      field("E grain [GPa]", &m.young, 1e-9, 0.001, 1e4, "%.1f",
            "Young's modulus of the grain material (Hertz-Mindlin)");
      field("nu grain", &m.poisson, 1, 0, 0.5, "%.3f",
            "Poisson ratio of the grains; fixes Ks/Kn = 2(1-nu)/(2-nu) (alpha is unused)");
    } else {
      field("kn [MPa]", &m.kn, 1e-6, 1, 1e6, "%.1f",
            "Normal contact stiffness modulus kn (Kn = kn r for equal spheres; eq. 6)");
      field("alpha = ks/kn", &m.alpha, 1, 0.001, 1, "%.3f", "Shear to normal stiffness ratio");
    }
    if (field("mu [deg]", &m.mu_deg, 1, 0, 60, "%.1f", "Inter-particle friction angle", true) &&
        active)
      app.sim.send({Command::Kind::SetFriction, m.mu_deg});
    bool roll =
        field("beta", &m.beta, 1, 0, 10, "%.3f",
              "Rolling stiffness coefficient, kr = beta Ks r^2 (0: no rolling resistance)", true);
    roll |= field("eta", &m.eta, 1, 0, 10, "%.3f", "Plastic moment coefficient, Mpl = eta r |Fn|",
                  true);
    if (roll && active) app.sim.send({Command::Kind::SetRolling, m.beta, m.eta});
    if (field("damping", &m.damping, 1, 0, 0.99, "%.2f", "Cundall local non-viscous damping",
              true) &&
        active)
      app.sim.send({Command::Kind::SetDamping, m.damping});
    field("density [kg/m3]", &m.density, 1, 100, 20000, "%.0f", "Grain density");
    if (!hertz) {
      int reading = m.stiffness_reading == StiffnessReading::Paper ? 0 : 1;
      ImGui::SetNextItemWidth(kInputWidth);
      if (ImGui::Combo("stiffness reading", &reading, "paper\0full\0"))
        m.stiffness_reading = reading == 0 ? StiffnessReading::Paper : StiffnessReading::Full;
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "paper: Kn = knA knB/(knA+knB) r (the text of eq. 6)\n"
            "full: Kn = kn r for equal kn (twice as stiff)");
    }
    field("wall mu [deg]", &c.wall.mu_deg, 1, 0, 60, "%.1f",
          "Wall friction angle (the paper's walls are smooth: 0)");
  }
  SampleConfig& s = c.sample;
  if (ImGui::CollapsingHeader("Sample", ImGuiTreeNodeFlags_DefaultOpen)) {
    int_field("spheres", &s.count, 10, 500000, "Number of spheres");
    field("porosity", &s.porosity, 1, 0.301, 0.599, "%.3f",
          "Target porosity reached by radius expansion");
    field("r min [mm]", &s.r_min, 1e3, 0.01, 1e4, "%.1f", "Smallest radius (truncation)");
    field("r max [mm]", &s.r_max, 1e3, 0.01, 1e4, "%.1f", "Largest radius (truncation)");
    field("Weibull shape", &s.weibull_shape, 1, 0.1, 50, "%.2f", "Shape k of the radii");
    field("Weibull scale [mm]", &s.weibull_scale, 1e3, 0.01, 1e4, "%.1f",
          "Scale lambda of the radii");
    int64_t seed = static_cast<int64_t>(s.seed);
    if (int_field("seed", &seed, 0, INT64_MAX, "Random seed: same seed, same sample"))
      s.seed = static_cast<uint64_t>(seed);
    double w = s.size.x(), hgt = s.size.y();
    bool dim = field("width x,z [m]", &w, 1, 0.01, 1000, "%.2f", "Prism width (x and z)");
    dim |= field("height y [m]", &hgt, 1, 0.01, 1000, "%.2f", "Prism height (axial, y)");
    if (dim) s.size = Vec3(w, hgt, w);
    ImGui::SetNextItemWidth(kInputWidth);
    ImGui::InputTextWithHint("packing file", "(generate)", &s.packing_file);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "Start from a packing file (../shared/data format) instead of\n"
          "generating the sample; leave empty to generate");
  }
  TestConfig& t = c.test;
  if (ImGui::CollapsingHeader("Test", ImGuiTreeNodeFlags_DefaultOpen)) {
    field("sigma3 [kPa]", &t.sigma3, 1e-3, 1, 1e5, "%.1f", "Confining pressure");
    field("final eps1 [%]", &t.axial_strain_max, 100, 0.1, 60, "%.2f",
          "Axial strain at which the shear stage stops");
    ImGui::Checkbox("end past the peak", &t.stop_past_peak);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "End the shear once the peak and the steepest dilatancy are behind\n"
          "(test.stop_past_peak): phi and psi as at the final eps1, in fewer steps");
    field("inertial number I", &t.inertial_number, 1, 1e-6, 0.1, "%.2e",
          "Sets the strain rate: I = rate d50 sqrt(rho / sigma3)");
    if (field("strain rate [1/s]", &t.strain_rate, 1, 0, 1e3, "%.4g",
              "Axial strain rate; 0 = from the inertial number", true) &&
        active && t.strain_rate > 0)
      app.sim.send({Command::Kind::SetStrainRate, t.strain_rate});
    field("record every [%]", &t.record_interval, 100, 1e-3, 5, "%.3f",
          "Axial strain between curve points");
    field("snapshot every [%]", &t.snapshot_interval, 100, 0, 50, "%.2f",
          "Axial strain between stored snapshots (replay, results.h5); 0 = none");
    field("E/nu fit up to [%]", &t.small_strain, 100, 0.01, 5, "%.2f",
          "Upper end of the elastic fit range for E and nu");
    int threads = t.threads;
    ImGui::SetNextItemWidth(kInputWidth);
    if (ImGui::InputInt("threads", &threads)) t.threads = std::clamp(threads, 0, 256);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Engine threads (0: all cores)");
  }
  ImGui::PopItemWidth();
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace triax::studio
