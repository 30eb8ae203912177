#include "app/cli/lesson_movie.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "app/plots/figure_raster.hpp"
#include "app/plots/plot.hpp"
#include "render/color_mode.hpp"
#include "render/lesson_scene_renderer.hpp"
#include "render/movie_writer.hpp"
#include "render/theme.hpp"

namespace triax {

namespace {

using plots::Canvas;
using plots::Color;
using plots::Pt;
using plots::rgba;

// The colours of a lesson page, from the theme (render/theme.hpp) that the 3-D view uses too.
using plots::packed;

struct Look {
  const render::Theme* theme;
  Color page, text, muted, ok, fail, closed_form, ink;
  plots::PlotTheme plot;
  Color series(int i) const { return packed(theme->series[static_cast<size_t>(i) % 8]); }
};

Look look_for(const std::string& name) {
  const render::Theme& t = render::theme_by_name(name);  // throws invalid_argument
  Look l;
  l.theme = &t;
  l.page = packed(t.background);
  l.text = packed(t.text);
  l.muted = packed(t.muted_text);
  l.ink = packed(t.ink);
  const bool light = t.name == "light";
  // Pass and fail, and the closed form's dashes: readable on either page.
  l.ok = light ? rgba(0, 130, 60) : rgba(100, 230, 130);
  l.fail = light ? rgba(200, 30, 30) : rgba(255, 100, 100);
  l.closed_form = light ? rgba(190, 110, 0, 240) : rgba(255, 225, 120, 235);  // the studio's
  l.plot = plots::plot_theme(t);
  return l;
}

// Copies `src` (either row order) into `dst` (top row first) at (x0, y0).
void blit(render::Image& dst, const render::Image& src, int x0, int y0) {
  for (int y = 0; y < src.height && y0 + y < dst.height; ++y) {
    const int sr = src.bottom_up ? src.height - 1 - y : y;
    const int w = std::min(src.width, dst.width - x0);
    if (w <= 0) return;
    std::copy_n(src.rgba.data() + 4 * static_cast<size_t>(sr) * src.width, 4 * w,
                dst.rgba.data() + 4 * (static_cast<size_t>(y0 + y) * dst.width + x0));
  }
}

// Passes everything on and remembers where each named series' line ends (in pixels): the
// tip of the engine's curve, where the moving marker and a line's note go.
class TipCanvas : public Canvas {
 public:
  explicit TipCanvas(Canvas& c) : c_(c) {}
  std::map<std::string, Pt> tips, tops;  // the last and the highest point of each line

  void line(Pt a, Pt b, Color c, float t) override { c_.line(a, b, c, t); }
  void polyline(std::span<const Pt> pts, Color c, float t, bool dashed) override {
    if (!pts.empty() && !group_.empty()) {
      tips[group_] = pts.back();
      tops[group_] = *std::min_element(pts.begin(), pts.end(),
                                       [](const Pt& a, const Pt& b) { return a.y < b.y; });
    }
    c_.polyline(pts, c, t, dashed);
  }
  void rect_filled(Pt a, Pt b, Color c) override { c_.rect_filled(a, b, c); }
  void rect(Pt a, Pt b, Color c, float t) override { c_.rect(a, b, c, t); }
  void circle(Pt p, float r, Color c, int n, float t) override { c_.circle(p, r, c, n, t); }
  void convex_polygon_filled(std::span<const Pt> pts, Color c) override {
    c_.convex_polygon_filled(pts, c);
  }
  void marker(Pt p, plots::MarkerShape s, float r, Color c) override { c_.marker(p, s, r, c); }
  void text(Pt p, Color c, std::string_view s) override { c_.text(p, c, s); }
  void text_vertical(Pt p, Color c, std::string_view s) override { c_.text_vertical(p, c, s); }
  Pt text_size(std::string_view s) const override { return c_.text_size(s); }
  float line_height() const override { return c_.line_height(); }
  void push_clip(Pt a, Pt b) override { c_.push_clip(a, b); }
  void pop_clip() override { c_.pop_clip(); }
  void begin_group(std::string_view kind, std::string_view label) override {
    group_ = kind == "line" ? std::string(label) : std::string();
    c_.begin_group(kind, label);
  }
  void end_group() override {
    group_.clear();
    c_.end_group();
  }

 private:
  Canvas& c_;
  std::string group_;
};

// Words of `text` in lines no wider than `width` on this canvas.
std::vector<std::string> wrap(const Canvas& cv, const std::string& text, float width) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string word, line;
  while (in >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && cv.text_size(longer).x > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// `s` cut (with an ellipsis) to fit `width`.
std::string fit(const Canvas& cv, std::string s, float width) {
  if (cv.text_size(s).x <= width) return s;
  while (!s.empty() && cv.text_size(s + "…").x > width) {
    s.pop_back();
    while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80) s.pop_back();
  }
  return s + "…";
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

std::optional<std::pair<int, int>> parse_movie_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x') return {};
  if (w < 320 || w > 3840 || h < 240 || h > 2160 || w % 2 || h % 2) return {};
  return std::make_pair(w, h);
}

struct LessonMovie::Impl {
  LessonMovieOptions o;
  Look look;
  LessonStory story;
  size_t phase = 0;
  std::vector<std::string> shown;
  std::unique_ptr<render::MovieWriter> movie;
  // Off-screen views by (count of views, index): each camera eases towards its scene's
  // framing box from one frame to the next (render/lesson_scene_renderer.hpp).
  std::map<std::pair<size_t, size_t>, std::unique_ptr<render::LessonFrameRenderer>> views;
  plots::FigureContext title_font, body_font, small_font;
  int title_h, caption_h, view_w, mid_h, plot_h, label_h;
  render::Image last;

  Impl(const Lesson& lesson, LessonMovieOptions opt)
      : o(std::move(opt)),
        look(look_for(o.theme)),
        story(lesson_story(lesson)),
        title_font(std::round(o.height / 26.0f)),
        body_font(std::max(13.0f, std::round(o.height / 40.0f))),
        small_font(std::max(12.0f, std::round(o.height / 50.0f))) {
    if (!render::parse_color_mode(o.color_mode))
      throw std::invalid_argument("unknown colour mode '" + o.color_mode + "'");
    const float body = body_font.font_size() * 1.18f;
    title_h = static_cast<int>(title_font.font_size() * 1.7f);
    caption_h = static_cast<int>(3 * body + body_font.font_size());
    mid_h = o.height - title_h - caption_h;
    view_w = (o.width * 11 / 20) & ~1;
    plot_h = static_cast<int>(mid_h * 0.56f);
    label_h = static_cast<int>(small_font.font_size() * 1.6f);
    render::MovieOptions mo;
    mo.path = o.path;
    mo.width = o.width;
    mo.height = o.height;
    mo.fps = o.fps;
    movie = std::make_unique<render::MovieWriter>(mo);
  }

  render::LessonFrameRenderer& view(size_t count, size_t index, int w, int h) {
    auto& r = views[{count, index}];
    if (!r) {
      render::LessonViewOptions vo;
      vo.spheres.color = *render::parse_color_mode(o.color_mode);
      vo.spheres.theme = look.theme;
      if (look.theme->name == "light") {  // dark ink on the light page, no drop shadow
        vo.style.text = look.theme->text;
        vo.style.shadow = false;
        vo.style.colored_labels = false;  // pale label colours vanish on white
        vo.style.label_box = render::Color{1, 1, 1, 0.7f};
        vo.style.outline = render::Color{0.2f, 0.2f, 0.22f, 0.9f};
      }
      r = std::make_unique<render::LessonFrameRenderer>(w, h, vo);
    }
    return *r;
  }

  render::Image compose(const Lesson& lesson) {
    const int W = o.width, H = o.height;
    const std::vector<Lesson::View> snaps = lesson.views();
    const LessonPlot plot = lesson.plot();
    const StoryState state{lesson, snaps.back().snapshot, plot};
    phase = story.phase_at(state, phase);
    const std::string& caption = story.phases().empty() ? "" : story.phases()[phase].caption;
    if (shown.empty() || shown.back() != caption) shown.push_back(caption);
    const std::vector<LessonCheck> checks = lesson.checks();
    render::Image frame = plots::blank_image(W, H, look.page);

    // Title, and the lesson's clock on the right.
    const render::Image title = title_font.raster(W, title_h, look.page, [&](Canvas& cv) {
      const float pad = title_font.font_size() * 0.5f;
      const std::string t = fmt("t = %.3g s", lesson.simulated_time());
      const float tw = cv.text_size(t).x;
      cv.text({pad, (title_h - cv.line_height()) * 0.5f}, look.text,
              fit(cv, o.title, W - 3 * pad - tw));
      cv.text({W - pad - tw, (title_h - cv.line_height()) * 0.5f}, look.muted, t);
    });
    blit(frame, title, 0, 0);

    // The 3-D views, side by side, each with its label when there are several.
    const size_t n = snaps.size();
    const int each_w = (view_w / static_cast<int>(n)) & ~1;
    const int lab = n > 1 ? label_h : 0;
    for (size_t k = 0; k < n; ++k) {
      const render::Image v =
          view(n, k, each_w, (mid_h - lab) & ~1).render(snaps[k].snapshot, snaps[k].scene);
      blit(frame, v, static_cast<int>(k) * each_w, title_h + lab);
      if (n > 1) {
        const std::string s = k < story.view_labels.size() ? story.view_labels[k] : "";
        const render::Image l = small_font.raster(each_w, lab, look.page, [&](Canvas& cv) {
          const std::string t =
              fit(cv, s + fmt(", ε1 = %.2f %%", 100 * snaps[k].snapshot.test.axial_strain),
                  each_w - 8.0f);
          cv.text({(each_w - cv.text_size(t).x) * 0.5f, (lab - cv.line_height()) * 0.5f},
                  look.series(static_cast<int>(k)), t);
        });
        blit(frame, l, static_cast<int>(k) * each_w, title_h);
      }
    }

    // The lesson's plot, and under it its checks.
    const int pw = W - view_w, ch = mid_h - plot_h;
    blit(frame, draw_lesson_plot(body_font, plot, state, pw, plot_h, true), view_w, title_h);
    // The checks: every name known so far, the values once the story reaches it. A lesson
    // whose checks come at its end (triaxial-rolling) shows its second plot here until then.
    const std::vector<LessonPlot> extra =
        checks.empty() ? lesson.extra_plots() : std::vector<LessonPlot>{};
    if (!extra.empty())
      blit(frame, draw_lesson_plot(small_font, extra.front(), state, pw, ch, false), view_w,
           title_h + plot_h);
    else
      blit(frame, draw_checks(lesson, checks, pw, ch), view_w, title_h + plot_h);
    blit(frame, draw_caption(caption), 0, H - caption_h);
    return frame;
  }

  render::Image draw_checks(const Lesson& lesson, const std::vector<LessonCheck>& checks, int pw,
                            int ch) {
    return small_font.raster(pw, ch, look.page, [&](Canvas& cv) {
      const float lh = cv.line_height() * 1.05f, pad = small_font.font_size() * 0.6f;
      float y = 2;
      cv.text({pad, y}, look.text, "Checks against the closed form");
      y += lh * 1.15f;
      const float tag = cv.text_size("FAIL ").x;
      if (checks.empty())  // triaxial-rolling: from the two runs' macro parameters
        cv.text({pad, y}, look.muted,
                fit(cv, "measured when the lesson has finished", pw - 2 * pad));
      for (const LessonCheck& c : checks) {
        if (y + 2 * lh > ch) break;
        const bool got = story.reached(c.name, phase);
        // A check's verdict is final once the lesson has finished; before, one that does
        // not pass yet is still being measured (a loop not yet closed).
        if (got && (c.pass() || lesson.finished()))
          cv.text({pad, y}, c.pass() ? look.ok : look.fail, c.pass() ? "ok" : "FAIL");
        cv.text({pad + tag, y}, got ? look.text : look.muted, fit(cv, c.name, pw - 2 * pad - tag));
        y += lh;
        std::string v = "…";
        if (got) {
          v = std::string(c.pass() || lesson.finished() ? "measured " : "measuring: ") +
              fmt("%.5g", c.measured) + ", expected " +
              (c.relation == LessonCheck::Relation::AtLeast ? ">= " : "") +
              fmt("%.5g", c.expected) + (c.unit.empty() ? "" : " " + c.unit);
        }
        cv.text({pad + tag, y}, look.muted, fit(cv, v, pw - 2 * pad - tag));
        y += lh;
      }
    });
  }

  // The caption of the phase: at most three lines (the smaller font if it needs more).
  render::Image draw_caption(const std::string& caption) {
    const int W = o.width;
    auto draw = [&](plots::FigureContext& f) {
      bool fits = true;
      render::Image img = f.raster(W, caption_h, look.plot.frame_bg, [&](Canvas& cv) {
        const float pad = body_font.font_size() * 0.8f;
        cv.line({0, 0.5f}, {float(W), 0.5f}, look.plot.axis, 1.0f);
        std::vector<std::string> lines = wrap(cv, caption, W - 2 * pad);
        fits = lines.size() <= 3;
        if (lines.size() > 3) {
          lines.resize(3);
          lines[2] = fit(cv, lines[2] + " …", W - 2 * pad);
        }
        const float lh = cv.line_height() * 1.12f;
        float y = (caption_h - lh * lines.size()) * 0.5f;
        for (const std::string& l : lines) cv.text({pad, y}, look.text, l), y += lh;
      });
      return std::make_pair(std::move(img), fits);
    };
    auto [cap, fits] = draw(body_font);
    return fits ? cap : draw(small_font).first;
  }

  // A lesson plot: the engine's lines, the closed form dashed over them, a marker at the tip
  // of each measured line (where the lesson is now) and, with `notes`, the story's note there.
  render::Image draw_lesson_plot(plots::FigureContext& font, const LessonPlot& plot,
                                 const StoryState& state, int pw, int ph, bool notes) {
    return font.raster(pw, ph, look.page, [&](Canvas& base) {
      TipCanvas cv(base);
      const float pad = font.font_size() * 0.4f;
      plots::PlotOptions po;
      po.title = plot.title;  // draw_plot wraps it to the panel
      po.x_label = plot.x_label;
      po.y_label = plot.y_label;
      po.x_include_zero = po.y_include_zero = false;
      std::vector<plots::PlotSeries> series;
      std::vector<std::string> measured;
      for (const LessonLine& l : plot.lines) {
        plots::PlotSeries s;
        s.label = l.label;
        s.xs = l.x;
        s.ys = l.y;
        if (l.analytic) {
          s.style = plots::SeriesStyle::DashedLine;
          s.color = look.closed_form;
          s.thickness = 1.8f;
        } else {
          s.color = look.series(static_cast<int>(measured.size()));
          s.thickness = 2.4f;
          measured.push_back(l.label);
        }
        series.push_back(s);
      }
      std::stable_partition(series.begin(), series.end(), [](const plots::PlotSeries& s) {
        return s.style != plots::SeriesStyle::DashedLine;
      });
      plots::draw_plot(cv, {pad, pad, pw - pad, ph - pad}, po, series, nullptr, look.plot);
      const float r = std::max(4.0f, font.font_size() * 0.32f);
      for (size_t k = 0; k < measured.size(); ++k) {
        const auto tip = cv.tips.find(measured[k]);
        if (tip == cv.tips.end()) continue;
        cv.circle(tip->second, r + 2, look.ink, 20, 2.0f);
        cv.marker(tip->second, plots::MarkerShape::Circle, r, look.series(static_cast<int>(k)));
        const std::string note = notes && story.line_note ? story.line_note(state, k) : "";
        if (!note.empty()) {
          // Above the line's highest point (the triaxial's peak, where phi is read), inside
          // the panel.
          const Pt top = cv.tops[measured[k]], ts = cv.text_size(note);
          const float x = std::clamp(top.x - 0.5f * ts.x, pad, pw - pad - ts.x);
          cv.text({x, top.y - ts.y - r}, look.series(static_cast<int>(k)), note);
        }
      }
    });
  }
};

LessonMovie::LessonMovie(const Lesson& lesson, LessonMovieOptions options)
    : impl_(std::make_unique<Impl>(lesson, std::move(options))) {}

LessonMovie::~LessonMovie() = default;

void LessonMovie::add(const Lesson& lesson) {
  impl_->last = impl_->compose(lesson);
  impl_->movie->add_frame(impl_->last);
}

void LessonMovie::finish(const Lesson& lesson) {
  add(lesson);
  const int hold = static_cast<int>(std::lround(impl_->o.hold_s * impl_->o.fps));
  for (int k = 0; k < hold; ++k) impl_->movie->add_frame(impl_->last);
  if (!impl_->o.still_png.empty()) render::write_png(impl_->o.still_png, impl_->last);
  impl_->movie->finish();
}

size_t LessonMovie::frames() const {
  return impl_->movie->frames();
}

std::vector<std::string> LessonMovie::captions_shown() const {
  return impl_->shown;
}

}  // namespace triax
