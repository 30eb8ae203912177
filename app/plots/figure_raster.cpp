#include "app/plots/figure_raster.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/plots/imgui_canvas.hpp"
#include "app/plots/svg_canvas.hpp"

namespace triax::plots {

namespace {

constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Restores the caller's ImGui context (the studio has its own) on scope exit.
class ContextScope {
 public:
  explicit ContextScope(ImGuiContext* c) : prev_(ImGui::GetCurrentContext()) {
    ImGui::SetCurrentContext(c);
  }
  ~ContextScope() { ImGui::SetCurrentContext(prev_); }

 private:
  ImGuiContext* prev_;
};

struct Vtx {
  float x, y, u, v, c[4];
};

float edge(float ax, float ay, float bx, float by, float px, float py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// Pixels on an edge belong to the triangle on its top or left side only (no double blend
// where the triangles of a shape meet).
bool top_left(const Vtx& a, const Vtx& b) {
  return (a.y == b.y && b.x > a.x) || b.y < a.y;
}

void raster_triangle(Vtx v0, Vtx v1, Vtx v2, const float clip[4], const unsigned char* tex, int tw,
                     int th, render::Image& img) {
  float area = edge(v0.x, v0.y, v1.x, v1.y, v2.x, v2.y);
  if (std::abs(area) < 1e-8f) return;
  if (area < 0) {
    std::swap(v1, v2);
    area = -area;
  }
  const float minx = std::max({clip[0], std::min({v0.x, v1.x, v2.x}), 0.0f});
  const float maxx = std::min({clip[2], std::max({v0.x, v1.x, v2.x}), float(img.width)});
  const float miny = std::max({clip[1], std::min({v0.y, v1.y, v2.y}), 0.0f});
  const float maxy = std::min({clip[3], std::max({v0.y, v1.y, v2.y}), float(img.height)});
  if (minx >= maxx || miny >= maxy) return;
  const int x0 = static_cast<int>(std::floor(minx)), x1 = static_cast<int>(std::ceil(maxx));
  const int y0 = static_cast<int>(std::floor(miny)), y1 = static_cast<int>(std::ceil(maxy));
  const bool t0 = top_left(v1, v2), t1 = top_left(v2, v0), t2 = top_left(v0, v1);
  const float inv = 1.0f / area;
  for (int y = y0; y < y1; ++y) {
    const float py = y + 0.5f;
    if (py < clip[1] || py >= clip[3]) continue;
    for (int x = x0; x < x1; ++x) {
      const float px = x + 0.5f;
      if (px < clip[0] || px >= clip[2]) continue;
      const float w0 = edge(v1.x, v1.y, v2.x, v2.y, px, py);
      const float w1 = edge(v2.x, v2.y, v0.x, v0.y, px, py);
      const float w2 = edge(v0.x, v0.y, v1.x, v1.y, px, py);
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      if ((w0 == 0 && !t0) || (w1 == 0 && !t1) || (w2 == 0 && !t2)) continue;
      const float b0 = w0 * inv, b1 = w1 * inv, b2 = w2 * inv;
      float c[4];
      for (int k = 0; k < 4; ++k) c[k] = b0 * v0.c[k] + b1 * v1.c[k] + b2 * v2.c[k];
      const float u = b0 * v0.u + b1 * v1.u + b2 * v2.u;
      const float v = b0 * v0.v + b1 * v1.v + b2 * v2.v;
      const int tx = std::clamp(static_cast<int>(u * tw), 0, tw - 1);
      const int ty = std::clamp(static_cast<int>(v * th), 0, th - 1);
      const unsigned char* t = tex + 4 * (static_cast<size_t>(ty) * tw + tx);
      const float sa = c[3] * (t[3] / 255.0f);
      if (sa <= 0) continue;
      unsigned char* d = img.rgba.data() + 4 * (static_cast<size_t>(y) * img.width + x);
      for (int k = 0; k < 3; ++k) {
        const float s = c[k] * (t[k] / 255.0f) * 255.0f;
        d[k] = static_cast<unsigned char>(std::lround(s * sa + d[k] * (1 - sa)));
      }
      d[3] = static_cast<unsigned char>(std::lround(255.0f * sa + d[3] * (1 - sa)));
    }
  }
}

}  // namespace

void rasterize_draw_data(const ImDrawData& data, const unsigned char* tex, int tw, int th,
                         render::Image& img) {
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList* dl = data.CmdLists[n];
    for (const ImDrawCmd& cmd : dl->CmdBuffer) {
      if (cmd.UserCallback) continue;
      const float clip[4] = {cmd.ClipRect.x - data.DisplayPos.x, cmd.ClipRect.y - data.DisplayPos.y,
                             cmd.ClipRect.z - data.DisplayPos.x,
                             cmd.ClipRect.w - data.DisplayPos.y};
      for (unsigned i = 0; i + 2 < cmd.ElemCount; i += 3) {
        Vtx v[3];
        for (int k = 0; k < 3; ++k) {
          const ImDrawVert& s = dl->VtxBuffer[static_cast<int>(
              cmd.VtxOffset + dl->IdxBuffer[static_cast<int>(cmd.IdxOffset + i + k)])];
          v[k].x = s.pos.x - data.DisplayPos.x;
          v[k].y = s.pos.y - data.DisplayPos.y;
          v[k].u = s.uv.x;
          v[k].v = s.uv.y;
          for (int ch = 0; ch < 4; ++ch) v[k].c[ch] = ((s.col >> (8 * ch)) & 0xFF) / 255.0f;
        }
        raster_triangle(v[0], v[1], v[2], clip, tex, tw, th, img);
      }
    }
  }
}

float figure_font_px(int width, int height) {
  const float s = std::min(width / 80.0f, height / 50.0f);
  return std::clamp(std::round(s), 13.0f, 40.0f);
}

FigureContext::FigureContext(float font_px) : font_px_(font_px) {
  ctx_ = ImGui::CreateContext();
  ContextScope scope(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;  // > 64k vertices per list
  ImGui::StyleColorsDark();
  // Anti-aliased lines from geometry (alpha fringes), not from the atlas' baked line
  // texture, whose texels the nearest-texel rasteriser can miss along long thin lines.
  ImGui::GetStyle().AntiAliasedLinesUseTex = false;
  if (std::filesystem::exists(kFontPath)) {
    static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x2027, 0x2070,
                                     0x209F, 0x2190, 0x2193, 0x2212, 0x2212, 0};
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    cfg.OversampleV = 1;
    font_ = io.Fonts->AddFontFromFileTTF(kFontPath, font_px, &cfg, ranges);
    greek_ = font_ != nullptr;
    family_ = "DejaVu Sans, Verdana, sans-serif";
  }
  if (!font_) {
    ImFontConfig cfg;
    cfg.SizePixels = font_px;
    font_ = io.Fonts->AddFontDefault(&cfg);
    family_ = "monospace";
  }
  io.Fonts->GetTexDataAsRGBA32(&tex_, &tex_w_, &tex_h_);
  io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(1)));
}

FigureContext::~FigureContext() {
  ImGui::DestroyContext(ctx_);
}

render::Image FigureContext::raster(int width, int height, Color bg, const DrawFn& draw) {
  render::Image img = blank_image(width, height, bg);
  ContextScope scope(ctx_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  ImGui::NewFrame();
  ImDrawListCanvas cv(ImGui::GetBackgroundDrawList(), font_, font_px_);
  draw(cv);
  ImGui::Render();
  if (const ImDrawData* d = ImGui::GetDrawData())
    rasterize_draw_data(*d, tex_, tex_w_, tex_h_, img);
  return img;
}

std::string FigureContext::svg(int width, int height, Color bg, const DrawFn& draw) {
  SvgCanvas cv(width, height, font_, font_px_, family_);
  cv.rect_filled({0, 0}, {static_cast<float>(width), static_cast<float>(height)}, bg);
  draw(cv);
  return cv.finish();
}

render::Image blank_image(int w, int h, Color bg) {
  render::Image img;
  img.width = w;
  img.height = h;
  img.bottom_up = false;
  img.rgba.resize(static_cast<size_t>(w) * h * 4);
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    img.rgba[i] = static_cast<uint8_t>(red_of(bg));
    img.rgba[i + 1] = static_cast<uint8_t>(green_of(bg));
    img.rgba[i + 2] = static_cast<uint8_t>(blue_of(bg));
    img.rgba[i + 3] = 255;
  }
  return img;
}

}  // namespace triax::plots
