// What the figure compositions (figures_*.cpp) share: the studio's reference colours,
// storage for the series' data, number formatting, a PlotSeries in one call and the
// figure-scaled line widths. Internal to triax_plots; the figures are in figures.hpp.
#pragma once
#include <algorithm>
#include <cstdio>
#include <deque>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "app/plots/canvas.hpp"
#include "app/plots/figure_data.hpp"
#include "app/plots/plot.hpp"

namespace triax::plots::figure_parts {

// The references' colours: the lab's points, paper Table 3, the grey keys of the shapes.
inline Color lab_color(const render::Theme& t) {
  return packed(t.lab);
}
inline Color paper_color(const render::Theme& t) {
  return packed(t.paper);
}
inline Color key_color(const render::Theme& t) {
  return packed(t.reference_key);
}

// Storage the series' spans point into while a figure is drawn (deque: stable addresses).
struct Columns {
  std::deque<std::vector<double>> store;
  std::span<const double> add(std::vector<double> v) {
    store.push_back(std::move(v));
    return store.back();
  }
};

inline std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

inline Color run_color(const SeriesData& s, size_t i, const render::Theme& t) {
  return s.runs.size() == 1 ? palette_color(t, 0) : palette_color(t, static_cast<int>(i));
}

inline PlotSeries series(std::string label, std::span<const double> x, std::span<const double> y,
                         Color c, SeriesStyle st, MarkerShape m = MarkerShape::Circle,
                         float th = 2.0f, float ms = 4.0f) {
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

}  // namespace triax::plots::figure_parts
