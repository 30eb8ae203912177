// The 2-D plot of the studio and of `triax plot`, drawn on a Canvas: frame, nice ticks,
// axis labels, auto-range, legend, the nearest point to a mouse position (hover), line /
// marker / bar series and an optional vertical cursor (replay, movie marker). The studio's
// `triax::studio::draw_plot` (app/studio/plot.hpp) wraps it for ImGui windows.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/plots/canvas.hpp"
#include "app/plots/plot_axis.hpp"
#include "render/theme.hpp"

namespace triax::plots {

enum class SeriesStyle { Line, Markers, LineMarkers, DashedLine, Bars };

// One series; xs and ys are views of data owned by the caller while the plot is drawn.
struct PlotSeries {
  std::string label;  // empty: not in the legend
  std::span<const double> xs, ys;
  Color color = rgba(80, 160, 255);
  SeriesStyle style = SeriesStyle::Line;
  MarkerShape marker = MarkerShape::Circle;
  float thickness = 2.0f;
  float marker_size = 4.0f;
  bool hoverable = true;
};

struct PlotOptions {
  std::string title;
  std::string x_label, y_label;
  // Multiply the stored values for display (e.g. strain -> %, Pa -> kPa).
  double x_scale = 1, y_scale = 1;
  bool x_include_zero = true, y_include_zero = true;
  std::optional<AxisRange> x_range, y_range;  // in displayed units; unset: auto
  std::optional<double> cursor_x;             // stored units; vertical line
  bool legend = true;
  bool legend_bottom_right = false;  // where curves rise from the bottom-left (q-eps1)
  int x_ticks = 6, y_ticks = 5;
  // One displayed unit is as long on both axes (Mohr circles stay round): the y range is
  // widened (never narrowed) to the frame's aspect.
  bool equal_aspect = false;
};

struct PlotHover {
  bool active = false;
  std::string series;
  double x = 0, y = 0;  // displayed units
};

// The colours a plot uses; the defaults are the studio's (the dark theme).
struct PlotTheme {
  Color text = rgba(255, 255, 255);
  Color frame_bg = rgba(20, 22, 28);
  Color grid = rgba(255, 255, 255, 28);
  Color axis = rgba(200, 200, 200, 200);
  Color legend_bg = rgba(10, 10, 14, 190);
  Color cursor = rgba(255, 255, 255, 160);
};
// The studio's window background (the figures' page colour in the dark theme).
constexpr Color kWindowBackground = rgba(23, 26, 31);

// A theme colour (render/theme.hpp) in the plots' packed layout.
Color packed(const render::Color& c);
Color packed(const render::Color& c, unsigned alpha);
// The plot colours of a theme (plot_theme(kDarkTheme) is PlotTheme{}).
PlotTheme plot_theme(const render::Theme& theme);

// Draws the plot in `area`. With `mouse`, returns the series point nearest to it (within
// 14 px); the caller shows it (the studio as a tooltip).
PlotHover draw_plot(Canvas& canvas, const Rect& area, const PlotOptions& opt,
                    std::span<const PlotSeries> series, const Pt* mouse = nullptr,
                    const PlotTheme& theme = {});

// A qualitative palette that stays distinct on the dark theme (the studio's), and the one
// of a theme.
Color palette_color(int i, int alpha = 255);
Color palette_color(const render::Theme& theme, int i, int alpha = 255);

// The lines of a title that fit `width` at the canvas' font: wrapped at spaces, at most
// max_lines; a word wider than the width, or what is left after the last line, is cut
// with an ellipsis so that every line fits.
std::vector<std::string> fit_title(const Canvas& cv, const std::string& title, float width,
                                   int max_lines = 2);

}  // namespace triax::plots
