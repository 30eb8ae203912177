// What the plot code draws through: lines, polylines, markers, rectangles, polygons, text
// with measured extents, clipping, and named groups. One implementation draws into an
// ImDrawList (the studio's panels and the off-screen PNG figures), another writes SVG
// elements (figures for papers, and tests that count the curves). Pixels, origin top left.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace triax::plots {

// Colours in Dear ImGui's packed layout (IM_COL32: R in the low byte, A in the high one),
// so the studio passes its ImU32 values as they are.
using Color = std::uint32_t;
constexpr Color rgba(unsigned r, unsigned g, unsigned b, unsigned a = 255) {
  return (Color(a) << 24) | (Color(b) << 16) | (Color(g) << 8) | Color(r);
}
constexpr unsigned red_of(Color c) {
  return c & 0xFF;
}
constexpr unsigned green_of(Color c) {
  return (c >> 8) & 0xFF;
}
constexpr unsigned blue_of(Color c) {
  return (c >> 16) & 0xFF;
}
constexpr unsigned alpha_of(Color c) {
  return (c >> 24) & 0xFF;
}

struct Pt {
  float x = 0, y = 0;
};

struct Rect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
};

enum class MarkerShape { Circle, Square, Diamond, Triangle };

class Canvas {
 public:
  virtual ~Canvas() = default;

  virtual void line(Pt a, Pt b, Color c, float thickness = 1.0f) = 0;
  // An open polyline; `dashed`: 6 px dashes, 4 px gaps along each segment.
  virtual void polyline(std::span<const Pt> pts, Color c, float thickness, bool dashed = false) = 0;
  virtual void rect_filled(Pt a, Pt b, Color c) = 0;
  virtual void rect(Pt a, Pt b, Color c, float thickness = 1.0f) = 0;
  virtual void circle(Pt centre, float r, Color c, int segments, float thickness = 1.0f) = 0;
  virtual void convex_polygon_filled(std::span<const Pt> pts, Color c) = 0;
  virtual void marker(Pt p, MarkerShape shape, float r, Color c) = 0;

  // Text with its top-left corner at p (one line).
  virtual void text(Pt p, Color c, std::string_view s) = 0;
  // Text turned 90 degrees counter-clockwise (reads bottom to top), centred on `centre`.
  virtual void text_vertical(Pt centre, Color c, std::string_view s) = 0;
  virtual Pt text_size(std::string_view s) const = 0;
  virtual float line_height() const = 0;

  // Clipping to a rectangle (nested: intersected with the enclosing one).
  virtual void push_clip(Pt a, Pt b) = 0;
  virtual void pop_clip() = 0;

  // Named groups around what a plot or a series draws. The SVG canvas writes
  // <g class="kind" data-label="label">; the raster canvases ignore them.
  virtual void begin_group(std::string_view /*kind*/, std::string_view /*label*/) {}
  virtual void end_group() {}
};

}  // namespace triax::plots
