#include "app/plots/plot.hpp"

#include <algorithm>
#include <cmath>

namespace triax::plots {

Color packed(const render::Color& c) {
  return rgba(render::to_byte(c.r), render::to_byte(c.g), render::to_byte(c.b),
              render::to_byte(c.a));
}

Color packed(const render::Color& c, unsigned alpha) {
  return (packed(c) & 0x00FFFFFFu) | (Color(alpha & 0xFF) << 24);
}

PlotTheme plot_theme(const render::Theme& t) {
  PlotTheme p;
  p.text = packed(t.text);
  p.frame_bg = packed(t.panel);
  p.grid = packed(t.grid);
  p.axis = packed(t.axis);
  p.legend_bg = packed(t.legend_bg);
  p.cursor = packed(t.cursor);
  return p;
}

Color palette_color(const render::Theme& t, int i, int alpha) {
  return packed(t.series[static_cast<unsigned>(i) % t.series.size()], static_cast<unsigned>(alpha));
}

Color palette_color(int i, int alpha) {
  return palette_color(render::kDarkTheme, i, alpha);
}

std::vector<std::string> fit_title(const Canvas& cv, const std::string& title, float width,
                                   int max_lines) {
  std::vector<std::string> lines;
  const auto fits = [&](const std::string& s) { return cv.text_size(s).x <= width; };
  // `s` shortened (UTF-8: whole characters) until s + "…" fits.
  const auto cut = [&](std::string s) {
    static const std::string kEllipsis = "…";
    while (!s.empty() && !fits(s + kEllipsis)) {
      while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80) s.pop_back();
      if (!s.empty()) s.pop_back();
    }
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s.empty() ? std::string() : s + kEllipsis;
  };
  std::vector<std::string> words;
  for (size_t i = 0; i < title.size();) {
    const size_t j = std::min(title.find(' ', i), title.size());
    if (j > i) words.push_back(title.substr(i, j - i));
    i = j + 1;
  }
  std::string line;
  for (size_t w = 0; w < words.size() && max_lines > 0;) {
    const std::string joined = line.empty() ? words[w] : line + " " + words[w];
    if (fits(joined)) {
      line = joined;
      ++w;
      continue;
    }
    if (static_cast<int>(lines.size()) + 1 == max_lines) {  // the last line: cut the rest
      std::string rest = joined;
      for (size_t k = w + 1; k < words.size(); ++k) rest += " " + words[k];
      lines.push_back(cut(rest));
      return lines;
    }
    if (line.empty()) {  // one word wider than the frame on a line of its own
      lines.push_back(cut(words[w]));
      ++w;
      continue;
    }
    lines.push_back(line);
    line.clear();
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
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

const char* style_name(SeriesStyle s) {
  switch (s) {
    case SeriesStyle::Line:
      return "line";
    case SeriesStyle::Markers:
      return "markers";
    case SeriesStyle::LineMarkers:
      return "line-markers";
    case SeriesStyle::DashedLine:
      return "dashed";
    case SeriesStyle::Bars:
      return "bars";
  }
  return "line";
}

}  // namespace

PlotHover draw_plot(Canvas& cv, const Rect& area, const PlotOptions& opt,
                    std::span<const PlotSeries> series, const Pt* mouse, const PlotTheme& th) {
  PlotHover hover;
  const Pt p0{area.x0, area.y0}, p1{area.x1, area.y1};
  const float line_h = cv.line_height();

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
  auto widest_label = [&](const AxisTicks& t) {
    float w = 0;
    for (double v : t.values) w = std::max(w, cv.text_size(format_tick(v, t.decimals)).x);
    return w;
  };
  auto frame_left = [&](const AxisTicks& t) {
    return p0.x + widest_label(t) + 8 + (opt.y_label.empty() ? 0 : line_h + 4);
  };
  float left = frame_left(yt);
  // The title wraps (two lines at most, then an ellipsis) inside the plot's area.
  const std::vector<std::string> title_lines = fit_title(cv, opt.title, p1.x - p0.x - 4);
  const float top =
      p0.y + (title_lines.empty() ? 4 : line_h * static_cast<float>(title_lines.size()) + 6);
  const float right = p1.x - 8;
  const float bottom = p1.y - line_h - 6 - (opt.x_label.empty() ? 0 : line_h + 2);
  if (right - left < 20 || bottom - top < 20) return hover;
  if (opt.equal_aspect) {
    // Widen y so that a displayed unit spans as many pixels as on x.
    const double per_px = (xt.hi - xt.lo) / (right - left);
    const double need = per_px * (bottom - top);
    if (need > yt.hi - yt.lo) {
      yt = ticks_within({yt.lo, yt.lo + need}, opt.y_ticks);
      yt.hi = yt.lo + need;
      left = frame_left(yt);
    }
  }
  // Fewer x ticks while their labels would touch (long labels such as "2.5e9" on a narrow
  // panel); the y ticks are stacked and have room.
  auto x_labels_fit = [&](const AxisTicks& t) {
    return t.values.size() < 2 ||
           (widest_label(t) + 8) * static_cast<float>(t.values.size()) <= right - left;
  };
  for (int target = opt.x_ticks - 1; target >= 2 && !x_labels_fit(xt); --target)
    xt = opt.x_range
             ? ticks_within(*opt.x_range, target)
             : nice_ticks(series_range(series, true, opt.x_scale, opt.x_include_zero), target);
  auto px = [&](double x) {
    return static_cast<float>(map_linear(x * opt.x_scale, xt.lo, xt.hi, left, right));
  };
  auto py = [&](double y) {
    return static_cast<float>(map_linear(y * opt.y_scale, yt.lo, yt.hi, bottom, top));
  };

  cv.begin_group("plot", opt.title.empty() ? opt.y_label : opt.title);
  cv.rect_filled({left, top}, {right, bottom}, th.frame_bg);
  for (size_t k = 0; k < title_lines.size(); ++k) {
    // Centred over the frame, moved in where it would pass the area's edges.
    const float w = cv.text_size(title_lines[k]).x;
    const float x =
        std::clamp((left + right - w) * 0.5f, p0.x + 2, std::max(p0.x + 2, p1.x - 2 - w));
    cv.text({x, p0.y + 2 + line_h * static_cast<float>(k)}, th.text, title_lines[k]);
  }
  for (double v : xt.values) {
    const float x = static_cast<float>(map_linear(v, xt.lo, xt.hi, left, right));
    cv.line({x, top}, {x, bottom}, th.grid);
    cv.line({x, bottom}, {x, bottom + 4}, th.axis);
    const std::string s = format_tick(v, xt.decimals);
    const float w = cv.text_size(s).x;
    cv.text({x - w * 0.5f, bottom + 4}, th.text, s);
  }
  for (double v : yt.values) {
    const float y = static_cast<float>(map_linear(v, yt.lo, yt.hi, bottom, top));
    cv.line({left, y}, {right, y}, th.grid);
    cv.line({left - 4, y}, {left, y}, th.axis);
    const std::string s = format_tick(v, yt.decimals);
    const float w = cv.text_size(s).x;
    cv.text({left - 6 - w, y - line_h * 0.5f}, th.text, s);
  }
  cv.rect({left, top}, {right, bottom}, th.axis);
  if (!opt.x_label.empty()) {
    const Pt ts = cv.text_size(opt.x_label);
    cv.text({(left + right - ts.x) * 0.5f, bottom + line_h + 6}, th.text, opt.x_label);
  }
  if (!opt.y_label.empty())
    cv.text_vertical({p0.x + line_h * 0.5f + 1, (top + bottom) * 0.5f}, th.text, opt.y_label);

  // Series, clipped to the frame.
  cv.push_clip({left, top}, {right + 1, bottom + 1});
  float best_d2 = 14.0f * 14.0f;
  for (const auto& s : series) {
    const size_t n = std::min(s.xs.size(), s.ys.size());
    if (n == 0) continue;
    cv.begin_group(style_name(s.style), s.label);
    if (s.style == SeriesStyle::Bars) {
      // Bars centred on x with a width of the spacing between centres.
      const double w = n > 1 ? (s.xs[1] - s.xs[0]) : 1.0;
      for (size_t i = 0; i < n; ++i) {
        const float xa = px(s.xs[i] - 0.45 * w), xb = px(s.xs[i] + 0.45 * w);
        const float ya = py(0.0), yb = py(s.ys[i]);
        cv.rect_filled({xa, std::min(ya, yb)}, {xb, std::max(ya, yb)}, s.color);
        if (mouse && mouse->x >= xa && mouse->x <= xb) {
          hover = {true, s.label, s.xs[i] * opt.x_scale, s.ys[i] * opt.y_scale};
          best_d2 = 0;
        }
      }
      cv.end_group();
      continue;
    }
    const bool line = s.style == SeriesStyle::Line || s.style == SeriesStyle::LineMarkers ||
                      s.style == SeriesStyle::DashedLine;
    const bool markers = s.style == SeriesStyle::Markers || s.style == SeriesStyle::LineMarkers;
    if (line) {
      std::vector<Pt> pts;
      pts.reserve(n);
      for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.xs[i]) || !std::isfinite(s.ys[i])) continue;
        pts.push_back({px(s.xs[i]), py(s.ys[i])});
      }
      if (pts.size() >= 2)
        cv.polyline(pts, s.color, s.thickness, s.style == SeriesStyle::DashedLine);
    }
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.xs[i]) || !std::isfinite(s.ys[i])) continue;
      const Pt p{px(s.xs[i]), py(s.ys[i])};
      if (markers) cv.marker(p, s.marker, s.marker_size, s.color);
      if (mouse && s.hoverable) {
        const float d2 = (p.x - mouse->x) * (p.x - mouse->x) + (p.y - mouse->y) * (p.y - mouse->y);
        if (d2 < best_d2) {
          best_d2 = d2;
          hover = {true, s.label, s.xs[i] * opt.x_scale, s.ys[i] * opt.y_scale};
        }
      }
    }
    cv.end_group();
  }
  if (opt.cursor_x) {
    const float x = px(*opt.cursor_x);
    cv.line({x, top}, {x, bottom}, th.cursor, 1.5f);
  }
  cv.pop_clip();

  // Legend: top-left inside the frame (or bottom-right), one row per labelled series.
  if (opt.legend) {
    float y = top + 4, w = 0;
    int rows = 0;
    for (const auto& s : series)
      if (!s.label.empty()) {
        w = std::max(w, cv.text_size(s.label).x);
        ++rows;
      }
    if (rows > 0) {
      cv.begin_group("legend", "");
      const float sw = line_h > 14 ? line_h * 1.4f : 18.0f;  // sample line, grows with the font
      const float x = opt.legend_bottom_right ? right - w - sw - 14 : left + 6;
      if (opt.legend_bottom_right) y = bottom - rows * line_h - 6;
      cv.rect_filled({x - 3, y - 2}, {x + w + sw + 8, y + rows * line_h + 2}, th.legend_bg);
      for (const auto& s : series) {
        if (s.label.empty()) continue;
        const float cy = y + line_h * 0.5f;
        if (s.style == SeriesStyle::Markers)
          cv.marker({x + sw * 0.5f, cy}, s.marker, std::max(4.0f, line_h * 0.3f), s.color);
        else if (s.style == SeriesStyle::Bars)
          cv.rect_filled({x, cy - line_h * 0.3f}, {x + sw, cy + line_h * 0.3f}, s.color);
        else
          cv.line({x, cy}, {x + sw, cy}, s.color, 3);
        cv.text({x + sw + 4, y}, th.text, s.label);
        y += line_h;
      }
      cv.end_group();
    }
  }
  cv.end_group();
  return hover;
}

}  // namespace triax::plots
