// The Calibrate panel and workspace (calibrate_panel.hpp). All ImGui calls here are on the
// GUI thread; the calibration itself runs in a CalibrateSession, whose immutable progress
// snapshots are taken once a frame in poll_calibration.
#include "app/studio/calibrate_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>

#include "app/plots/figures_reach.hpp"
#include "app/plots/imgui_canvas.hpp"
#include "app/studio/calibrate_curves.hpp"
#include "app/studio/calibrate_session.hpp"
#include "app/studio/calibrate_state.hpp"
#include "app/studio/plot.hpp"
#include "app/studio/studio_app.hpp"

namespace triax::studio {

namespace {

using studies::Measure;

const ImVec4 kRed{1, 0.42f, 0.42f, 1}, kYellow{1, 0.82f, 0.3f, 1}, kGreen{0.45f, 0.9f, 0.5f, 1},
    kBlue{0.5f, 0.8f, 1, 1};
constexpr plots::Color kLabColor = plots::rgba(240, 150, 40);

std::string fmtg(double v, int digits = 4) {
  if (!std::isfinite(v)) return "-";
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

// The state line's colour.
ImVec4 state_colour(CalibrationState st) {
  switch (st) {
    case CalibrationState::Running:
      return kBlue;
    case CalibrationState::Done:
      return kGreen;
    case CalibrationState::Stopped:
      return kYellow;
    case CalibrationState::Failed:
      return kRed;
  }
  return kBlue;
}

void draw_status(const CalibratePanelState& s) {
  if (!s.view) {
    ImGui::TextDisabled("No calibration yet.");
    return;
  }
  const CalibrationProgress& v = *s.view;
  ImGui::TextColored(state_colour(v.state), "%s", calibration_outcome_text(v));
  ImGui::SameLine();
  ImGui::Text("phase %s%s%s  %zu candidates, %zu tests, %.0f s", v.phase.c_str(),
              v.level.empty() ? "" : " @ ", v.level.c_str(), v.candidates.size(), v.tests.size(),
              v.wall_seconds);
  if (v.best_candidate >= 0) {
    std::string xs;
    for (size_t p = 0; p < v.best_x.size() && p < v.params.size(); ++p)
      xs += (p ? "  " : "") + v.params[p].name + " " + fmtg(v.best_x[p], 5);
    ImGui::Text("best: candidate %lld, error %s  %s", static_cast<long long>(v.best_candidate),
                fmtg(v.best_objective, 4).c_str(), xs.c_str());
  }
  if (!v.error.empty()) ImGui::TextColored(kRed, "%s", v.error.c_str());
  if (s.session) ImGui::TextDisabled("folder %s", s.session->setup().out_dir.c_str());
  if (s.applied) {
    std::string a;
    for (const auto& [k, val] : s.applied_values)
      a += (a.empty() ? "" : ", ") + k + " = " + fmtg(val, 6);
    ImGui::TextColored(kGreen, "applied to the parameters: %s", a.c_str());
  }
}

void draw_buttons(StudioApp& app, CalibratePanelState& s) {
  if (calibration_busy(s)) {
    ImGui::BeginDisabled(s.session->stop_requested());
    if (ImGui::Button(s.session->stop_requested() ? "Stopping..." : "Stop")) s.session->stop();
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "As Ctrl-C in `triax calibrate`: running tests stop at a step boundary,\n"
          "the best so far is written (calibrated.toml, not verified)");
  } else {
    if (s.session && s.view && s.view->state == CalibrationState::Stopped) {
      // The CLI's rerun with the same arguments: the journal replays what was done.
      if (ImGui::Button("Continue")) launch_calibration(app, s.session->setup());
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "Runs the stopped calibration again with the same arguments and folder:\n"
            "the DEM tests in its journal are replayed, the rest run");
      ImGui::SameLine();
    }
    if (ImGui::Button("Start calibration")) launch_calibration(app, setup_from_fields(app, s));
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "Calibrates the edited parameters (Parameters panel) against the target\n"
          "table, as `triax calibrate` does; an output folder that holds a\n"
          "journal of the same calibration continues it");
  }
  ImGui::SameLine();
  const std::vector<double>* vals = s.view ? apply_values(*s.view) : nullptr;
  ImGui::BeginDisabled(!vals);
  const bool final_set = s.view && s.view->state == CalibrationState::Done;
  if (ImGui::Button(final_set ? "Apply" : "Apply best so far")) apply_calibration(app);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "Puts the calibrated values into the Parameters panel: the next Run uses them");
}

// -- the setup column -------------------------------------------------------------------

// A target file's path field with its "load" button: true when the file is to be (re)read
// (Enter, the button, or the path changed while no field is being edited).
bool file_field(const char* id, const char* hint, const char* tip, std::string& path,
                const std::string& loaded, bool locked) {
  bool load = loaded != path && !ImGui::IsAnyItemActive();
  ImGui::PushID(id);
  ImGui::BeginDisabled(locked);
  ImGui::SetNextItemWidth(std::max(120.0f, ImGui::GetContentRegionAvail().x - 52));
  load |= ImGui::InputTextWithHint("##path", hint, &path, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
  ImGui::SameLine();
  load |= ImGui::Button("load");
  ImGui::PopID();
  return load;
}

// The optional measured curves: a file field and a line per curve (or the file's error).
void draw_curves_file(CalibratePanelState& s, bool locked) {
  if (file_field("curves", "target curves (CSV, optional)",
                 "Measured curves, one row per point: sigma3_kPa, axial_strain (a fraction) and\n"
                 "deviator_kPa and/or volumetric_strain (contraction +). Each curve is one more\n"
                 "error term: its RMS misfit as a fraction of its scale (tolerance 10 %)",
                 s.options.curves_path, s.loaded_curves, locked))
    load_curves(s);
  ImGui::PushTextWrapPos(0);
  if (!s.curves_error.empty()) ImGui::TextColored(kRed, "%s", s.curves_error.c_str());
  for (const studies::TargetCurve& c : s.curves.curves)
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kLabColor),
                       "curve %.0f kPa: %d q, %d epsv points to eps1 = %.3g %%", c.sigma3 / 1e3,
                       c.count(studies::CurveQuantity::Deviator),
                       c.count(studies::CurveQuantity::Volumetric), c.eps1.back() * 100);
  ImGui::PopTextWrapPos();
}

void draw_target(CalibratePanelState& s, bool locked) {
  if (file_field("target", "target table (CSV)",
                 "Laboratory table: sigma3_kPa and any of young_modulus_MPa, poisson_ratio,\n"
                 "peak_friction_angle_deg, dilatancy_angle_deg (weight_* columns optional)",
                 s.options.target_path, s.loaded_path, locked))
    load_target(s);
  draw_curves_file(s, locked);
  if (!s.target_error.empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(kRed, "%s", s.target_error.c_str());
    ImGui::PopTextWrapPos();
    return;
  }
  const ImGuiTableFlags tf =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchSame;
  if (!s.target.rows.empty() && ImGui::BeginTable("target", 5, tf)) {
    for (const char* h : {"sigma3 kPa", "E MPa", "nu", "phi deg", "psi deg"})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const studies::TargetRow& r : s.target.rows) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%.0f", r.sigma3 / 1e3);
      const double shown[4] = {r.get(Measure::E) / 1e6, r.get(Measure::Nu), r.get(Measure::Phi),
                               r.get(Measure::Psi)};
      for (double v : shown) {
        ImGui::TableNextColumn();
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kLabColor), "%s", fmtg(v, 4).c_str());
      }
    }
    ImGui::EndTable();
  }
}

void draw_free_fields(CalibratePanelState& s, const TriaxConfig& base, bool locked) {
  ImGui::BeginDisabled(locked);
  const ImGuiTableFlags tf = ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
  if (ImGui::BeginTable("free", 4, tf)) {
    ImGui::TableSetupColumn("free", ImGuiTableColumnFlags_WidthFixed, 86);
    ImGui::TableSetupColumn("start");
    ImGui::TableSetupColumn("lower bound");
    ImGui::TableSetupColumn("upper bound");
    ImGui::TableHeadersRow();
    for (size_t k = 0; k < s.fields.size(); ++k) {
      FreeField& f = s.fields[k];
      if (!shown_for(f, base)) continue;
      ImGui::PushID(static_cast<int>(k));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Checkbox(f.label, &f.on);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.tip);
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s", fmtg(f.start, 3).c_str());
      ImGui::BeginDisabled(!f.on);
      ImGui::TableNextColumn();
      ImGui::SetNextItemWidth(-1);
      ImGui::InputDouble("##lo", &f.lo, 0, 0, "%.4g");
      ImGui::TableNextColumn();
      ImGui::SetNextItemWidth(-1);
      ImGui::InputDouble("##hi", &f.hi, 0, 0, "%.4g");
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("default %s .. %s (as `triax calibrate`)%s", fmtg(f.def_lo, 6).c_str(),
                          fmtg(f.def_hi, 6).c_str(), f.log_scale ? "; searched in log scale" : "");
      ImGui::EndDisabled();
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  if (ImGui::SmallButton("default bounds"))
    for (FreeField& f : s.fields) f.lo = f.def_lo, f.hi = f.def_hi;
  ImGui::EndDisabled();
}

void draw_options(CalibratePanelState& s, bool locked) {
  ImGui::BeginDisabled(locked);
  ImGui::SetNextItemWidth(80);
  ImGui::InputInt("jobs", &s.options.jobs);
  s.options.jobs = std::clamp(s.options.jobs, 1, 64);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("DEM tests run at once (each with cores/jobs threads)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  ImGui::InputDouble("budget min", &s.options.budget_minutes, 0, 0, "%.0f");
  s.options.budget_minutes = std::max(s.options.budget_minutes, 0.1);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Wall time of the search; the verification follows");
  ImGui::SetNextItemWidth(80);
  ImGui::InputScalar("screen count", ImGuiDataType_S64, &s.options.screen_count);
  s.options.screen_count = std::max<int64_t>(s.options.screen_count, -1);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Spheres of the screening sample: -1 automatic (count/5 when >= 1000),\n"
        "0 none");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  ImGui::InputInt("refine evals", &s.options.refine_evaluations);
  s.options.refine_evaluations = std::clamp(s.options.refine_evaluations, 0, 100000);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("NLopt candidates of the refinement at most");
  ImGui::SetNextItemWidth(80);
  double pct = s.options.elastic_strain * 100;
  if (ImGui::InputDouble("elastic strain %", &pct, 0, 0, "%.2f"))
    s.options.elastic_strain = std::clamp(pct / 100, 0.001, 0.1);
  ImGui::SameLine();
  // The search strategy (`triax calibrate --strategy`).
  static constexpr const char* kStrategies[] = {"staged", "surrogate", "fast"};
  int strategy = 0;
  for (int k = 0; k < 3; ++k)
    if (s.options.strategy == kStrategies[k]) strategy = k;
  ImGui::SetNextItemWidth(100);
  if (ImGui::Combo("strategy", &strategy, kStrategies, 3))
    s.options.strategy = kStrategies[strategy];
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "staged: Gauss-Newton phases on the screen sample, space mapping, BOBYQA to the budget\n"
        "surrogate: a screen design, then a trust region on modelled residuals\n"
        "fast: E and nu on the full sample (1 %% shears), phi and psi on the screen one\n"
        "shifted by full points; space mapping, no BOBYQA (Labenne: minutes, not an hour)");
  ImGui::Checkbox("sensitivity", &s.options.sensitivity);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("After the verification: each free key alone around the result (Fig. 11)");
  ImGui::SetNextItemWidth(std::max(120.0f, ImGui::GetContentRegionAvail().x - 70));
  ImGui::InputTextWithHint("output", "studio-out/calibration-<time>", &s.options.out_dir);
  ImGui::EndDisabled();
}

// -- results ----------------------------------------------------------------------------

struct Columns {  // per-frame storage the series' spans point into
  std::deque<std::vector<double>> store;
  std::span<const double> add(std::vector<double> v) {
    store.push_back(std::move(v));
    return store.back();
  }
};

void draw_objective_plot(const CalibrationProgress& v, ImVec2 size) {
  Columns cols;
  std::vector<double> xd, yd, xo, yo, xb, yb;
  for (const CalibrationCandidatePoint& c : v.candidates) {
    if (c.ok && std::isfinite(c.objective) && c.objective > 0) {
      (c.decisive ? xd : xo).push_back(static_cast<double>(c.id));
      (c.decisive ? yd : yo).push_back(std::log10(c.objective));
    }
    if (std::isfinite(c.best_objective) && c.best_objective > 0) {
      xb.push_back(static_cast<double>(c.id));
      yb.push_back(std::log10(c.best_objective));
    }
  }
  std::vector<PlotSeries> s;
  s.push_back({"candidate", cols.add(xd), cols.add(yd), palette_color(2), SeriesStyle::Markers});
  if (!xo.empty())
    s.push_back({"other level", cols.add(xo), cols.add(yo), plots::rgba(150, 150, 150),
                 SeriesStyle::Markers});
  s.push_back(
      {"best so far", cols.add(xb), cols.add(yb), IM_COL32(255, 255, 255, 255), SeriesStyle::Line});
  PlotOptions o;
  o.x_label = "candidate";
  o.y_label = "log10 error (0: at tolerance)";
  o.x_include_zero = true;
  o.y_include_zero = true;
  draw_plot("cal-objective", o, s, size);
}

void cell(const char* fmt, double v) {
  ImGui::TableNextColumn();
  if (std::isfinite(v))
    ImGui::Text(fmt, v);
  else
    ImGui::TextDisabled("-");
}

void draw_tests_table(CalibratePanelState& s, const CalibrationProgress& v, ImVec2 size) {
  const int np = static_cast<int>(v.params.size());
  // Two more columns with target curves: their misfits in % of the measured scale.
  const bool curves = s.session && !s.session->curves().curves.empty();
  const int ncol = 4 + np + 11 + (curves ? 2 : 0);
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_ScrollX |
                                ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_Resizable;
  if (!ImGui::BeginTable("cal-tests", ncol, flags, size)) return;
  ImGui::TableSetupScrollFreeze(1, 1);
  for (const char* h : {"#", "phase", "level", "cand"}) ImGui::TableSetupColumn(h);
  for (const auto& p : v.params) ImGui::TableSetupColumn(p.name.c_str());
  for (const char* h : {"s3 kPa", "E MPa", "nu", "phi", "psi", "dE %", "dnu %", "dphi", "dpsi"})
    ImGui::TableSetupColumn(h);
  if (curves) ImGui::TableSetupColumn("q fit %"), ImGui::TableSetupColumn("epsv fit %");
  for (const char* h : {"wall s", "source"}) ImGui::TableSetupColumn(h);
  ImGui::TableHeadersRow();
  const bool follow = ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 2;
  for (const CalibrationTestRow& r : v.tests) {
    ImGui::TableNextRow();
    const bool best = r.candidate == v.best_candidate;
    if (best) ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 230, 120, 255));
    ImGui::TableNextColumn();
    ImGui::Text("%lld", static_cast<long long>(r.evaluation));
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.phase.c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.level.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%lld%s", static_cast<long long>(r.candidate), best ? " *" : "");
    for (int p = 0; p < np; ++p)
      cell("%.4g", p < static_cast<int>(r.params.size()) ? r.params[p] : NAN);
    cell("%.0f", r.sigma3 / 1e3);
    const MacroParameters& m = r.macro;
    cell("%.2f", m.young_modulus / 1e6);
    cell("%.3f", m.poisson_ratio);
    cell("%.2f", m.peak_friction_deg);
    cell("%.2f", m.dilatancy_deg);
    cell("%+.1f", r.error_terms[0] * 100);
    cell("%+.1f", r.error_terms[1] * 100);
    cell("%+.2f", r.error_terms[2]);
    cell("%+.2f", r.error_terms[3]);
    if (curves) cell("%.1f", r.curve_terms[0] * 100), cell("%.1f", r.curve_terms[1] * 100);
    cell("%.1f", r.wall_seconds);
    ImGui::TableNextColumn();
    if (r.ok) {
      ImGui::TextUnformatted(r.source.c_str());
    } else {
      ImGui::TextColored(kRed, "%s", r.error == "stopped" ? "stopped" : "failed");
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", r.error.c_str());
    }
    if (best) ImGui::PopStyleColor();
  }
  if (v.tests.size() != s.shown_rows && follow) ImGui::SetScrollHereY(1.0f);
  s.shown_rows = v.tests.size();
  ImGui::EndTable();
}

void draw_curves(const CalibrationProgress& v, const studies::TargetTable& target,
                 const studies::TargetCurves& measured, ImVec2 size) {
  std::string what = "no candidate yet";
  const std::vector<ShownCurve> shown = best_curves(v, &what);
  Columns cols;
  std::vector<PlotSeries> q, ev;
  const double x_end = curves_end(shown);
  auto pressure_colour = [&](double sigma3) {
    for (size_t k = 0; k < target.rows.size(); ++k)
      if (target.rows[k].sigma3 == sigma3) return palette_color(static_cast<int>(k) + 1);
    return palette_color(0);
  };
  for (const ShownCurve& c : shown) {
    if (!c.curve) continue;
    std::vector<double> x, yq, yv;
    for (const CurvePoint& p : *c.curve)
      x.push_back(p.eps1), yq.push_back(p.q), yv.push_back(p.epsv);
    char label[48];
    std::snprintf(label, sizeof label, "%.0f kPa", c.sigma3 / 1e3);
    const auto xs = cols.add(std::move(x));
    q.push_back({label, xs, cols.add(std::move(yq)), pressure_colour(c.sigma3), SeriesStyle::Line});
    ev.push_back(
        {label, xs, cols.add(std::move(yv)), pressure_colour(c.sigma3), SeriesStyle::Line});
  }
  // The measured curves (diamonds in their pressure's colour).
  for (const studies::TargetCurve& c : measured.curves) {
    std::vector<double> xq, yq, xv, yv;
    for (size_t k = 0; k < c.eps1.size(); ++k) {
      if (std::isfinite(c.value[0][k])) xq.push_back(c.eps1[k]), yq.push_back(c.value[0][k]);
      if (std::isfinite(c.value[1][k])) xv.push_back(c.eps1[k]), yv.push_back(c.value[1][k]);
    }
    const plots::Color col = pressure_colour(c.sigma3);
    if (!xq.empty())
      q.push_back({"", cols.add(std::move(xq)), cols.add(std::move(yq)), col, SeriesStyle::Markers,
                   MarkerShape::Diamond, 1.5f, 4.0f});
    if (!xv.empty())
      ev.push_back({"", cols.add(std::move(xv)), cols.add(std::move(yv)), col, SeriesStyle::Markers,
                    MarkerShape::Diamond, 1.5f, 4.0f});
  }
  // The lab values of the target table (lab_lines): initial modulus and peak deviator on q,
  // 1 - 2 nu and the dilatancy slope on epsv.
  bool first = true;
  for (const studies::TargetRow& r : target.rows) {
    const plots::Color c = pressure_colour(r.sigma3);
    const char* lab = first ? "lab values" : "";
    const LabLines l = lab_lines(r, shown, x_end);
    if (!l.modulus_x.empty())
      q.push_back({lab, cols.add(l.modulus_x), cols.add(l.modulus_q), c, SeriesStyle::LineMarkers,
                   MarkerShape::Diamond, 1.5f, 4.5f});
    if (std::isfinite(l.peak_q)) {
      q.push_back({"", cols.add({0.0, x_end}), cols.add({l.peak_q, l.peak_q}), c,
                   SeriesStyle::DashedLine, MarkerShape::Diamond, 1.2f});
      q.push_back({"", cols.add({x_end * 0.5}), cols.add({l.peak_q}), c, SeriesStyle::Markers,
                   MarkerShape::Diamond, 1.5f, 5.0f});
    }
    if (!l.nu_x.empty())
      ev.push_back({lab, cols.add(l.nu_x), cols.add(l.nu_epsv), c, SeriesStyle::LineMarkers,
                    MarkerShape::Diamond, 1.5f, 4.5f});
    if (!l.psi_x.empty())
      ev.push_back({"", cols.add(l.psi_x), cols.add(l.psi_epsv), c, SeriesStyle::DashedLine,
                    MarkerShape::Diamond, 1.2f});
    first = false;
  }
  // Wrapped to the group's width: a wider line would push the plots beside it.
  const float y0 = ImGui::GetCursorPosY();
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + size.x);
  ImGui::TextWrapped("%s; lab values of the target (diamonds, dashed)", what.c_str());
  ImGui::PopTextWrapPos();
  const float w = (size.x - ImGui::GetStyle().ItemSpacing.x) / 2;
  const float h = size.y - (ImGui::GetCursorPosY() - y0);
  PlotOptions oq;
  oq.x_label = "eps1 [%]";
  oq.y_label = "q [kPa]";
  oq.x_scale = 100;
  oq.y_scale = 1e-3;
  oq.x_range = AxisRange{0, nice_ticks({0, x_end * 100}, oq.x_ticks).hi};
  oq.legend_bottom_right = true;
  draw_plot("cal-q", oq, q, ImVec2(w, h));
  ImGui::SameLine();
  PlotOptions ov = oq;
  ov.y_label = "eps_v [%] (compr. +)";
  ov.y_scale = 100;
  ov.legend = false;
  draw_plot("cal-ev", ov, ev, ImVec2(w, h));
}

void draw_macro_plots(const CalibrationProgress& v, const studies::TargetTable& target,
                      ImVec2 size) {
  std::string what;
  const std::vector<ShownCurve> shown = best_curves(v, &what);
  struct Q {
    const char* label;
    Measure m;
    double scale;
  };
  const Q qs[4] = {{"E [MPa]", Measure::E, 1e-6},
                   {"nu", Measure::Nu, 1},
                   {"phi peak [deg]", Measure::Phi, 1},
                   {"psi [deg]", Measure::Psi, 1}};
  const float w = (size.x - ImGui::GetStyle().ItemSpacing.x) / 2;
  const float h = (size.y - ImGui::GetStyle().ItemSpacing.y) / 2;
  for (int k = 0; k < 4; ++k) {
    Columns cols;
    std::vector<double> xl, yl, xc, yc;
    for (const studies::TargetRow& r : target.rows)
      if (r.has(qs[k].m)) xl.push_back(r.sigma3 / 1e3), yl.push_back(r.get(qs[k].m) * qs[k].scale);
    for (const ShownCurve& c : shown) {
      const MacroParameters& m = c.macro;
      const double val[4] = {m.young_modulus, m.poisson_ratio, m.peak_friction_deg,
                             m.dilatancy_deg};
      if (std::isfinite(val[k])) xc.push_back(c.sigma3 / 1e3), yc.push_back(val[k] * qs[k].scale);
    }
    std::vector<PlotSeries> s;
    s.push_back({"lab", cols.add(xl), cols.add(yl), kLabColor, SeriesStyle::Markers,
                 MarkerShape::Diamond, 1.5f, 5.5f});
    s.push_back({v.verification.empty() ? "best" : "verified", cols.add(xc), cols.add(yc),
                 IM_COL32(255, 255, 255, 255), SeriesStyle::LineMarkers, MarkerShape::Circle, 1.5f,
                 4.0f});
    PlotOptions o;
    o.x_label = "sigma3 [kPa]";
    o.y_label = qs[k].label;
    o.x_include_zero = false;
    o.y_include_zero = false;
    o.legend = k == 0;
    o.x_ticks = 4;
    o.y_ticks = 4;
    char id[16];
    std::snprintf(id, sizeof id, "cal-m%d", k);
    draw_plot(id, o, s, ImVec2(w, h));
    if (k % 2 == 0) ImGui::SameLine();
  }
}

// The best candidate's curves over the lab values, and E, nu, phi, psi against sigma3.
void draw_best(CalibratePanelState& s, const CalibrationProgress& v, const ImGuiStyle& st) {
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float rest_h = ImGui::GetContentRegionAvail().y;
  const float curves_w = std::floor(avail.x * 0.58f);
  ImGui::BeginGroup();
  draw_curves(v, s.session ? s.session->target() : s.target,
              s.session ? s.session->curves() : s.curves, ImVec2(curves_w, rest_h));
  ImGui::EndGroup();
  ImGui::SameLine();
  ImGui::BeginGroup();
  draw_macro_plots(v, s.session ? s.session->target() : s.target,
                   ImVec2(avail.x - curves_w - st.ItemSpacing.x, rest_h));
  ImGui::EndGroup();
}

// The reach's figure (as `triax plot --what reach` draws it) in the space given.
void draw_reach_figure(const plots::ReachData& r, ImVec2 size) {
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Dummy(size);
  plots::ImDrawListCanvas canvas(ImGui::GetWindowDrawList());
  plots::Symbols sym;
  sym.greek = false;  // the studio's font is ASCII
  plots::draw_reach(canvas, {p0.x, p0.y, p0.x + size.x, p0.y + size.y}, r, sym);
}

}  // namespace

void draw_calibrate_tab(StudioApp& app) {
  CalibratePanelState& s = calibrate_state(app);
  ImGui::TextWrapped(
      "Find the micro parameters that make the numerical sand match a laboratory table "
      "(triax calibrate, the paper's section 6) from the edited parameters.");
  if (ImGui::Button(s.window_open ? "Hide the calibration workspace"
                                  : "Open the calibration workspace"))
    s.window_open = !s.window_open;
  ImGui::SameLine();
  draw_buttons(app, s);
  draw_status(s);
  // The reach's verdicts (written before the search): what the targets can be.
  if (s.reach) {
    ImGui::Separator();
    ImGui::TextUnformatted("Reach (before the search): what the targets can be");
    for (const plots::ReachData::Target& t : s.reach->targets) {
      const ImVec4 c = t.verdict == "reachable"     ? ImVec4(0.35f, 0.8f, 0.45f, 1)
                       : t.verdict == "conflicting" ? ImVec4(0.95f, 0.8f, 0.25f, 1)
                                                    : ImVec4(0.95f, 0.35f, 0.35f, 1);
      std::string with;
      for (const std::string& o : t.conflicts) with += (with.empty() ? " with " : ", ") + o;
      ImGui::TextColored(c, "%-16s %s%s", t.label.c_str(), t.verdict.c_str(), with.c_str());
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("target %.4g, nearest attained %.4g (%s)", t.value, t.nearest,
                          t.basis.c_str());
    }
  }
}

void draw_calibrate_window(StudioApp& app, ImVec2 pos, ImVec2 size) {
  CalibratePanelState& s = calibrate_state(app);
  if (!s.window_open) return;
  place_window(pos, size);
  if (!ImGui::Begin("Calibrate: fit the micro parameters to a lab table", &s.window_open,
                    kTiledWindow)) {
    ImGui::End();
    return;
  }
  const bool locked = calibration_busy(s);
  const ImGuiStyle& st = ImGui::GetStyle();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float top_h = std::floor(std::max(220.0f, avail.y * 0.40f));
  const float table_h = std::floor(std::max(120.0f, avail.y * 0.24f));
  const float setup_w = std::floor(std::clamp(avail.x * 0.40f, 360.0f, 520.0f));
  // -- setup (left) and progress (right)
  ImGui::BeginChild("cal-setup", ImVec2(setup_w, top_h), false);
  draw_target(s, locked);
  draw_free_fields(s, app.edit, locked);
  draw_options(s, locked);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginGroup();
  draw_buttons(app, s);
  draw_status(s);
  if (s.view && !s.view->last_message.empty())
    ImGui::TextDisabled("%s", s.view->last_message.c_str());
  const CalibrationProgress empty;
  const CalibrationProgress& v = s.view ? *s.view : empty;
  const float used = ImGui::GetCursorPosY() - ImGui::GetCursorStartPos().y;
  draw_objective_plot(v, ImVec2(avail.x - setup_w - st.ItemSpacing.x, top_h - used));
  ImGui::EndGroup();
  // -- every DEM test
  draw_tests_table(s, v, ImVec2(avail.x, table_h));
  // -- the reach (its figure and verdicts, before the search), then the best candidate
  if (s.reach && ImGui::BeginTabBar("cal-bottom")) {
    const plots::ReachData& r = *s.reach;
    int n[3] = {0, 0, 0};
    for (const auto& t : r.targets)
      ++n[t.verdict == "reachable" ? 0 : (t.verdict == "conflicting" ? 1 : 2)];
    char title[128];
    std::snprintf(title, sizeof title, "Reach: %d reachable, %d conflicting, %d outside###reach",
                  n[0], n[1], n[2]);
    if (ImGui::BeginTabItem(title)) {
      draw_reach_figure(r, ImGui::GetContentRegionAvail());
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Best candidate")) {
      draw_best(s, v, st);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  } else {
    draw_best(s, v, st);
  }
  ImGui::End();
}

}  // namespace triax::studio
