// A small immediate-mode 2D plot drawn with ImDrawList (no plot library is packaged):
// frame, nice ticks, axis labels, auto-range, legend, hover read-out of the nearest point,
// line / marker / bar series and an optional vertical cursor (replay).
#pragma once
#include <imgui.h>

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/studio/plot_axis.hpp"

namespace triax::studio {

enum class SeriesStyle { Line, Markers, LineMarkers, DashedLine, Bars };
enum class MarkerShape { Circle, Square, Diamond, Triangle };

// One series; xs and ys are views of data owned by the caller for this frame.
struct PlotSeries {
  std::string label;  // empty: not in the legend
  std::span<const double> xs, ys;
  ImU32 color = IM_COL32(80, 160, 255, 255);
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
};

struct PlotHover {
  bool active = false;
  std::string series;
  double x = 0, y = 0;  // displayed units
};

// Draws at the cursor position, `size` in pixels (<= 0: fill the available width/height).
// Returns what the mouse hovers, if anything.
PlotHover draw_plot(const char* id, const PlotOptions& opt, std::span<const PlotSeries> series,
                    ImVec2 size);

// A qualitative palette that stays distinct on the dark theme.
ImU32 palette_color(int i, int alpha = 255);

}  // namespace triax::studio
