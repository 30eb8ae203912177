// A small immediate-mode 2D plot drawn with ImDrawList (no plot library is packaged):
// frame, nice ticks, axis labels, auto-range, legend, hover read-out of the nearest point,
// line / marker / bar series and an optional vertical cursor (replay).
// The drawing itself lives in the shared plot library (app/plots/plot.hpp, on a Canvas),
// which `triax plot` also draws off-screen and to SVG; this is its ImGui widget.
#pragma once
#include <imgui.h>

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/plots/plot.hpp"
#include "app/studio/plot_axis.hpp"

namespace triax::studio {

using plots::MarkerShape;
using plots::palette_color;  // a qualitative palette that stays distinct on the dark theme
using plots::PlotHover;
using plots::PlotOptions;
using plots::PlotSeries;  // xs and ys are views of data owned by the caller for this frame
using plots::SeriesStyle;

// Draws at the cursor position, `size` in pixels (<= 0: fill the available width/height).
// Returns what the mouse hovers, if anything (and shows it as a tooltip).
PlotHover draw_plot(const char* id, const PlotOptions& opt, std::span<const PlotSeries> series,
                    ImVec2 size);

}  // namespace triax::studio
