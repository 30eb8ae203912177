#include "render/overlay.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

// stb_easy_font: a header of static functions; only this file includes it.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace triax::render {
namespace {

struct EasyVertex {
  float x, y, z;
  unsigned char c[4];
};

std::string format_value(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

float text_width(const std::string& text, float scale) {
  std::string copy = text;  // stb takes a non-const char*
  return stb_easy_font_width(copy.data()) * scale;
}

void append_rect(std::vector<OverlayVertex>& out, float x0, float y0, float x1, float y1, Color c) {
  out.push_back({x0, y0, c});
  out.push_back({x1, y0, c});
  out.push_back({x1, y1, c});
  out.push_back({x0, y0, c});
  out.push_back({x1, y1, c});
  out.push_back({x0, y1, c});
}

void append_text(std::vector<OverlayVertex>& out, float x, float y, const std::string& text,
                 float scale, Color color, bool shadow) {
  if (text.empty()) return;
  std::string copy = text;
  std::vector<EasyVertex> buf(copy.size() * 80 + 64);  // ~270 bytes per character
  const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buf.data(),
                                        static_cast<int>(buf.size() * sizeof(EasyVertex)));
  const auto emit = [&](float dx, float dy, Color c) {
    for (int q = 0; q < quads; ++q) {
      const EasyVertex* v = &buf[4 * q];
      const auto px = [&](int k) { return x + dx + v[k].x * scale; };
      const auto py = [&](int k) { return y + dy + v[k].y * scale; };
      out.push_back({px(0), py(0), c});
      out.push_back({px(1), py(1), c});
      out.push_back({px(2), py(2), c});
      out.push_back({px(0), py(0), c});
      out.push_back({px(2), py(2), c});
      out.push_back({px(3), py(3), c});
    }
  };
  if (shadow) emit(scale * 0.5f, scale * 0.5f, Color{0, 0, 0, 0.85f});
  emit(0, 0, color);
}

std::vector<OverlayVertex> build_overlay(const Scene& scene, int width, int height) {
  std::vector<OverlayVertex> out;
  // Text scales with the picture so a 720p frame and a small studio view both read well.
  const float s = std::clamp(height / 360.0f, 1.0f, 3.0f);
  const Color text{0.93f, 0.95f, 0.97f, 1.0f};

  float y = 6 * s;
  for (const std::string& line : scene.hud) {
    append_text(out, 6 * s, y, line, s, text);
    y += 11 * s;
  }

  // Colour bars stacked down the right edge, labels to the right of each bar.
  const float bar_w = 9 * s, bar_h = std::min(0.32f * height, 150.0f * s);
  const float label_room = 36 * s;
  float top = 14 * s;
  for (const ColorScale& sc : scene.color_bars) {
    const float x1 = width - 6 * s - label_room, x0 = x1 - bar_w;
    const float tw = text_width(sc.title, s);
    append_text(out, std::max(2.0f, width - 4 * s - tw), top, sc.title, s, text);
    const float y0 = top + 15 * s, y1 = y0 + bar_h;
    constexpr int kSteps = 48;
    for (int k = 0; k < kSteps; ++k) {
      // Top of the bar is the maximum.
      const double t0 = 1.0 - static_cast<double>(k) / kSteps;
      const double t1 = 1.0 - static_cast<double>(k + 1) / kSteps;
      const Color c0 = sc.color(sc.min + t0 * (sc.max - sc.min));
      const Color c1 = sc.color(sc.min + t1 * (sc.max - sc.min));
      const float ya = y0 + bar_h * k / kSteps, yb = y0 + bar_h * (k + 1) / kSteps;
      out.push_back({x0, ya, c0});
      out.push_back({x1, ya, c0});
      out.push_back({x1, yb, c1});
      out.push_back({x0, ya, c0});
      out.push_back({x1, yb, c1});
      out.push_back({x0, yb, c1});
    }
    for (int k = 0; k <= 4; ++k) {
      const float ty = y1 - bar_h * k / 4.0f;
      // Ticks on the bar's left edge: beside the label they read as a minus sign.
      append_rect(out, x0 - 3 * s, ty - 0.5f * s, x0, ty + 0.5f * s, text);
      const double v = sc.min + (sc.max - sc.min) * k / 4.0;
      append_text(out, x1 + 5 * s, ty - 3.5f * s, format_value(v), s, text);
    }
    top = y1 + 16 * s;
  }

  // Legend swatches bottom left.
  float ly = height - 6 * s - 11 * s * scene.legend.size();
  for (const LegendEntry& e : scene.legend) {
    append_rect(out, 6 * s, ly, 13 * s, ly + 7 * s, e.color);
    append_text(out, 17 * s, ly, e.label, s, text);
    ly += 11 * s;
  }
  return out;
}

}  // namespace triax::render
