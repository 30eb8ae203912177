#include "app/studio/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace triax::studio {

ImU32 palette_color(int i, int alpha) {
  static constexpr unsigned char rgb[][3] = {{86, 180, 233},  {230, 159, 0},   {0, 158, 115},
                                             {240, 228, 66},  {204, 121, 167}, {213, 94, 0},
                                             {160, 160, 255}, {180, 220, 120}};
  const auto& c = rgb[static_cast<unsigned>(i) % 8];
  return IM_COL32(c[0], c[1], c[2], alpha);
}

namespace {

AxisRange series_range(std::span<const PlotSeries> series, bool x, double scale,
                       bool include_zero) {
  std::vector<double> v;
  for (const auto& s : series) {
    const auto& d = x ? s.xs : s.ys;
    for (double e : d) v.push_back(e * scale);
    if (s.style == SeriesStyle::Bars && !x) v.push_back(0.0);
  }
  return data_range(v, include_zero);
}

void draw_marker(ImDrawList* dl, ImVec2 p, MarkerShape m, float r, ImU32 col) {
  switch (m) {
    case MarkerShape::Circle:
      dl->AddCircleFilled(p, r, col, 12);
      break;
    case MarkerShape::Square:
      dl->AddRectFilled({p.x - r, p.y - r}, {p.x + r, p.y + r}, col);
      break;
    case MarkerShape::Diamond:
      dl->AddQuadFilled({p.x, p.y - r * 1.3f}, {p.x + r * 1.3f, p.y}, {p.x, p.y + r * 1.3f},
                        {p.x - r * 1.3f, p.y}, col);
      break;
    case MarkerShape::Triangle:
      dl->AddTriangleFilled({p.x, p.y - r * 1.3f}, {p.x + r * 1.2f, p.y + r * 0.8f},
                            {p.x - r * 1.2f, p.y + r * 0.8f}, col);
      break;
  }
}

}  // namespace

PlotHover draw_plot(const char* id, const PlotOptions& opt, std::span<const PlotSeries> series,
                    ImVec2 size) {
  PlotHover hover;
  ImGui::PushID(id);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0) size.x = avail.x;
  if (size.y <= 0) size.y = avail.y;
  size.x = std::max(size.x, 120.0f);
  size.y = std::max(size.y, 90.0f);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("plot", size);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p1(p0.x + size.x, p0.y + size.y);
  const float line_h = ImGui::GetTextLineHeight();

  // Ranges and ticks (displayed units).
  AxisTicks xt =
      opt.x_range
          ? ticks_within(*opt.x_range, opt.x_ticks)
          : nice_ticks(series_range(series, true, opt.x_scale, opt.x_include_zero), opt.x_ticks);
  AxisTicks yt =
      opt.y_range
          ? ticks_within(*opt.y_range, opt.y_ticks)
          : nice_ticks(series_range(series, false, opt.y_scale, opt.y_include_zero), opt.y_ticks);

  // Frame layout: room on the left for the widest y label, at the bottom for x labels.
  float ylab_w = 0;
  for (double v : yt.values)
    ylab_w = std::max(ylab_w, ImGui::CalcTextSize(format_tick(v, yt.decimals).c_str()).x);
  const float left = p0.x + ylab_w + 8 + (opt.y_label.empty() ? 0 : line_h + 4);
  const float top = p0.y + (opt.title.empty() ? 4 : line_h + 6);
  const float right = p1.x - 8;
  const float bottom = p1.y - line_h - 6 - (opt.x_label.empty() ? 0 : line_h + 2);
  if (right - left < 20 || bottom - top < 20) {
    ImGui::PopID();
    return hover;
  }
  auto px = [&](double x) {
    return static_cast<float>(map_linear(x * opt.x_scale, xt.lo, xt.hi, left, right));
  };
  auto py = [&](double y) {
    return static_cast<float>(map_linear(y * opt.y_scale, yt.lo, yt.hi, bottom, top));
  };

  const ImU32 grid = IM_COL32(255, 255, 255, 28);
  const ImU32 axis = IM_COL32(200, 200, 200, 200);
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  dl->AddRectFilled({left, top}, {right, bottom}, IM_COL32(20, 22, 28, 255));
  if (!opt.title.empty()) {
    const ImVec2 ts = ImGui::CalcTextSize(opt.title.c_str());
    dl->AddText({(left + right - ts.x) * 0.5f, p0.y + 2}, text, opt.title.c_str());
  }
  for (double v : xt.values) {
    const float x = static_cast<float>(map_linear(v, xt.lo, xt.hi, left, right));
    dl->AddLine({x, top}, {x, bottom}, grid);
    dl->AddLine({x, bottom}, {x, bottom + 4}, axis);
    const std::string s = format_tick(v, xt.decimals);
    const float w = ImGui::CalcTextSize(s.c_str()).x;
    dl->AddText({x - w * 0.5f, bottom + 4}, text, s.c_str());
  }
  for (double v : yt.values) {
    const float y = static_cast<float>(map_linear(v, yt.lo, yt.hi, bottom, top));
    dl->AddLine({left, y}, {right, y}, grid);
    dl->AddLine({left - 4, y}, {left, y}, axis);
    const std::string s = format_tick(v, yt.decimals);
    const float w = ImGui::CalcTextSize(s.c_str()).x;
    dl->AddText({left - 6 - w, y - line_h * 0.5f}, text, s.c_str());
  }
  dl->AddRect({left, top}, {right, bottom}, axis);
  if (!opt.x_label.empty()) {
    const ImVec2 ts = ImGui::CalcTextSize(opt.x_label.c_str());
    dl->AddText({(left + right - ts.x) * 0.5f, bottom + line_h + 6}, text, opt.x_label.c_str());
  }
  if (!opt.y_label.empty()) {
    // ImGui has no rotated text: draw it flat, then turn its vertices by 90 degrees.
    // Laid out inside the frame (AddText culls glyphs outside the clip rectangle), then
    // each vertex is turned about the text's centre and moved to the left margin.
    const ImVec2 ts = ImGui::CalcTextSize(opt.y_label.c_str());
    const ImVec2 c(p0.x + line_h * 0.5f + 1, (top + bottom) * 0.5f);
    const ImVec2 t(left + ts.x * 0.5f + 2, top + ts.y * 0.5f + 2);
    const int v0 = dl->VtxBuffer.Size;
    dl->AddText({t.x - ts.x * 0.5f, t.y - ts.y * 0.5f}, text, opt.y_label.c_str());
    for (int i = v0; i < dl->VtxBuffer.Size; ++i) {
      ImVec2& v = dl->VtxBuffer[i].pos;
      const float dx = v.x - t.x, dy = v.y - t.y;
      v = ImVec2(c.x + dy, c.y - dx);  // counter-clockwise: reads bottom to top
    }
  }

  // Series, clipped to the frame.
  dl->PushClipRect({left, top}, {right + 1, bottom + 1}, true);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  float best_d2 = 14.0f * 14.0f;
  for (const auto& s : series) {
    const size_t n = std::min(s.xs.size(), s.ys.size());
    if (n == 0) continue;
    if (s.style == SeriesStyle::Bars) {
      // Bars centred on x with a width of the spacing between centres.
      const double w = n > 1 ? (s.xs[1] - s.xs[0]) : 1.0;
      for (size_t i = 0; i < n; ++i) {
        const float xa = px(s.xs[i] - 0.45 * w), xb = px(s.xs[i] + 0.45 * w);
        const float ya = py(0.0), yb = py(s.ys[i]);
        dl->AddRectFilled({xa, std::min(ya, yb)}, {xb, std::max(ya, yb)}, s.color);
        if (hovered && mouse.x >= xa && mouse.x <= xb) {
          hover = {true, s.label, s.xs[i] * opt.x_scale, s.ys[i] * opt.y_scale};
          best_d2 = 0;
        }
      }
      continue;
    }
    const bool line = s.style == SeriesStyle::Line || s.style == SeriesStyle::LineMarkers ||
                      s.style == SeriesStyle::DashedLine;
    const bool markers = s.style == SeriesStyle::Markers || s.style == SeriesStyle::LineMarkers;
    if (line) {
      std::vector<ImVec2> pts;
      pts.reserve(n);
      for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.xs[i]) || !std::isfinite(s.ys[i])) continue;
        pts.emplace_back(px(s.xs[i]), py(s.ys[i]));
      }
      if (s.style == SeriesStyle::DashedLine) {
        for (size_t i = 1; i < pts.size(); ++i) {
          const ImVec2 a = pts[i - 1], b = pts[i];
          const float len = std::hypot(b.x - a.x, b.y - a.y);
          for (float t = 0; t < len; t += 10.0f) {
            const float t1 = std::min(t + 6.0f, len);
            dl->AddLine({a.x + (b.x - a.x) * t / len, a.y + (b.y - a.y) * t / len},
                        {a.x + (b.x - a.x) * t1 / len, a.y + (b.y - a.y) * t1 / len}, s.color,
                        s.thickness);
          }
        }
      } else if (pts.size() >= 2) {
        dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), s.color, 0, s.thickness);
      }
    }
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.xs[i]) || !std::isfinite(s.ys[i])) continue;
      const ImVec2 p(px(s.xs[i]), py(s.ys[i]));
      if (markers) draw_marker(dl, p, s.marker, s.marker_size, s.color);
      if (hovered && s.hoverable) {
        const float d2 = (p.x - mouse.x) * (p.x - mouse.x) + (p.y - mouse.y) * (p.y - mouse.y);
        if (d2 < best_d2) {
          best_d2 = d2;
          hover = {true, s.label, s.xs[i] * opt.x_scale, s.ys[i] * opt.y_scale};
        }
      }
    }
  }
  if (opt.cursor_x) {
    const float x = px(*opt.cursor_x);
    dl->AddLine({x, top}, {x, bottom}, IM_COL32(255, 255, 255, 160), 1.5f);
  }
  dl->PopClipRect();

  // Legend: top-left inside the frame, one row per labelled series.
  if (opt.legend) {
    float y = top + 4, w = 0;
    int rows = 0;
    for (const auto& s : series)
      if (!s.label.empty()) {
        w = std::max(w, ImGui::CalcTextSize(s.label.c_str()).x);
        ++rows;
      }
    if (rows > 0) {
      const float x = opt.legend_bottom_right ? right - w - 32 : left + 6;
      if (opt.legend_bottom_right) y = bottom - rows * line_h - 6;
      dl->AddRectFilled({x - 3, y - 2}, {x + w + 26, y + rows * line_h + 2},
                        IM_COL32(10, 10, 14, 190));
      for (const auto& s : series) {
        if (s.label.empty()) continue;
        const float cy = y + line_h * 0.5f;
        if (s.style == SeriesStyle::Markers)
          draw_marker(dl, {x + 9, cy}, s.marker, 4, s.color);
        else
          dl->AddLine({x, cy}, {x + 18, cy}, s.color, 3);
        dl->AddText({x + 22, y}, text, s.label.c_str());
        y += line_h;
      }
    }
  }

  // Hover read-out: cross-hair on the nearest point with its coordinates.
  if (hover.active) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s\n%s: %.4g\n%s: %.4g", hover.series.c_str(),
                  opt.x_label.c_str(), hover.x, opt.y_label.c_str(), hover.y);
    ImGui::SetTooltip("%s", buf);
  }
  ImGui::PopID();
  return hover;
}

}  // namespace triax::studio
