// Live plots q-eps1 and epsv-eps1 of the current (or replayed) run, kept runs as
// overlays, and the Labenne lab / paper Table 3 figures at the same sigma3 as reference
// lines with markers (initial modulus, peak deviator, initial dilatancy slope 1 - 2 nu).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <string>

#include "app/formats/summary_fields.hpp"
#include "app/studio/plot.hpp"
#include "app/studio/studio_app.hpp"

namespace triax::studio {

namespace {

// Per-frame storage the series' spans point into (deque: stable addresses).
struct Columns {
  std::deque<std::vector<double>> store;
  std::span<const double> add(std::vector<double> v) {
    store.push_back(std::move(v));
    return store.back();
  }
};

void curve_series(Columns& cols, std::span<const CurvePoint> c, const std::string& label,
                  ImU32 color, float thickness, std::vector<PlotSeries>& q,
                  std::vector<PlotSeries>& v) {
  std::vector<double> x, yq, yv;
  for (const auto& p : c) {
    x.push_back(p.eps1);
    yq.push_back(p.q);
    yv.push_back(p.epsv);
  }
  const auto xs = cols.add(std::move(x));
  q.push_back({label, xs, cols.add(std::move(yq)), color, SeriesStyle::Line});
  q.back().thickness = thickness;
  v.push_back({label, xs, cols.add(std::move(yv)), color, SeriesStyle::Line});
  v.back().thickness = thickness;
}

void reference_series(Columns& cols, const ReferenceSet& set, double sigma3, double x_end,
                      ImU32 color, MarkerShape marker, const MacroParameters& run,
                      std::vector<PlotSeries>& q, std::vector<PlotSeries>& v) {
  bool exact = false;
  const auto r = set.at(sigma3 / 1e3, &exact);
  if (!r) return;
  char label[96];
  std::snprintf(label, sizeof label, "%s %.0f kPa%s", set.name.c_str(), r->sigma3_kpa,
                exact ? "" : " (interp.)");
  const double qpk = peak_deviator_from_phi(r->phi_deg, sigma3);
  const double E = r->young_mpa * 1e6;
  // q: the initial modulus up to 60 % of the peak, and the peak deviator.
  const double e_lin = 0.6 * qpk / E;
  PlotSeries lin{label,
                 cols.add({0.0, e_lin}),
                 cols.add({0.0, E * e_lin}),
                 color,
                 SeriesStyle::LineMarkers,
                 marker,
                 1.5f,
                 4.5f};
  q.push_back(lin);
  q.push_back({"", cols.add({0.0, x_end}), cols.add({qpk, qpk}), color, SeriesStyle::DashedLine,
               marker, 1.5f});
  q.push_back({"", cols.add({x_end * 0.5}), cols.add({qpk}), color, SeriesStyle::Markers, marker,
               1.5f, 5.0f});
  // epsv: contraction slope 1 - 2 nu over the first 1 %, and the dilatancy slope from the
  // run's characteristic state (minimum volume) when it has one.
  const double e1 = std::min(0.01, x_end);
  v.push_back({label, cols.add({0.0, e1}), cols.add({0.0, (1 - 2 * r->poisson) * e1}), color,
               SeriesStyle::LineMarkers, marker, 1.5f, 4.5f});
  if (std::isfinite(run.characteristic_strain) && x_end > run.characteristic_strain) {
    const double d = dilatant_slope_from_psi(r->psi_deg);
    const double x0 = run.characteristic_strain, y0 = run.characteristic_epsv;
    v.push_back({"", cols.add({x0, x_end}), cols.add({y0, y0 + d * (x_end - x0)}), color,
                 SeriesStyle::DashedLine, marker, 1.5f});
  }
}

}  // namespace

void draw_plots_panel(StudioApp& app, ImVec2 pos, ImVec2 size) {
  place_window(pos, size);
  if (!ImGui::Begin("Plots", nullptr, kTiledWindow)) {
    ImGui::End();
    return;
  }
  Columns cols;
  std::vector<PlotSeries> q, v;
  const auto curve = app.view_curve();
  double x_end = 0.02;
  for (const auto& p : curve) x_end = std::max(x_end, p.eps1);
  for (const auto& k : app.kept)
    if (k.visible)
      for (const auto& p : k.curve) x_end = std::max(x_end, p.eps1);

  for (const auto& k : app.kept)
    if (k.visible) curve_series(cols, k.curve, k.name, palette_color(k.color), 1.5f, q, v);
  const std::string current = app.replay ? "replay" : "current run";
  curve_series(cols, curve, current, IM_COL32(255, 255, 255, 255), 2.5f, q, v);
  if (app.show_reference) {
    const auto& macro = app.view_macro();
    reference_series(cols, app.paper, app.view_sigma3(), x_end, IM_COL32(0, 200, 130, 255),
                     MarkerShape::Square, macro, q, v);
    reference_series(cols, app.lab, app.view_sigma3(), x_end, IM_COL32(240, 150, 40, 255),
                     MarkerShape::Diamond, macro, q, v);
  }

  ImGui::Checkbox("reference", &app.show_reference);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Labenne laboratory tests and the paper's DEM Table 3 at this sigma3:\n"
        "solid: initial modulus E (q) and 1 - 2 nu (eps_v); dashed: peak deviator from\n"
        "phi (q) and the dilatancy slope from psi through the run's minimum volume");
  const MacroParameters& m = app.view_macro();
  ImGui::SameLine();
  auto shown = [](double v, const char* fmt) {
    char b[32];
    if (!std::isfinite(v)) return std::string("-");
    std::snprintf(b, sizeof b, fmt, v);
    return std::string(b);
  };
  // A nu >= 0.5 is not a Poisson ratio: marked where it stands, why in the tooltip.
  ImGui::Text("E %s MPa  nu %s%s  phi %s\xC2\xB0  psi %s\xC2\xB0",
              shown(m.young_modulus / 1e6, "%.1f").c_str(), shown(m.poisson_ratio, "%.3f").c_str(),
              m.poisson_ratio >= 0.5 ? " (>= 0.5!)" : "",
              shown(m.peak_friction_deg, "%.1f").c_str(), shown(m.dilatancy_deg, "%.1f").c_str());
  if (ImGui::IsItemHovered()) {
    std::string why = modulus_window_text(m.modulus);
    if (const std::string nu = poisson_note_text(m.poisson_ratio); !nu.empty()) why += "\n" + nu;
    ImGui::SetTooltip("%s", why.c_str());
  }

  const float plot_h = (ImGui::GetContentRegionAvail().y - ImGui::GetStyle().ItemSpacing.y) / 2;
  PlotOptions oq;
  oq.x_label = "axial strain eps1 [%]";
  oq.y_label = "q [kPa]";
  oq.x_scale = 100;
  oq.y_scale = 1e-3;
  oq.cursor_x = app.view_cursor();
  oq.x_range = AxisRange{0, nice_ticks({0, x_end * 100}, oq.x_ticks).hi};  // shared by both
  oq.legend_bottom_right = true;
  draw_plot("q", oq, q, ImVec2(0, plot_h));
  PlotOptions ov = oq;
  ov.y_label = "eps_v [%] (compr. +)";
  ov.y_scale = 100;
  ov.legend = false;
  draw_plot("ev", ov, v, ImVec2(0, plot_h));
  ImGui::End();
}

}  // namespace triax::studio
