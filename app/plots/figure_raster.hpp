// Off-screen figures without a display or GL: a Dear ImGui context of its own (with the
// figure font) builds the draw lists through ImDrawListCanvas, exactly as the studio's
// panels do, and a small software rasteriser turns ImGui's draw data (textured, coloured
// triangles with clip rectangles; anti-aliasing is in the geometry's alpha fringes) into
// an RGBA picture. The same context measures text for the SVG canvas.
#pragma once
#include <imgui.h>

#include <functional>
#include <string>

#include "app/plots/canvas.hpp"
#include "render/image.hpp"

namespace triax::plots {

class FigureContext {
 public:
  // font_px: the text size in pixels. The font is DejaVu Sans (Debian fonts-dejavu-core)
  // with Greek letters; without it, Dear ImGui's built-in font (ASCII) at that size.
  explicit FigureContext(float font_px);
  ~FigureContext();
  FigureContext(const FigureContext&) = delete;
  FigureContext& operator=(const FigureContext&) = delete;

  ImFont* font() const { return font_; }
  float font_size() const { return font_px_; }
  bool has_greek() const { return greek_; }  // the font draws σ, ε, φ, ψ, ν, τ, °
  const std::string& font_family() const { return family_; }

  using DrawFn = std::function<void(Canvas&)>;
  // Draws on a width x height page filled with `background`; top row first.
  render::Image raster(int width, int height, Color background, const DrawFn& draw);
  std::string svg(int width, int height, Color background, const DrawFn& draw);

 private:
  ImGuiContext* ctx_ = nullptr;
  ImFont* font_ = nullptr;
  float font_px_;
  bool greek_ = false;
  std::string family_;
  unsigned char* tex_ = nullptr;
  int tex_w_ = 0, tex_h_ = 0;
};

// Rasterises ImGui draw data into `img` (top row first, RGBA8), blending as ImGui's GL
// back end does (source alpha over), with the font atlas as the only texture.
void rasterize_draw_data(const ImDrawData& data, const unsigned char* tex_rgba, int tex_w,
                         int tex_h, render::Image& img);

// A text size that reads well on a figure of this size (20 px at 1600 x 1000).
float figure_font_px(int width, int height);

// A top-down RGBA image of w x h pixels all of colour bg (a page to compose panels on).
render::Image blank_image(int w, int h, Color bg);

}  // namespace triax::plots
