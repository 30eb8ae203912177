// The Canvas over a Dear ImGui draw list: the studio's panels draw through it into their
// window, and the off-screen figures (figure_raster.hpp) into a draw list of their own.
#pragma once
#include <imgui.h>

#include "app/plots/canvas.hpp"

namespace triax::plots {

class ImDrawListCanvas final : public Canvas {
 public:
  // font null: the current ImGui font and size (the studio's).
  explicit ImDrawListCanvas(ImDrawList* dl, ImFont* font = nullptr, float font_size = 0);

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

  ImDrawList* draw_list() const { return dl_; }

 private:
  ImDrawList* dl_;
  ImFont* font_;
  float size_;
};

}  // namespace triax::plots
