// The figures of one run or a series: q-eps1 / epsv-eps1 curves, Mohr circles with the
// envelope, macro parameters against sigma3 (figures.hpp).
#include "app/plots/figures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "app/plots/figure_parts.hpp"

namespace triax::plots {

using namespace figure_parts;

namespace {

// The studio's reference lines (plots_panel.cpp): the initial modulus up to 60 % of the
// peak and the peak deviator (q); the contraction slope 1 - 2 nu over the first 1 % and
// the dilatancy slope through the run's minimum volume (epsv).
void reference_series(Columns& cols, const ReferenceSet& set, const RunData& run, double x_end,
                      Color color, MarkerShape marker, const std::string& label, const Sizes& sz,
                      std::vector<PlotSeries>& q, std::vector<PlotSeries>& v) {
  const auto r = set.at(run.sigma3 / 1e3);
  if (!r) return;
  const double qpk = peak_deviator_from_phi(r->phi_deg, run.sigma3);
  const double E = r->young_mpa * 1e6;
  const double e_lin = 0.6 * qpk / E;
  q.push_back(series(label, cols.add({0.0, e_lin}), cols.add({0.0, E * e_lin}), color,
                     SeriesStyle::LineMarkers, marker, sz.line(1.5f), sz.line(4.5f)));
  q.push_back(series("", cols.add({0.0, x_end}), cols.add({qpk, qpk}), color,
                     SeriesStyle::DashedLine, marker, sz.line(1.5f)));
  q.push_back(series("", cols.add({x_end * 0.5}), cols.add({qpk}), color, SeriesStyle::Markers,
                     marker, sz.line(1.5f), sz.line(5.0f)));
  const double e1 = std::min(0.01, x_end);
  v.push_back(series(label, cols.add({0.0, e1}), cols.add({0.0, (1 - 2 * r->poisson) * e1}), color,
                     SeriesStyle::LineMarkers, marker, sz.line(1.5f), sz.line(4.5f)));
  const MacroParameters& m = run.macro;
  if (std::isfinite(m.characteristic_strain) && x_end > m.characteristic_strain) {
    const double d = dilatant_slope_from_psi(r->psi_deg);
    const double x0 = m.characteristic_strain, y0 = m.characteristic_epsv;
    v.push_back(series("", cols.add({x0, x_end}), cols.add({y0, y0 + d * (x_end - x0)}), color,
                       SeriesStyle::DashedLine, marker, sz.line(1.5f)));
  }
}

std::string ref_label(const ReferenceSet& set, double sigma3) {
  bool exact = false;
  const auto r = set.at(sigma3 / 1e3, &exact);
  if (!r) return set.name;
  return set.name + fmt(" %.0f kPa", r->sigma3_kpa) + (exact ? "" : " (interp.)");
}

}  // namespace

std::vector<Rect> grid_cells(const Rect& r, int cols, int rows, float gap) {
  std::vector<Rect> out;
  const float w = (r.width() - gap * (cols - 1)) / cols;
  const float h = (r.height() - gap * (rows - 1)) / rows;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      const float x0 = r.x0 + i * (w + gap), y0 = r.y0 + j * (h + gap);
      out.push_back({x0, y0, x0 + w, y0 + h});
    }
  return out;
}

void draw_curves(Canvas& cv, const Rect& r, const SeriesData& s, const References& refs,
                 const Symbols& sym, const CurvesOptions& o, const Theme& th) {
  const Color kLab = lab_color(th), kPaper = paper_color(th), kGreyKey = key_color(th);
  const Color ink = packed(th.ink);
  const Sizes sz(cv);
  Columns cols;
  std::vector<PlotSeries> q, v;
  double x_end = 0.02;
  for (const auto& run : s.runs)
    for (const auto& p : run.curve) x_end = std::max(x_end, p.eps1);
  if (o.x_end) x_end = *o.x_end;
  const bool single = s.runs.size() == 1;
  for (size_t i = 0; i < s.runs.size(); ++i) {
    const RunData& run = s.runs[i];
    std::vector<double> x, yq, yv;
    for (const auto& p : run.curve) {
      x.push_back(p.eps1);
      yq.push_back(p.q);
      yv.push_back(p.epsv);
    }
    const auto xs = cols.add(std::move(x));
    const Color c = run_color(s, i, th);
    q.push_back(series(run.label, xs, cols.add(std::move(yq)), c, SeriesStyle::Line,
                       MarkerShape::Circle, sz.line(2.0f)));
    v.push_back(series(run.label, xs, cols.add(std::move(yv)), c, SeriesStyle::Line,
                       MarkerShape::Circle, sz.line(2.0f)));
  }
  // Measured curves (a calibration's targets), as markers in their run's colour.
  for (size_t i = 0; i < s.runs.size(); ++i) {
    const RunData::Measured& m = s.runs[i].measured;
    std::vector<double> xq, yq, xv, yv;
    for (size_t k = 0; k < m.eps1.size(); ++k) {
      if (k < m.q.size() && std::isfinite(m.q[k])) xq.push_back(m.eps1[k]), yq.push_back(m.q[k]);
      if (k < m.epsv.size() && std::isfinite(m.epsv[k]))
        xv.push_back(m.eps1[k]), yv.push_back(m.epsv[k]);
    }
    const std::string label = "measured " + fmt("%.0f kPa", s.runs[i].sigma3 / 1e3);
    const Color c = single ? kLab : run_color(s, i, th);
    if (!xq.empty())
      q.push_back(series(label, cols.add(std::move(xq)), cols.add(std::move(yq)), c,
                         SeriesStyle::Markers, MarkerShape::Diamond, 1, sz.line(4.0f)));
    if (!xv.empty())
      v.push_back(series(label, cols.add(std::move(xv)), cols.add(std::move(yv)), c,
                         SeriesStyle::Markers, MarkerShape::Diamond, 1, sz.line(4.0f)));
  }
  if (o.references) {
    for (size_t i = 0; i < s.runs.size(); ++i) {
      const RunData& run = s.runs[i];
      const Color cl = single ? kLab : run_color(s, i, th);
      const Color cp = single ? kPaper : run_color(s, i, th);
      reference_series(cols, refs.paper, run, x_end, cp, MarkerShape::Square,
                       single ? ref_label(refs.paper, run.sigma3) : "", sz, q, v);
      reference_series(cols, refs.lab, run, x_end, cl, MarkerShape::Diamond,
                       single ? ref_label(refs.lab, run.sigma3) : "", sz, q, v);
    }
    if (!single) {  // keys for the marker shapes, in the curves' colours (a set drawn only)
      if (!refs.paper.name.empty())
        q.push_back(series(refs.paper.name + " (squares)", {}, {}, kGreyKey, SeriesStyle::Markers,
                           MarkerShape::Square));
      if (!refs.lab.name.empty())
        q.push_back(series(refs.lab.name + " (diamonds)", {}, {}, kGreyKey, SeriesStyle::Markers,
                           MarkerShape::Diamond));
    }
  }
  // The movie's marker: where each run is at this frame.
  std::optional<double> cursor;
  for (size_t i = 0; i < o.markers.size() && i < s.runs.size(); ++i) {
    if (!o.markers[i]) continue;
    const CurveMarker& m = *o.markers[i];
    const auto mx = cols.add({m.eps1});
    q.push_back(series("", mx, cols.add({m.q}), ink, SeriesStyle::Markers, MarkerShape::Circle, 1,
                       sz.line(6.0f)));
    q.push_back(series("", mx, cols.add({m.q}), run_color(s, i, th), SeriesStyle::Markers,
                       MarkerShape::Circle, 1, sz.line(4.0f)));
    v.push_back(series("", mx, cols.add({m.epsv}), ink, SeriesStyle::Markers, MarkerShape::Circle,
                       1, sz.line(6.0f)));
    v.push_back(series("", mx, cols.add({m.epsv}), run_color(s, i, th), SeriesStyle::Markers,
                       MarkerShape::Circle, 1, sz.line(4.0f)));
    if (!cursor) cursor = m.eps1;
  }

  PlotOptions oq;
  oq.title = "deviator stress q against axial strain";
  oq.x_label = "axial strain " + sym.eps1() + " [%]";
  oq.y_label = "q = " + std::string(sym.greek ? "σ1 − σ3" : "sigma1 - sigma3") + " [kPa]";
  oq.x_scale = 100;
  oq.y_scale = 1e-3;
  oq.cursor_x = cursor;
  oq.x_range = AxisRange{0, nice_ticks({0, x_end * 100}, oq.x_ticks).hi};
  oq.legend_bottom_right = true;
  PlotOptions ov = oq;
  ov.title = "volumetric strain against axial strain";
  ov.y_label = sym.epsv() + " [%] (contraction +)";
  ov.y_scale = 100;
  ov.legend_bottom_right = false;
  ov.legend = false;
  const float gap = cv.line_height();
  const auto cells = o.stacked ? grid_cells(r, 1, 2, gap * 0.5f) : grid_cells(r, 2, 1, gap);
  draw_plot(cv, cells[0], oq, q, nullptr, plot_theme(th));
  draw_plot(cv, cells[1], ov, v, nullptr, plot_theme(th));
}

void draw_mohr(Canvas& cv, const Rect& r, const SeriesData& s, const References& refs,
               const Symbols& sym, const Theme& th) {
  const Color kLab = lab_color(th), kPaper = paper_color(th);
  const Sizes sz(cv);
  Columns cols;
  std::vector<PlotSeries> ser;
  double xmax = 0;
  // Circles at the peak of q, from the measured stresses there (kPa).
  for (size_t i = 0; i < s.runs.size(); ++i) {
    const RunData& run = s.runs[i];
    const auto pk =
        std::max_element(run.curve.begin(), run.curve.end(),
                         [](const CurvePoint& a, const CurvePoint& b) { return a.q < b.q; });
    if (pk == run.curve.end()) continue;
    const double s1 = pk->sigma1 / 1e3, s3 = pk->sigma3 / 1e3;
    const double c = 0.5 * (s1 + s3), rad = 0.5 * (s1 - s3);
    std::vector<double> x, y;
    for (int k = 0; k <= 90; ++k) {
      const double a = std::numbers::pi * k / 90.0;
      x.push_back(c + rad * std::cos(a));
      y.push_back(rad * std::sin(a));
    }
    xmax = std::max(xmax, s1);
    ser.push_back(series(run.label + fmt(", q_peak = %.0f kPa", pk->q / 1e3),
                         cols.add(std::move(x)), cols.add(std::move(y)), run_color(s, i, th),
                         SeriesStyle::Line, MarkerShape::Circle, sz.line(2.0f)));
  }
  if (xmax <= 0) xmax = 1;
  const double x_end = xmax * 1.08;
  auto envelope = [&](double phi, Color c, SeriesStyle st, std::string label) {
    if (!std::isfinite(phi)) return;
    const double t = std::tan(phi * std::numbers::pi / 180);
    ser.push_back(series(std::move(label), cols.add({0.0, x_end}), cols.add({0.0, x_end * t}), c,
                         st, MarkerShape::Circle, sz.line(st == SeriesStyle::Line ? 2.5f : 1.5f)));
  };
  auto ref_envelope = [&](const ReferenceSet& set) {
    std::vector<MohrCircle> circles;
    for (const auto& row : set.rows) {
      const double sn = std::sin(row.phi_deg * std::numbers::pi / 180), s3 = row.sigma3_kpa * 1e3;
      circles.push_back({s3 * (1 + sn) / (1 - sn), s3});
    }
    return circles.empty() ? MacroParameters::nan : fit_envelope(circles).friction_angle_deg;
  };
  const double phi = s.envelope_phi_deg;
  envelope(phi, packed(th.ink), SeriesStyle::Line,
           "envelope through the origin: " + sym.phi() + " = " + fmt("%.1f", phi) + sym.deg());
  const double phi_lab = ref_envelope(refs.lab), phi_paper = ref_envelope(refs.paper);
  envelope(phi_lab, kLab, SeriesStyle::DashedLine,
           refs.lab.name + ": " + sym.phi() + " = " + fmt("%.1f", phi_lab) + sym.deg());
  envelope(phi_paper, kPaper, SeriesStyle::DashedLine,
           refs.paper.name + ": " + sym.phi() + " = " + fmt("%.1f", phi_paper) + sym.deg());
  if (std::isfinite(phi)) {  // the angle, as an arc at the origin
    std::vector<double> x, y;
    const double ra = 0.18 * x_end, a1 = phi * std::numbers::pi / 180;
    for (int k = 0; k <= 24; ++k) {
      x.push_back(ra * std::cos(a1 * k / 24));
      y.push_back(ra * std::sin(a1 * k / 24));
    }
    PlotSeries arc = series("", cols.add(std::move(x)), cols.add(std::move(y)), packed(th.ink, 200),
                            SeriesStyle::Line, MarkerShape::Circle, sz.line(1.5f));
    arc.hoverable = false;
    ser.push_back(arc);
  }
  PlotOptions o;
  o.title = "Mohr circles at the peak and the Coulomb envelope (paper Fig. 14)";
  o.x_label = "normal stress " + sym.sigma() + " [kPa]";
  o.y_label = "shear stress " + sym.tau() + " [kPa]";
  o.x_range = AxisRange{0, x_end};
  o.y_range = AxisRange{0, x_end * 0.3};
  o.equal_aspect = true;
  o.x_ticks = 8;
  draw_plot(cv, r, o, ser, nullptr, plot_theme(th));
}

void draw_macro(Canvas& cv, const Rect& r, const SeriesData& s, const References& refs,
                const Symbols& sym, const Theme& th) {
  const Color kLab = lab_color(th), kPaper = paper_color(th);
  const Sizes sz(cv);
  struct Panel {
    std::string title, y_label;
    double (*run)(const MacroParameters&);
    double (*ref)(const ReferenceRow&);
    bool include_zero;
  };
  const Panel panels[] = {
      {"Young's modulus E", "E [MPa]",
       [](const MacroParameters& m) { return m.young_modulus / 1e6; },
       [](const ReferenceRow& w) { return w.young_mpa; }, true},
      {"Poisson's ratio " + sym.nu(), sym.nu() + " [-]",
       [](const MacroParameters& m) { return m.poisson_ratio; },
       [](const ReferenceRow& w) { return w.poisson; }, true},
      {"peak friction angle " + sym.phi(), sym.phi() + " [deg]",
       [](const MacroParameters& m) { return m.peak_friction_deg; },
       [](const ReferenceRow& w) { return w.phi_deg; }, false},
      {"dilatancy angle " + sym.psi(), sym.psi() + " [deg]",
       [](const MacroParameters& m) { return m.dilatancy_deg; },
       [](const ReferenceRow& w) { return w.psi_deg; }, false},
  };
  const auto cells = grid_cells(r, 2, 2, cv.line_height());
  double xmax = 0;
  for (const auto& run : s.runs) xmax = std::max(xmax, run.sigma3 / 1e3);
  for (const auto& row : refs.lab.rows) xmax = std::max(xmax, row.sigma3_kpa);
  for (size_t k = 0; k < 4; ++k) {
    Columns cols;
    std::vector<PlotSeries> ser;
    std::vector<double> x, y;
    for (const auto& run : s.runs) {
      x.push_back(run.sigma3 / 1e3);
      y.push_back(panels[k].run(run.macro));
    }
    auto ref_points = [&](const ReferenceSet& set, Color c, MarkerShape m) {
      std::vector<double> rx, ry;
      for (const auto& row : set.rows) {
        rx.push_back(row.sigma3_kpa);
        ry.push_back(panels[k].ref(row));
      }
      ser.push_back(series(set.name, cols.add(std::move(rx)), cols.add(std::move(ry)), c,
                           SeriesStyle::Markers, m, 1, sz.line(5.0f)));
    };
    ref_points(refs.lab, kLab, MarkerShape::Diamond);
    ref_points(refs.paper, kPaper, MarkerShape::Square);
    ser.push_back(series("triax", cols.add(std::move(x)), cols.add(std::move(y)),
                         palette_color(th, 0), SeriesStyle::LineMarkers, MarkerShape::Circle,
                         sz.line(2.0f), sz.line(5.0f)));
    PlotOptions o;
    o.title = panels[k].title + " against " + sym.sigma3();
    o.x_label = "confining pressure " + sym.sigma3() + " [kPa]";
    o.y_label = panels[k].y_label;
    o.x_range = AxisRange{0, nice_ticks({0, xmax * 1.1}, 6).hi};
    o.y_include_zero = panels[k].include_zero;
    o.legend = k == 0;
    o.legend_bottom_right = true;
    // Room around the points (a single sigma3 gives a zero-width auto range).
    std::vector<double> all;
    for (const auto& se : ser) all.insert(all.end(), se.ys.begin(), se.ys.end());
    AxisRange yr = padded(data_range(all, o.y_include_zero), 0.12);
    if (o.y_include_zero && data_range(all, false).lo >= 0) yr.lo = 0;  // no room below 0
    o.y_range = nice_ticks(yr, 5).lo < nice_ticks(yr, 5).hi
                    ? AxisRange{nice_ticks(yr, 5).lo, nice_ticks(yr, 5).hi}
                    : yr;
    draw_plot(cv, cells[k], o, ser, nullptr, plot_theme(th));
  }
}

}  // namespace triax::plots
