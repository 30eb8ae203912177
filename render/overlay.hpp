// The 2-D layer drawn over the 3-D view: HUD text, colour bars with ticks and titles, the
// chain-state legend. Built as plain coloured triangles in pixel coordinates (origin top
// left, y down) so the GL side only uploads them, and tests can inspect the layout.
#pragma once
#include <string>
#include <vector>

#include "render/color.hpp"
#include "render/scene.hpp"
#include "render/theme.hpp"

namespace triax::render {

struct OverlayVertex {
  float x, y;  // pixels, origin top left
  Color color;
};

// Triangles (3 vertices each) for `text` at (x, y) = its top-left corner; `scale` 1 is
// the stb_easy_font size (about 7 px capitals, 12 px lines).
// `shadow`: the same text offset by half a pixel-scale in shadow_color first (a dark
// shadow on the dark theme, a light halo on the light one), so it reads over the spheres.
void append_text(std::vector<OverlayVertex>& out, float x, float y, const std::string& text,
                 float scale, Color color, bool shadow = true,
                 Color shadow_color = kDarkTheme.overlay_shadow);
float text_width(const std::string& text, float scale);

void append_rect(std::vector<OverlayVertex>& out, float x0, float y0, float x1, float y1, Color c);

// Everything the scene wants in the overlay for a width x height view, in the scene's
// theme. Colour bars (title, bar, ticks, labels) are sized from their measured labels and
// shrunk, never cut, to fit the view's width and height.
std::vector<OverlayVertex> build_overlay(const Scene& scene, int width, int height);

// Where build_overlay puts a colour bar: the block (title, bar and labels) and the bar.
struct ColorBarLayout {
  float block_x0, block_y0, block_x1, block_y1;
  float bar_x0, bar_y0, bar_x1, bar_y1;
  float scale;  // text scale used for this bar (below the view's when it had to shrink)
};
std::vector<ColorBarLayout> color_bar_layout(const Scene& scene, int width, int height);

}  // namespace triax::render
