// The themes: the dark one is the look every picture had before themes (the constants it
// replaced), the light one is light, and a bad name is refused naming it.
#include <gtest/gtest.h>

#include "render/scene.hpp"
#include "render/theme.hpp"

using namespace triax::render;

namespace {
float luminance(const Color& c) {
  return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}
}  // namespace

TEST(Theme, DarkIsTodaysLook) {
  const Theme& d = theme_by_name("dark");
  EXPECT_EQ(&d, &kDarkTheme);
  // The constants the dark theme replaced (scene.hpp's background and wall box).
  EXPECT_EQ(d.clear, (Color{0.10f, 0.11f, 0.13f, 1.0f}));
  EXPECT_EQ(d.wall_face, (Color{0.55f, 0.65f, 0.80f, 0.10f}));
  EXPECT_EQ(d.wall_edge, (Color{0.75f, 0.82f, 0.92f, 1.0f}));
  EXPECT_EQ(d.overlay_text, (Color{0.93f, 0.95f, 0.97f, 1.0f}));
  const SceneOptions opt;  // the default look is the dark one
  EXPECT_EQ(opt.theme, &kDarkTheme);
  EXPECT_EQ(to_byte(d.background.r), 23);
  EXPECT_EQ(to_byte(d.background.g), 26);
  EXPECT_EQ(to_byte(d.background.b), 31);
  EXPECT_EQ(to_byte(d.series[0].r), 86);
  EXPECT_EQ(d.bar_panel.a, 0.0f);  // no panel behind the colour bars, as before
  EXPECT_FLOAT_EQ(d.chain_map_from, 0.3f);
}

TEST(Theme, LightIsLightWithDarkInk) {
  const Theme& l = theme_by_name("light");
  EXPECT_EQ(l.name, "light");
  EXPECT_GT(luminance(l.background), 0.9f);
  EXPECT_GT(luminance(l.panel), 0.9f);
  EXPECT_GT(luminance(l.clear), 0.9f);
  EXPECT_LT(luminance(l.text), 0.2f);
  EXPECT_LT(luminance(l.overlay_text), 0.2f);
  for (const Color& c : l.series) EXPECT_LT(luminance(c), 0.75f);  // visible on white
  EXPECT_LT(luminance(kDarkTheme.background), 0.15f);
}

TEST(Theme, UnknownNameIsRefusedNamingIt) {
  EXPECT_EQ(find_theme("sepia"), nullptr);
  try {
    (void)theme_by_name("sepia");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'sepia'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("light, dark"), std::string::npos) << msg;
  }
}
