#include "app/plots/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

namespace triax::plots {

namespace {

constexpr Color kLab = rgba(240, 150, 40);  // the studio's colours for the references
constexpr Color kPaper = rgba(0, 200, 130);
constexpr Color kGreyKey = rgba(190, 190, 190);

// Storage the series' spans point into while a figure is drawn (deque: stable addresses).
struct Columns {
  std::deque<std::vector<double>> store;
  std::span<const double> add(std::vector<double> v) {
    store.push_back(std::move(v));
    return store.back();
  }
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

Color run_color(const SeriesData& s, size_t i) {
  return s.runs.size() == 1 ? palette_color(0) : palette_color(static_cast<int>(i));
}

PlotSeries series(std::string label, std::span<const double> x, std::span<const double> y, Color c,
                  SeriesStyle st, MarkerShape m = MarkerShape::Circle, float th = 2.0f,
                  float ms = 4.0f) {
  PlotSeries s;
  s.label = std::move(label);
  s.xs = x;
  s.ys = y;
  s.color = c;
  s.style = st;
  s.marker = m;
  s.thickness = th;
  s.marker_size = ms;
  return s;
}

// Figure-scaled line widths and marker sizes (the studio's at 13 px text).
struct Sizes {
  float k;
  explicit Sizes(const Canvas& cv) : k(std::max(1.0f, cv.line_height() / 13.0f)) {}
  float line(float w) const { return w * k; }
};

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
                 const Symbols& sym, const CurvesOptions& o) {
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
    const Color c = run_color(s, i);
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
    const Color c = single ? kLab : run_color(s, i);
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
      const Color cl = single ? kLab : run_color(s, i);
      const Color cp = single ? kPaper : run_color(s, i);
      reference_series(cols, refs.paper, run, x_end, cp, MarkerShape::Square,
                       single ? ref_label(refs.paper, run.sigma3) : "", sz, q, v);
      reference_series(cols, refs.lab, run, x_end, cl, MarkerShape::Diamond,
                       single ? ref_label(refs.lab, run.sigma3) : "", sz, q, v);
    }
    if (!single) {  // keys for the marker shapes, in the curves' colours
      q.push_back(series(refs.paper.name + " (squares)", {}, {}, kGreyKey, SeriesStyle::Markers,
                         MarkerShape::Square));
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
    q.push_back(series("", mx, cols.add({m.q}), rgba(255, 255, 255), SeriesStyle::Markers,
                       MarkerShape::Circle, 1, sz.line(6.0f)));
    q.push_back(series("", mx, cols.add({m.q}), run_color(s, i), SeriesStyle::Markers,
                       MarkerShape::Circle, 1, sz.line(4.0f)));
    v.push_back(series("", mx, cols.add({m.epsv}), rgba(255, 255, 255), SeriesStyle::Markers,
                       MarkerShape::Circle, 1, sz.line(6.0f)));
    v.push_back(series("", mx, cols.add({m.epsv}), run_color(s, i), SeriesStyle::Markers,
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
  draw_plot(cv, cells[0], oq, q);
  draw_plot(cv, cells[1], ov, v);
}

void draw_mohr(Canvas& cv, const Rect& r, const SeriesData& s, const References& refs,
               const Symbols& sym) {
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
                         cols.add(std::move(x)), cols.add(std::move(y)), run_color(s, i),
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
  envelope(phi, rgba(255, 255, 255), SeriesStyle::Line,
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
    PlotSeries arc =
        series("", cols.add(std::move(x)), cols.add(std::move(y)), rgba(255, 255, 255, 200),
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
  draw_plot(cv, r, o, ser);
}

void draw_macro(Canvas& cv, const Rect& r, const SeriesData& s, const References& refs,
                const Symbols& sym) {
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
    ser.push_back(series("triax", cols.add(std::move(x)), cols.add(std::move(y)), palette_color(0),
                         SeriesStyle::LineMarkers, MarkerShape::Circle, sz.line(2.0f),
                         sz.line(5.0f)));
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
    draw_plot(cv, cells[k], o, ser);
  }
}

void draw_rose(Canvas& cv, const Rect& rc, std::span<const RoseSeries> ser,
               const std::string& title, const PlotTheme& th) {
  const Pt p0{rc.x0, rc.y0};
  const Pt size{rc.width(), rc.height()};
  const float lh = cv.line_height();
  const Pt c{p0.x + size.x * 0.5f, p0.y + size.y * 0.5f + lh * 0.5f};
  const float R = std::min(size.x, size.y - lh * 1.6f) * 0.45f;
  cv.begin_group("rose", title);
  cv.text({p0.x + 2, p0.y}, th.text, title);
  for (float ring : {0.33f, 0.66f, 1.0f}) cv.circle(c, R * ring, rgba(255, 255, 255, 40), 48, 1.0f);
  cv.line({c.x - R, c.y}, {c.x + R, c.y}, rgba(255, 255, 255, 40));
  cv.line({c.x, c.y - R}, {c.x, c.y + R}, rgba(255, 255, 255, 40));
  double fmax = 1e-12;
  std::vector<std::vector<double>> fr;
  for (const auto& s : ser) {
    std::vector<double> f;
    double total = 0;
    for (double v : s.histogram->counts) total += v;
    for (double v : s.histogram->counts) f.push_back(total > 0 ? v / total : 0);
    for (double v : f) fmax = std::max(fmax, v);
    fr.push_back(std::move(f));
  }
  for (size_t k = 0; k < ser.size(); ++k) {
    const Histogram& h = *ser[k].histogram;
    const auto& f = fr[k];
    const size_t n = f.size();
    const double w = n ? (h.hi - h.lo) / static_cast<double>(n) : 0;
    cv.begin_group(k == 0 ? "rose-filled" : "rose-outline", ser[k].label);
    std::vector<Pt> outline;
    for (int mirror = 0; mirror < 2; ++mirror) {
      for (size_t i = 0; i < n; ++i) {
        const double a0 =
            (h.lo + static_cast<double>(i) * w + 180.0 * mirror) * std::numbers::pi / 180.0;
        const double a1 = a0 + w * std::numbers::pi / 180.0;
        const float rr = static_cast<float>(R * f[i] / fmax);
        Pt pts[10];
        pts[0] = c;
        for (int q = 0; q <= 8; ++q) {
          const double a = a0 + (a1 - a0) * q / 8.0;
          pts[q + 1] = Pt{c.x + rr * static_cast<float>(std::cos(a)),
                          c.y - rr * static_cast<float>(std::sin(a))};
          outline.push_back(pts[q + 1]);
        }
        if (k == 0) cv.convex_polygon_filled(pts, ser[k].color);
      }
    }
    if (k > 0 && !outline.empty()) {
      outline.push_back(outline.front());
      cv.polyline(outline, ser[k].color, std::max(1.5f, lh / 8), false);
    }
    cv.end_group();
  }
  cv.text({c.x + R + 2, c.y - lh * 0.5f}, th.text, "x");
  cv.text({c.x - lh * 0.25f, c.y - R - lh * 1.1f}, th.text, "z");
  // Legend below the title when several are drawn.
  if (ser.size() > 1) {
    float y = p0.y + lh * 1.2f;
    for (const auto& s : ser) {
      cv.line({p0.x + 4, y + lh * 0.5f}, {p0.x + 4 + lh * 1.4f, y + lh * 0.5f}, s.color, 3);
      cv.text({p0.x + 8 + lh * 1.4f, y}, th.text, s.label);
      y += lh;
    }
  }
  cv.end_group();
}

void draw_fabric(Canvas& cv, const Rect& r, const SeriesData& s, const Symbols& sym) {
  const Sizes sz(cv);
  const auto cells = grid_cells(r, 2, 2, cv.line_height());
  // Which fabrics: the final one of each run; a single run also shows its isotropic one.
  struct Entry {
    const Fabric* f;
    std::string label;
    Color color;
  };
  std::vector<Entry> es;
  const bool single = s.runs.size() == 1;
  for (size_t i = 0; i < s.runs.size(); ++i) {
    const RunData& run = s.runs[i];
    if (run.fabric_final)
      es.push_back(
          {&*run.fabric_final, single ? "end of the test" : run.label + ", end", run_color(s, i)});
    if (single && run.fabric_isotropic)
      es.push_back({&*run.fabric_isotropic, "end of isotropic compression", palette_color(1)});
  }
  if (es.empty())
    throw FigureDataError("no /fabric in " + (s.runs.empty() ? std::string("?") : s.runs[0].path));
  std::vector<RoseSeries> rs;
  for (const auto& e : es) rs.push_back({&e.f->azimuth, e.color, e.label});
  rs[0].color = (rs[0].color & 0x00FFFFFFu) | (200u << 24);
  draw_rose(cv, cells[0], rs, "azimuth of contact normals in the x-z plane (axial: y)");
  struct H {
    const Histogram Fabric::*h;
    double scale;
    std::string title, x_label;
    bool fixed;
  };
  const H hs[] = {
      {&Fabric::elevation, 1, "elevation of contact normals from the x-z plane",
       "elevation [deg] (90: axial)", true},
      {&Fabric::radius, 1e3, "particle sizes", "radius [mm]", false},
      {&Fabric::normal_force, 1, "normal contact forces", "normal force / mean [-]", false},
  };
  for (int k = 0; k < 3; ++k) {
    Columns cols;
    std::vector<PlotSeries> ser;
    const Histogram* first = nullptr;
    for (size_t i = 0; i < es.size(); ++i) {
      const Histogram& h = es[i].f->*hs[k].h;
      if (!first) first = &h;
      const size_t n = h.counts.size();
      const double w = n ? (h.hi - h.lo) / static_cast<double>(n) : 0;
      double total = 0;
      for (double c : h.counts) total += c;
      std::vector<double> x(n), y(n);
      for (size_t b = 0; b < n; ++b) {
        x[b] = (h.lo + (static_cast<double>(b) + 0.5) * w) * hs[k].scale;
        y[b] = total > 0 ? h.counts[b] / total : 0;
      }
      const bool bars = i == 0;
      ser.push_back(series(es[i].label, cols.add(std::move(x)), cols.add(std::move(y)),
                           bars ? ((es[i].color & 0x00FFFFFFu) | (220u << 24)) : es[i].color,
                           bars ? SeriesStyle::Bars : SeriesStyle::LineMarkers, MarkerShape::Circle,
                           sz.line(2.0f), sz.line(3.5f)));
    }
    PlotOptions o;
    o.title = hs[k].title;
    o.x_label = hs[k].x_label;
    o.y_label = "fraction [-]";
    o.x_include_zero = false;
    o.legend = es.size() > 1 && k == 0;
    if (hs[k].fixed && first)
      o.x_range = AxisRange{first->lo * hs[k].scale, first->hi * hs[k].scale};
    draw_plot(cv, cells[k + 1], o, ser);
  }
  (void)sym;
}

namespace {

struct MacroColumn {
  std::string title, y_label;
  int col;
  double scale;
};

// The macro columns of a sweep or calibration table, with units made explicit.
std::vector<MacroColumn> macro_columns(const Table& t, const Symbols& sym) {
  std::vector<MacroColumn> out;
  auto add = [&](std::initializer_list<const char*> names, std::string title, std::string unit,
                 double big, double big_scale) {
    const int c = t.column_of(names);
    if (c < 0) return;
    const std::string name = t.header[c];
    double scale = 1;
    // A name without a unit suffix in SI (Pa): shown in the engineering unit.
    const auto v = t.numbers(c);
    double m = 0;
    for (double x : v)
      if (std::isfinite(x)) m = std::max(m, std::abs(x));
    if (big > 0 && m > big) scale = big_scale;
    out.push_back({title, title.substr(0, title.find(' ')) + " [" + unit + "]", c, scale});
    out.back().y_label = name + " [" + unit + "]";
  };
  add({"E", "E_mpa", "young_modulus_mpa", "young_mpa", "E_MPa"}, "E", "MPa", 1e5, 1e-6);
  add({"nu", "poisson", "poisson_ratio", "nu_"}, sym.nu(), "-", 0, 1);
  add({"phi", "phi_deg", "peak_friction_angle_deg", "phi_peak_deg"}, sym.phi(), "deg", 0, 1);
  add({"psi", "psi_deg", "dilatancy_angle_deg"}, sym.psi(), "deg", 0, 1);
  add({"q_peak", "q_peak_kpa", "peak_deviator_kpa", "q_peak_kPa"}, "q_peak", "kPa", 1e4, 1e-3);
  return out;
}

void draw_columns_against(Canvas& cv, const Rect& r, const Table& t,
                          std::vector<MacroColumn> panels, const std::vector<double>& x,
                          const std::string& x_label, const std::vector<int>& group,
                          const std::vector<std::string>& group_names, const std::string& title) {
  const Sizes sz(cv);
  const int n = static_cast<int>(panels.size());
  const int cols = n <= 1 ? 1 : n <= 4 ? 2 : 3;
  const int rows = (n + cols - 1) / cols;
  const float lh = cv.line_height();
  cv.text({r.x0 + 4, r.y0}, rgba(255, 255, 255), title);
  const auto cells = grid_cells({r.x0, r.y0 + lh * 1.5f, r.x1, r.y1}, cols, rows, lh);
  const int groups = group_names.empty() ? 1 : static_cast<int>(group_names.size());
  for (int k = 0; k < n; ++k) {
    Columns store;
    std::vector<PlotSeries> ser;
    const auto y = t.numbers(panels[k].col);
    for (int g = 0; g < groups; ++g) {
      std::vector<std::pair<double, double>> pts;
      for (size_t i = 0; i < x.size() && i < y.size(); ++i)
        if ((group.empty() || group[i] == g) && std::isfinite(x[i]) && std::isfinite(y[i]))
          pts.push_back({x[i], y[i] * panels[k].scale});
      std::sort(pts.begin(), pts.end());
      std::vector<double> xs, ys;
      for (auto& [a, b] : pts) {
        xs.push_back(a);
        ys.push_back(b);
      }
      ser.push_back(series(group_names.empty() ? "" : group_names[g], store.add(std::move(xs)),
                           store.add(std::move(ys)), palette_color(g), SeriesStyle::LineMarkers,
                           MarkerShape::Circle, sz.line(2.0f), sz.line(4.5f)));
    }
    PlotOptions o;
    o.title = panels[k].title + " against " + x_label;
    o.x_label = x_label;
    o.y_label = panels[k].y_label;
    o.x_include_zero = false;
    o.y_include_zero = false;
    o.legend = k == 0 && groups > 1;
    std::vector<double> all;
    for (const auto& se : ser) all.insert(all.end(), se.ys.begin(), se.ys.end());
    o.y_range = padded(data_range(all, false), 0.1);
    std::vector<double> allx;
    for (const auto& se : ser) allx.insert(allx.end(), se.xs.begin(), se.xs.end());
    o.x_range = padded(data_range(allx, false), 0.05);
    draw_plot(cv, cells[k], o, ser);
  }
}

}  // namespace

void draw_sweep(Canvas& cv, const Rect& r, const Table& t, const Symbols& sym) {
  auto panels = macro_columns(t, sym);
  if (panels.empty())
    throw FigureDataError(t.path + ": no macro column (E, nu, phi, psi, q_peak) in the header");
  // Key columns: names with a '.', numeric, with more than one value.
  std::vector<int> varying;
  for (size_t c = 0; c < t.header.size(); ++c) {
    if (t.header[c].find('.') == std::string::npos) continue;
    const auto v = t.numbers(static_cast<int>(c));
    std::set<double> distinct;
    for (double x : v)
      if (std::isfinite(x)) distinct.insert(x);
    if (distinct.size() > 1) varying.push_back(static_cast<int>(c));
  }
  if (varying.empty())
    throw FigureDataError(t.path +
                          ": no swept key (a numeric section.key column with several values)");
  // Along x the key with the most distinct values; a second one groups the lines.
  auto distinct_count = [&](int c) {
    std::set<double> d;
    for (double x : t.numbers(c))
      if (std::isfinite(x)) d.insert(x);
    return d.size();
  };
  std::stable_sort(varying.begin(), varying.end(),
                   [&](int a, int b) { return distinct_count(a) > distinct_count(b); });
  const int kx = varying[0];
  std::vector<int> group;
  std::vector<std::string> names;
  if (varying.size() > 1) {
    const int kg = varying[1];
    const auto g = t.numbers(kg);
    std::map<double, int> ids;
    for (double v : g)
      if (std::isfinite(v)) ids.emplace(v, 0);
    int id = 0;
    for (auto& [v, i] : ids) {
      i = id++;
      char b[96];
      std::snprintf(b, sizeof b, "%s = %g", t.header[kg].c_str(), v);
      names.push_back(b);
    }
    for (double v : g) group.push_back(std::isfinite(v) ? ids[v] : -1);
  }
  draw_columns_against(cv, r, t, panels, t.numbers(kx), t.header[kx], group, names,
                       "sweep " + t.path + ": " + std::to_string(t.rows.size()) + " rows");
}

void draw_calibration(Canvas& cv, const Rect& r, const Table& t, const Symbols& sym) {
  std::vector<MacroColumn> panels;
  for (size_t c = 0; c < t.header.size(); ++c) {
    const std::string h = t.header[c];
    std::string l = h;
    for (char& ch : l) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    const auto v = t.numbers(static_cast<int>(c));
    const bool numeric = std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    if (numeric &&
        (l.find("error") != std::string::npos || l.find("objective") != std::string::npos ||
         l.find("loss") != std::string::npos || l.find("misfit") != std::string::npos)) {
      panels.push_back({h, h + " [-]", static_cast<int>(c), 1});
      break;  // the total (first) error column
    }
  }
  for (auto& m : macro_columns(t, sym)) panels.push_back(m);
  for (size_t c = 0; c < t.header.size() && panels.size() < 9; ++c)
    if (t.header[c].rfind("material.", 0) == 0) {
      const auto v = t.numbers(static_cast<int>(c));
      if (std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
        panels.push_back({t.header[c], t.header[c], static_cast<int>(c), 1});
    }
  if (panels.empty())
    throw FigureDataError(t.path + ": no error, macro or material.* column in the header");
  std::vector<double> x;
  const int ce = t.column_of({"evaluation", "eval", "index", "iteration", "n"});
  if (ce >= 0) {
    x = t.numbers(ce);
  } else {
    for (size_t i = 0; i < t.rows.size(); ++i) x.push_back(static_cast<double>(i + 1));
  }
  draw_columns_against(
      cv, r, t, panels, x, "evaluation", {}, {},
      "calibration " + t.path + ": " + std::to_string(t.rows.size()) + " evaluations");
}

namespace {

// One scatter-and-line panel: points grouped (one colour per group), each group sorted by x.
void group_panel(
    Canvas& cv, const Rect& cell, const std::string& title, const std::string& x_label,
    const std::string& y_label,
    const std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>>& groups,
    bool legend, const std::string& empty_note = "no completed test") {
  const Sizes sz(cv);
  Columns store;
  std::vector<PlotSeries> ser;
  std::vector<double> allx, ally;
  for (size_t g = 0; g < groups.size(); ++g) {
    auto pts = groups[g].second;
    std::sort(pts.begin(), pts.end());
    std::vector<double> xs, ys;
    for (auto& [a, b] : pts) {
      xs.push_back(a), ys.push_back(b);
      allx.push_back(a), ally.push_back(b);
    }
    ser.push_back(series(groups[g].first, store.add(std::move(xs)), store.add(std::move(ys)),
                         palette_color(static_cast<int>(g)), SeriesStyle::LineMarkers,
                         MarkerShape::Circle, sz.line(1.5f), sz.line(3.5f)));
  }
  PlotOptions o;
  o.title = allx.empty() ? title + " (" + empty_note + ")" : title;
  o.x_label = x_label;
  o.y_label = y_label;
  o.x_include_zero = o.y_include_zero = false;
  o.legend = legend && groups.size() > 1 && !allx.empty();
  if (!allx.empty()) {
    o.x_range = padded(data_range(allx, false), 0.08);
    o.y_range = padded(data_range(ally, false), 0.12);
  }
  draw_plot(cv, cell, o, ser);
}

}  // namespace

void draw_calibration(Canvas& cv, const Rect& r, const CalibrationData& d, const References& refs,
                      const Symbols& sym) {
  const float lh = cv.line_height();
  cv.text({r.x0 + 4, r.y0}, rgba(255, 255, 255),
          "calibration " + d.dir + ": " + std::to_string(d.evaluations.rows.size()) + " DEM tests" +
              (d.candidates ? ", " + std::to_string(d.candidates->rows.size()) + " candidates"
                            : std::string()));
  // Three rows: the search and Fig. 11's first two panels; Fig. 11's other two and psi;
  // the verification's curves.
  const Rect body{r.x0, r.y0 + lh * 1.5f, r.x1, r.y1};
  const float row_h = (body.height() - 2 * lh) / 3;
  const Rect top{body.x0, body.y0, body.x1, body.y0 + 2 * row_h + lh};
  const Rect bottom{body.x0, top.y1 + lh, body.x1, body.y1};
  // Which keys were free: the sensitivity runs' or the candidates' columns.
  auto free_key = [&](const char* key) {
    return (d.sensitivity && d.sensitivity->column(key) >= 0) ||
           (d.candidates && d.candidates->column(key) >= 0);
  };
  // With the sample's porosity free, two more panels (E and psi against it): a 4 x 2 grid.
  const bool porosity = free_key("sample.porosity");
  const auto cells = grid_cells(top, porosity ? 4 : 3, 2, lh);

  // 1. The objective of every candidate (log10) and the best so far.
  {
    std::vector<std::pair<double, double>> all, best;
    if (d.candidates) {
      const Table& c = *d.candidates;
      const auto id = c.numbers(c.column("candidate"));
      const int co = c.column("objective"), cb = c.column("best_so_far");
      const auto obj = co >= 0 ? c.numbers(co) : std::vector<double>{};
      const auto bst = cb >= 0 ? c.numbers(cb) : std::vector<double>{};
      for (size_t i = 0; i < id.size(); ++i) {
        if (i < obj.size() && obj[i] > 0 && std::isfinite(obj[i]))
          all.push_back({id[i], std::log10(obj[i])});
        if (i < bst.size() && bst[i] > 0 && std::isfinite(bst[i]))
          best.push_back({id[i], std::log10(bst[i])});
      }
    }
    group_panel(cv, cells[0], "error against candidate", "candidate",
                "log10 objective (0: at tolerance)", {{"candidate", all}, {"best so far", best}},
                true);
  }
  // 2-6. The paper's Fig. 11 at the result: one parameter moved alone (the sensitivity runs,
  // moved_key = that key, plus the centre), one line per sigma3.
  struct Fig11 {
    const char* key;
    const char* measure;
    std::string title, x_label, y_label;
    double y_scale;
  };
  // Hertz-Mindlin calibrations move the grains' E and nu where the linear law moves kn, alpha.
  const bool hertz = !free_key("material.kn_pa") && free_key("material.young_pa");
  const Fig11 stiffness =
      hertz ? Fig11{"material.young_pa", "young_modulus_MPa", "E against grain E",
                    "grain E [Pa]",      "E [MPa]",           1}
            : Fig11{"material.kn_pa", "young_modulus_MPa", "E against kn", "kn [Pa]", "E [MPa]", 1};
  const Fig11 ratio =
      hertz ? Fig11{"material.poisson",  "poisson_ratio",   sym.nu() + " against grain " + sym.nu(),
                    "grain " + sym.nu(), sym.nu() + " [-]", 1}
            : Fig11{"material.alpha",
                    "poisson_ratio",
                    sym.nu() + " against " + (sym.greek ? "α" : "alpha"),
                    sym.greek ? "α = ks/kn" : "alpha = ks/kn",
                    sym.nu() + " [-]",
                    1};
  std::vector<Fig11> panels = {
      stiffness,
      ratio,
      {"material.beta", "peak_friction_angle_deg",
       sym.phi() + " against " + (sym.greek ? "β" : "beta"), sym.greek ? "β" : "beta",
       sym.phi() + " [deg]", 1},
      {"material.mu_deg", "peak_friction_angle_deg",
       sym.phi() + " against " + (sym.greek ? "μ" : "mu"),
       (sym.greek ? "μ" : "mu") + std::string(" [deg]"), sym.phi() + " [deg]", 1},
      {"material.eta", "dilatancy_angle_deg", sym.psi() + " against " + (sym.greek ? "η" : "eta"),
       sym.greek ? "η" : "eta", sym.psi() + " [deg]", 1}};
  if (porosity) {  // the density: E and the dilatancy move most with it
    panels.push_back(
        {"sample.porosity", "young_modulus_MPa", "E against porosity", "porosity", "E [MPa]", 1});
    panels.push_back({"sample.porosity", "dilatancy_angle_deg", sym.psi() + " against porosity",
                      "porosity", sym.psi() + " [deg]", 1});
  }
  for (size_t k = 0; k < panels.size(); ++k) {
    const Fig11& f = panels[k];
    std::map<double, std::vector<std::pair<double, double>>> by_sigma3;
    if (d.sensitivity) {
      const Table& t = *d.sensitivity;
      const int cm = t.column("moved_key"), cx = t.column(f.key), cy = t.column(f.measure),
                cs = t.column("sigma3_kPa"), cc = t.column("completed");
      if (cm >= 0 && cx >= 0 && cy >= 0 && cs >= 0) {
        const auto x = t.numbers(cx), y = t.numbers(cy), s3 = t.numbers(cs);
        const auto done = cc >= 0 ? t.numbers(cc) : std::vector<double>(x.size(), 1.0);
        for (size_t i = 0; i < t.rows.size(); ++i) {
          const std::string& moved = t.rows[i].size() > size_t(cm) ? t.rows[i][cm] : "";
          if (!(moved.empty() || moved == f.key) || !(done[i] > 0)) continue;
          if (std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(s3[i]))
            by_sigma3[s3[i]].push_back({x[i], y[i] * f.y_scale});
        }
      }
    }
    std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>> groups;
    for (auto& [s3, pts] : by_sigma3)
      groups.push_back({sym.sigma3() + fmt(" = %.0f kPa", s3), std::move(pts)});
    group_panel(cv, cells[k + 1], f.title, f.x_label, f.y_label, groups, true,
                d.sensitivity ? "no completed test" : "no sensitivity runs");
  }
  // 7. The verification series over the lab values (the studio's reference lines).
  if (!d.verification.runs.empty()) {
    // Over the calibration's own target: the Labenne references only for the Labenne table.
    References over = refs;
    if (!d.target_is_labenne()) {
      over.paper = ReferenceSet{};
      over.lab = d.target_rows ? *d.target_rows : ReferenceSet{};
      over.lab.name = "target " + std::filesystem::path(d.target).filename().string();
    }
    draw_curves(cv, bottom, d.verification, over, sym);
  } else {
    cv.text({bottom.x0 + 4, bottom.y0 + lh}, rgba(200, 200, 200),
            "no verification series (the calibration was stopped before it)");
  }
}

}  // namespace triax::plots
