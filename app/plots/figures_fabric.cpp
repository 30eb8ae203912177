// The fabric figure: the contact-normal rose and the histograms (figures.hpp).
#include "app/plots/figures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "app/plots/figure_parts.hpp"

namespace triax::plots {

using namespace figure_parts;

void draw_rose(Canvas& cv, const Rect& rc, std::span<const RoseSeries> ser,
               const std::string& title, const PlotTheme& th, Color rings) {
  const Pt p0{rc.x0, rc.y0};
  const Pt size{rc.width(), rc.height()};
  const float lh = cv.line_height();
  // The title wraps inside the cell (as a plot's); the rose sits below its lines.
  const std::vector<std::string> lines = fit_title(cv, title, size.x - 4);
  const float extra = lh * static_cast<float>(std::max<size_t>(lines.size(), 1) - 1);
  const Pt c{p0.x + size.x * 0.5f, p0.y + (size.y + extra) * 0.5f + lh * 0.5f};
  const float R = std::min(size.x, size.y - extra - lh * 1.6f) * 0.45f;
  cv.begin_group("rose", title);
  for (size_t k = 0; k < lines.size(); ++k)
    cv.text({p0.x + 2, p0.y + lh * static_cast<float>(k)}, th.text, lines[k]);
  for (float ring : {0.33f, 0.66f, 1.0f}) cv.circle(c, R * ring, rings, 48, 1.0f);
  cv.line({c.x - R, c.y}, {c.x + R, c.y}, rings);
  cv.line({c.x, c.y - R}, {c.x, c.y + R}, rings);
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
    float y = p0.y + lh * 1.2f + extra;
    for (const auto& s : ser) {
      cv.line({p0.x + 4, y + lh * 0.5f}, {p0.x + 4 + lh * 1.4f, y + lh * 0.5f}, s.color, 3);
      cv.text({p0.x + 8 + lh * 1.4f, y}, th.text, s.label);
      y += lh;
    }
  }
  cv.end_group();
}

void draw_fabric(Canvas& cv, const Rect& r, const SeriesData& s, const Symbols& sym,
                 const Theme& th) {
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
      es.push_back({&*run.fabric_final, single ? "end of the test" : run.label + ", end",
                    run_color(s, i, th)});
    if (single && run.fabric_isotropic)
      es.push_back({&*run.fabric_isotropic, "end of isotropic compression", palette_color(th, 1)});
  }
  if (es.empty())
    throw FigureDataError("no /fabric in " + (s.runs.empty() ? std::string("?") : s.runs[0].path));
  std::vector<RoseSeries> rs;
  for (const auto& e : es) rs.push_back({&e.f->azimuth, e.color, e.label});
  rs[0].color = (rs[0].color & 0x00FFFFFFu) | (200u << 24);
  draw_rose(cv, cells[0], rs, "azimuth of contact normals in the x-z plane (axial: y)",
            plot_theme(th), packed(th.ink, 40));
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
    draw_plot(cv, cells[k + 1], o, ser, nullptr, plot_theme(th));
  }
  (void)sym;
}

}  // namespace triax::plots
