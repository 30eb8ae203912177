// The plot layout and the figure themes, rasterised off-screen (app/plots/figure_raster):
// a long title wraps inside its plot's area (no title pixel beyond it), the dark theme is
// the studio's colours, the light theme's figure is light.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/plots/figure_raster.hpp"
#include "app/plots/figures.hpp"
#include "app/plots/plot.hpp"

using namespace triax;
using namespace triax::plots;

namespace {

constexpr Color kPage = rgba(23, 26, 31);

bool is_page(const render::Image& img, int x, int y) {
  const auto p = img.pixel(x, y);
  return p[0] == red_of(kPage) && p[1] == green_of(kPage) && p[2] == blue_of(kPage);
}

double mean_luminance(const render::Image& img) {
  double sum = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto p = img.pixel(x, y);
      sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    }
  return sum / (static_cast<double>(img.width) * img.height);
}

// A run of a rising-then-flat q and a dilating epsv, at sigma3 = 100 kPa.
SeriesData synthetic_run() {
  RunData r;
  r.label = "sigma3 = 100 kPa";
  r.sigma3 = 1e5;
  for (int i = 0; i <= 60; ++i) {
    CurvePoint p;
    p.eps1 = 0.002 * i;
    p.q = 3e5 * (1 - std::exp(-p.eps1 / 0.02));
    p.epsv = 0.002 * i - 0.6 * p.eps1 * p.eps1 / 0.12;
    p.sigma3 = 1e5;
    p.sigma1 = p.sigma3 + p.q;
    r.curve.push_back(p);
  }
  SeriesData s;
  s.runs.push_back(r);
  return s;
}

}  // namespace

// The studio's Lessons tab cut "... as the tilt r" at the panel edge: the title now wraps
// (and ends in an ellipsis past two lines) inside the plot's area.
TEST(PlotLayout, WrappedTitleStaysInsideItsArea) {
  FigureContext fig(16);
  const Rect area{150, 40, 330, 260};  // 180 px: far narrower than the title
  const std::string title =
      "the sliding block's speed against the board's tilt as the tilt rises past atan mu";
  const std::vector<double> xs{0, 10, 20, 30}, ys{0, 1, 4, 9};
  PlotSeries s;
  s.xs = xs;
  s.ys = ys;
  PlotOptions o;
  o.title = title;
  o.x_label = "tilt [deg]";
  o.y_label = "speed [m/s]";
  std::vector<std::string> lines;
  const render::Image img = fig.raster(480, 300, kPage, [&](Canvas& cv) {
    lines = fit_title(cv, title, area.width() - 4);
    for (const std::string& l : lines) EXPECT_LE(cv.text_size(l).x, area.width() - 4) << l;
    draw_plot(cv, area, o, std::span<const PlotSeries>(&s, 1));
  });
  EXPECT_EQ(lines.size(), 2u);  // wrapped, and the rest cut with an ellipsis
  EXPECT_NE(lines.back().find("…"), std::string::npos) << lines.back();
  int outside = 0, title_px = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const bool in = x >= area.x0 - 1 && x < area.x1 + 1 && y >= area.y0 - 1 && y < area.y1 + 1;
      if (!in && !is_page(img, x, y)) ++outside;
      if (in && y < area.y0 + 2 * fig.font_size() && !is_page(img, x, y)) ++title_px;
    }
  EXPECT_EQ(outside, 0) << "pixels drawn beyond the plot's area";
  EXPECT_GT(title_px, 200) << "no title drawn";
}

TEST(PlotLayout, TitlesThatFitStayOnOneLine) {
  FigureContext fig(16);
  (void)fig.raster(64, 64, kPage, [&](Canvas& cv) {
    const auto one = fit_title(cv, "q against eps1", 400);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0], "q against eps1");
    const auto two = fit_title(cv, "deviator stress q against axial strain",
                               cv.text_size("deviator stress q against").x + 1);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two[0], "deviator stress q against");
    EXPECT_EQ(two[1], "axial strain");
    EXPECT_TRUE(fit_title(cv, "", 100).empty());
    // A word wider than the width alone is cut, never overflows.
    const auto cut = fit_title(cv, "supercalifragilistic", 40);
    ASSERT_FALSE(cut.empty());
    EXPECT_LE(cv.text_size(cut[0]).x, 40);
  });
}

// The dark theme is the studio's: the plot colours and palette it had before themes.
TEST(FigureTheme, DarkIsTheStudios) {
  const PlotTheme studio;  // the defaults the studio draws with
  const PlotTheme dark = plot_theme(render::kDarkTheme);
  EXPECT_EQ(dark.text, studio.text);
  EXPECT_EQ(dark.frame_bg, studio.frame_bg);
  EXPECT_EQ(dark.grid, studio.grid);
  EXPECT_EQ(dark.axis, studio.axis);
  EXPECT_EQ(dark.legend_bg, studio.legend_bg);
  EXPECT_EQ(dark.cursor, studio.cursor);
  EXPECT_EQ(studio.frame_bg, rgba(20, 22, 28));
  EXPECT_EQ(packed(render::kDarkTheme.background), kWindowBackground);
  EXPECT_EQ(palette_color(0), rgba(86, 180, 233));
  EXPECT_EQ(palette_color(3, 200), rgba(240, 228, 66, 200));
  EXPECT_EQ(palette_color(9), palette_color(1));
  EXPECT_EQ(packed(render::kDarkTheme.lab), rgba(240, 150, 40));
}

// The curves figure on each theme's page: light is light, dark stays dark.
TEST(FigureTheme, LightCurvesFigureIsLight) {
  FigureContext fig(14);
  const SeriesData s = synthetic_run();
  const References refs;  // none: only the theme's page, frames, text and the curve
  Symbols sym;
  sym.greek = fig.has_greek();
  double lum[2] = {0, 0};
  int k = 0;
  for (const render::Theme* t : {&render::kLightTheme, &render::kDarkTheme}) {
    const render::Image img = fig.raster(640, 360, packed(t->background), [&](Canvas& cv) {
      draw_curves(cv, {8, 8, 632, 352}, s, refs, sym, {}, *t);
    });
    lum[k++] = mean_luminance(img);
  }
  EXPECT_GT(lum[0], 220) << "light theme";
  EXPECT_LT(lum[1], 50) << "dark theme";
}
