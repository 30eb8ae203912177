// The 2-D layer drawn over the 3-D view: HUD text, colour bars with ticks and titles, the
// chain-state legend. Built as plain coloured triangles in pixel coordinates (origin top
// left, y down) so the GL side only uploads them, and tests can inspect the layout.
#pragma once
#include <string>
#include <vector>

#include "render/color.hpp"
#include "render/scene.hpp"

namespace triax::render {

struct OverlayVertex {
  float x, y;  // pixels, origin top left
  Color color;
};

// Triangles (3 vertices each) for `text` at (x, y) = its top-left corner; `scale` 1 is
// the stb_easy_font size (about 7 px capitals, 12 px lines).
void append_text(std::vector<OverlayVertex>& out, float x, float y, const std::string& text,
                 float scale, Color color, bool shadow = true);
float text_width(const std::string& text, float scale);

void append_rect(std::vector<OverlayVertex>& out, float x0, float y0, float x1, float y1, Color c);

// Everything the scene wants in the overlay for a width x height view.
std::vector<OverlayVertex> build_overlay(const Scene& scene, int width, int height);

}  // namespace triax::render
