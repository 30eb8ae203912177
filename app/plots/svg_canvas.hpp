// The Canvas as an SVG document: semantic elements (<polyline> per curve, <text>, <rect>,
// <circle>, <polygon>) inside <g class="plot|line|markers|..." data-label="..."> groups, so
// a figure stays editable in a paper and a test can count its curves. Text is measured
// with the same font (an ImGui font of the figure context) as the PNG figures, so both
// lay out alike; the SVG names the font family and lets the viewer draw the glyphs.
#pragma once
#include <imgui.h>

#include <string>
#include <vector>

#include "app/plots/canvas.hpp"

namespace triax::plots {

class SvgCanvas final : public Canvas {
 public:
  SvgCanvas(int width, int height, ImFont* font, float font_size, std::string font_family);

  void line(Pt a, Pt b, Color c, float thickness) override;
  void polyline(std::span<const Pt> pts, Color c, float thickness, bool dashed) override;
  void rect_filled(Pt a, Pt b, Color c) override;
  void rect(Pt a, Pt b, Color c, float thickness) override;
  void circle(Pt centre, float r, Color c, int segments, float thickness) override;
  void convex_polygon_filled(std::span<const Pt> pts, Color c) override;
  void marker(Pt p, MarkerShape shape, float r, Color c) override;
  void text(Pt p, Color c, std::string_view s) override;
  void text_vertical(Pt centre, Color c, std::string_view s) override;
  Pt text_size(std::string_view s) const override;
  float line_height() const override { return size_; }
  void push_clip(Pt a, Pt b) override;
  void pop_clip() override;
  void begin_group(std::string_view kind, std::string_view label) override;
  void end_group() override;

  // The whole document (closes any open group).
  std::string finish();

 private:
  void indent();
  void append_points(std::span<const Pt> pts);
  int width_, height_;
  ImFont* font_;
  float size_;
  std::string family_;
  std::string body_;
  int depth_ = 1;
  int clip_id_ = 0;
  std::vector<int> open_;  // 0: group, 1: clip group (both close with </g>)
};

// Escapes &, <, >, " for XML text and attribute values.
std::string xml_escape(std::string_view s);

}  // namespace triax::plots
