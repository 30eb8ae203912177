#include "app/plots/imgui_canvas.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

namespace triax::plots {

namespace {
ImVec2 iv(Pt p) {
  return ImVec2(p.x, p.y);
}
}  // namespace

ImDrawListCanvas::ImDrawListCanvas(ImDrawList* dl, ImFont* font, float font_size)
    : dl_(dl),
      font_(font ? font : ImGui::GetFont()),
      size_(font_size > 0 ? font_size : (font ? font->FontSize : ImGui::GetFontSize())) {}

void ImDrawListCanvas::line(Pt a, Pt b, Color c, float thickness) {
  dl_->AddLine(iv(a), iv(b), c, thickness);
}

void ImDrawListCanvas::polyline(std::span<const Pt> pts, Color c, float thickness, bool dashed) {
  if (pts.size() < 2) return;
  if (dashed) {
    for (size_t i = 1; i < pts.size(); ++i) {
      const Pt a = pts[i - 1], b = pts[i];
      const float len = std::hypot(b.x - a.x, b.y - a.y);
      for (float t = 0; t < len; t += 10.0f) {
        const float t1 = std::min(t + 6.0f, len);
        dl_->AddLine({a.x + (b.x - a.x) * t / len, a.y + (b.y - a.y) * t / len},
                     {a.x + (b.x - a.x) * t1 / len, a.y + (b.y - a.y) * t1 / len}, c, thickness);
      }
    }
    return;
  }
  std::vector<ImVec2> v(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) v[i] = iv(pts[i]);
  dl_->AddPolyline(v.data(), static_cast<int>(v.size()), c, 0, thickness);
}

void ImDrawListCanvas::rect_filled(Pt a, Pt b, Color c) {
  dl_->AddRectFilled(iv(a), iv(b), c);
}

void ImDrawListCanvas::rect(Pt a, Pt b, Color c, float thickness) {
  dl_->AddRect(iv(a), iv(b), c, 0.0f, 0, thickness);
}

void ImDrawListCanvas::circle(Pt centre, float r, Color c, int segments, float thickness) {
  dl_->AddCircle(iv(centre), r, c, segments, thickness);
}

void ImDrawListCanvas::convex_polygon_filled(std::span<const Pt> pts, Color c) {
  std::vector<ImVec2> v(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) v[i] = iv(pts[i]);
  dl_->AddConvexPolyFilled(v.data(), static_cast<int>(v.size()), c);
}

void ImDrawListCanvas::marker(Pt p, MarkerShape m, float r, Color col) {
  switch (m) {
    case MarkerShape::Circle:
      dl_->AddCircleFilled(iv(p), r, col, 12);
      break;
    case MarkerShape::Square:
      dl_->AddRectFilled({p.x - r, p.y - r}, {p.x + r, p.y + r}, col);
      break;
    case MarkerShape::Diamond:
      dl_->AddQuadFilled({p.x, p.y - r * 1.3f}, {p.x + r * 1.3f, p.y}, {p.x, p.y + r * 1.3f},
                         {p.x - r * 1.3f, p.y}, col);
      break;
    case MarkerShape::Triangle:
      dl_->AddTriangleFilled({p.x, p.y - r * 1.3f}, {p.x + r * 1.2f, p.y + r * 0.8f},
                             {p.x - r * 1.2f, p.y + r * 0.8f}, col);
      break;
  }
}

void ImDrawListCanvas::text(Pt p, Color c, std::string_view s) {
  dl_->AddText(font_, size_, iv(p), c, s.data(), s.data() + s.size());
}

void ImDrawListCanvas::text_vertical(Pt centre, Color c, std::string_view s) {
  // ImGui has no rotated text: draw it flat, then turn its vertices by 90 degrees. It is
  // laid out where it fits inside the clip rectangle (AddText culls glyphs outside it),
  // then each vertex is turned about the layout's centre and moved to `centre`.
  const Pt ts = text_size(s);
  const ImVec4 clip =
      dl_->_ClipRectStack.Size ? dl_->_ClipRectStack.back() : ImVec4(0, 0, 1e6f, 1e6f);
  const Pt t{std::max(centre.x, clip.x + ts.x * 0.5f + 2),
             std::max(centre.y, clip.y + ts.y * 0.5f + 2)};
  const int v0 = dl_->VtxBuffer.Size;
  dl_->AddText(font_, size_, {t.x - ts.x * 0.5f, t.y - ts.y * 0.5f}, c, s.data(),
               s.data() + s.size());
  for (int i = v0; i < dl_->VtxBuffer.Size; ++i) {
    ImVec2& v = dl_->VtxBuffer[i].pos;
    const float dx = v.x - t.x, dy = v.y - t.y;
    v = ImVec2(centre.x + dy, centre.y - dx);  // counter-clockwise: reads bottom to top
  }
}

Pt ImDrawListCanvas::text_size(std::string_view s) const {
  const ImVec2 t = font_->CalcTextSizeA(size_, FLT_MAX, 0.0f, s.data(), s.data() + s.size());
  return {std::floor(t.x + 0.95f), t.y};  // rounded as ImGui::CalcTextSize does
}

void ImDrawListCanvas::push_clip(Pt a, Pt b) {
  dl_->PushClipRect(iv(a), iv(b), true);
}
void ImDrawListCanvas::pop_clip() {
  dl_->PopClipRect();
}

}  // namespace triax::plots
