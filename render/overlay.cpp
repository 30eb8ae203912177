#include "render/overlay.hpp"

#include <algorithm>
#include <array>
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
                 float scale, Color color, bool shadow, Color shadow_color) {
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
  if (shadow && shadow_color.a > 0) emit(scale * 0.5f, scale * 0.5f, shadow_color);
  emit(0, 0, color);
}

namespace {

// Text scales with the picture so a 720p frame and a small studio view both read well.
float view_text_scale(int height) {
  return std::clamp(height / 360.0f, 1.0f, 3.0f);
}

std::array<std::string, 5> bar_labels(const ColorScale& sc) {
  std::array<std::string, 5> l;
  for (int k = 0; k <= 4; ++k) l[k] = format_value(sc.min + (sc.max - sc.min) * k / 4.0);
  return l;
}

}  // namespace

std::vector<ColorBarLayout> color_bar_layout(const Scene& scene, int width, int height) {
  std::vector<ColorBarLayout> out;
  const float s = view_text_scale(height);
  const size_t n = scene.color_bars.size();
  if (n == 0) return out;
  // Widths at text scale 1; everything below is linear in the scale k.
  struct Unit {
    float title, room;  // title width; room right of the bar (gap + widest label)
  };
  std::vector<Unit> units;
  float k = s;
  for (const ColorScale& sc : scene.color_bars) {
    float lw = 0;
    for (const std::string& l : bar_labels(sc)) lw = std::max(lw, text_width(l, 1));
    // Room right of the bar: 36 px (scale 1) as before themes, or what the widest label
    // needs (5 px gap, the label, 2 px from the edge where the bar sits 6 px in).
    const Unit u{text_width(sc.title, 1), std::max(36.0f, lw + 1.0f)};
    units.push_back(u);
    // The block: the title (4 px from the right edge) or ticks, bar and labels.
    const float block = std::max(u.title + 4, 3 + 9 + u.room + 6);
    const float avail = width - 4.0f;  // 2 px margin on the left of the block too
    if (block * k > avail) k = std::max(0.25f, avail / block);
  }
  // Heights: title 15, bar, 16 below, from 14 at the top; the bars shrink to fit.
  float bar_h = std::min(0.32f * height, 150.0f * s);
  const float fixed = 14 * k + n * 31 * k + 4 * k;
  if (fixed + n * bar_h > height) bar_h = std::max(8.0f, (height - fixed) / n);
  float top = 14 * k;
  for (size_t i = 0; i < n; ++i) {
    const Unit& u = units[i];
    ColorBarLayout b;
    b.scale = k;
    b.bar_x1 = width - 6 * k - u.room * k;
    b.bar_x0 = b.bar_x1 - 9 * k;
    b.bar_y0 = top + 15 * k;
    b.bar_y1 = b.bar_y0 + bar_h;
    b.block_x0 = std::min(width - 4 * k - u.title * k, b.bar_x0 - 3 * k);
    b.block_x1 = static_cast<float>(width) - 2 * k;
    b.block_y0 = top - 2 * k;
    b.block_y1 = b.bar_y1 + 5 * k;
    out.push_back(b);
    top = b.bar_y1 + 16 * k;
  }
  return out;
}

std::vector<OverlayVertex> build_overlay(const Scene& scene, int width, int height) {
  std::vector<OverlayVertex> out;
  const float s = view_text_scale(height);
  const Theme& th = scene.theme ? *scene.theme : kDarkTheme;
  const Color text = th.overlay_text;
  const auto say = [&](float x, float y, const std::string& line, float k) {
    append_text(out, x, y, line, k, text, true, th.overlay_shadow);
  };

  float y = 6 * s;
  for (const std::string& line : scene.hud) {
    say(6 * s, y, line, s);
    y += 11 * s;
  }

  // Colour bars stacked down the right edge, labels to the right of each bar.
  const std::vector<ColorBarLayout> layout = color_bar_layout(scene, width, height);
  for (size_t i = 0; i < layout.size(); ++i) {
    const ColorScale& sc = scene.color_bars[i];
    const ColorBarLayout& b = layout[i];
    const float k = b.scale, bar_h = b.bar_y1 - b.bar_y0;
    if (th.bar_panel.a > 0)
      append_rect(out, b.block_x0, b.block_y0, b.block_x1, b.block_y1, th.bar_panel);
    const float tw = text_width(sc.title, k);
    say(std::max(2.0f, width - 4 * k - tw), b.block_y0 + 2 * k, sc.title, k);
    constexpr int kSteps = 48;
    for (int j = 0; j < kSteps; ++j) {
      // Top of the bar is the maximum.
      const double t0 = 1.0 - static_cast<double>(j) / kSteps;
      const double t1 = 1.0 - static_cast<double>(j + 1) / kSteps;
      const Color c0 = sc.color(sc.min + t0 * (sc.max - sc.min));
      const Color c1 = sc.color(sc.min + t1 * (sc.max - sc.min));
      const float ya = b.bar_y0 + bar_h * j / kSteps, yb = b.bar_y0 + bar_h * (j + 1) / kSteps;
      out.push_back({b.bar_x0, ya, c0});
      out.push_back({b.bar_x1, ya, c0});
      out.push_back({b.bar_x1, yb, c1});
      out.push_back({b.bar_x0, ya, c0});
      out.push_back({b.bar_x1, yb, c1});
      out.push_back({b.bar_x0, yb, c1});
    }
    if (th.bar_frame.a > 0) {
      const float w = std::max(1.0f, 0.5f * k);
      append_rect(out, b.bar_x0 - w, b.bar_y0 - w, b.bar_x1 + w, b.bar_y0, th.bar_frame);
      append_rect(out, b.bar_x0 - w, b.bar_y1, b.bar_x1 + w, b.bar_y1 + w, th.bar_frame);
      append_rect(out, b.bar_x0 - w, b.bar_y0, b.bar_x0, b.bar_y1, th.bar_frame);
      append_rect(out, b.bar_x1, b.bar_y0, b.bar_x1 + w, b.bar_y1, th.bar_frame);
    }
    const std::array<std::string, 5> labels = bar_labels(sc);
    for (int j = 0; j <= 4; ++j) {
      const float ty = b.bar_y1 - bar_h * j / 4.0f;
      // Ticks on the bar's left edge: beside the label they read as a minus sign.
      append_rect(out, b.bar_x0 - 3 * k, ty - 0.5f * k, b.bar_x0, ty + 0.5f * k, text);
      say(b.bar_x1 + 5 * k, ty - 3.5f * k, labels[j], k);
    }
  }

  // Legend swatches bottom left.
  float ly = height - 6 * s - 11 * s * scene.legend.size();
  for (const LegendEntry& e : scene.legend) {
    append_rect(out, 6 * s, ly, 13 * s, ly + 7 * s, e.color);
    say(17 * s, ly, e.label, s);
    ly += 11 * s;
  }
  return out;
}

}  // namespace triax::render
