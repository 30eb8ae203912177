// The look of a picture: `dark` (the studio's, and every figure and movie before themes)
// or `light` (papers and slides: dark ink on a white page). One table of colours that the
// 3-D view (clear colour, wall box, overlay text, colour bars) and the 2-D figures
// (app/plots: page, plot frame, text, axes, grid, series) both read, so a movie's view
// and its plots change together. Header only, no dependency beyond render/color.hpp.
#pragma once
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include "render/color.hpp"

namespace triax::render {

// A colour given in 8-bit channels (as the figures' colours are written), exactly
// representable: to_byte(rgb8(v).r) == v.
constexpr Color rgb8(int r, int g, int b, int a = 255) {
  return Color{r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f};
}

struct Theme {
  std::string_view name;
  // 2-D figures and the composed frames.
  Color background;  // the page (figures) and the frame around composed panels
  Color panel;       // inside a plot's frame
  Color text;
  Color muted_text;  // secondary notes (a calibration figure's footer)
  Color axis;        // frame, ticks
  Color grid;
  Color legend_bg;
  Color cursor;  // a movie's vertical line at the frame's strain
  Color ink;     // neutral strokes: the moving marker's ring, the Mohr envelope, rose rings
  std::array<Color, 8> series;      // one colour per run / series, distinct on `background`
  Color lab, paper, reference_key;  // the Labenne lab's points, paper Table 3, shape keys
  // 3-D view.
  Color clear;                         // the GL clear colour behind the spheres
  Color wall_face, wall_edge;          // the translucent wall box
  Color overlay_text, overlay_shadow;  // HUD, colour-bar titles and labels
  Color bar_panel;                     // behind a colour bar and its labels (alpha 0: none)
  Color bar_frame;                     // outline of the colour bar (alpha 0: none)
  // The part of the force-chain map (inferno) used: its near-black start vanishes on a
  // dark page, its pale-yellow end on a light one.
  float chain_map_from, chain_map_to;
  // Spheres drawn in one quiet colour under the force chains (the run movie's look).
  Color muted_sphere = Color{0.50f, 0.53f, 0.58f, 1.0f};
};

// Exactly the colours of the studio and of every picture made before themes existed.
inline constexpr Theme kDarkTheme{
    "dark",
    rgb8(23, 26, 31),
    rgb8(20, 22, 28),
    rgb8(255, 255, 255),
    rgb8(200, 200, 200),
    rgb8(200, 200, 200, 200),
    rgb8(255, 255, 255, 28),
    rgb8(10, 10, 14, 190),
    rgb8(255, 255, 255, 160),
    rgb8(255, 255, 255),
    {rgb8(86, 180, 233), rgb8(230, 159, 0), rgb8(0, 158, 115), rgb8(240, 228, 66),
     rgb8(204, 121, 167), rgb8(213, 94, 0), rgb8(160, 160, 255), rgb8(180, 220, 120)},
    rgb8(240, 150, 40),
    rgb8(0, 200, 130),
    rgb8(190, 190, 190),
    Color{0.10f, 0.11f, 0.13f, 1.0f},
    Color{0.55f, 0.65f, 0.80f, 0.10f},
    Color{0.75f, 0.82f, 0.92f, 1.0f},
    Color{0.93f, 0.95f, 0.97f, 1.0f},
    Color{0, 0, 0, 0.85f},
    Color{0, 0, 0, 0},
    Color{0, 0, 0, 0},
    0.3f,
    1.0f};

// Dark ink on white: the Okabe-Ito hues, darkened where they would fade on white.
inline constexpr Theme kLightTheme{
    "light",
    rgb8(250, 250, 250),
    rgb8(255, 255, 255),
    rgb8(20, 22, 26),
    rgb8(80, 80, 80),
    rgb8(60, 60, 60, 230),
    rgb8(0, 0, 0, 30),
    rgb8(255, 255, 255, 215),
    rgb8(0, 0, 0, 150),
    rgb8(20, 22, 26),
    {rgb8(0, 114, 178), rgb8(213, 94, 0), rgb8(0, 140, 100), rgb8(170, 60, 130), rgb8(200, 130, 0),
     rgb8(60, 150, 210), rgb8(90, 90, 200), rgb8(100, 140, 40)},
    rgb8(220, 110, 0),
    rgb8(0, 150, 100),
    rgb8(110, 110, 110),
    Color{0.97f, 0.97f, 0.975f, 1.0f},
    Color{0.40f, 0.48f, 0.62f, 0.08f},
    Color{0.30f, 0.36f, 0.46f, 1.0f},
    Color{0.08f, 0.09f, 0.11f, 1.0f},
    Color{1, 1, 1, 0.75f},
    Color{1, 1, 1, 0.80f},
    Color{0.25f, 0.25f, 0.28f, 1.0f},
    0.0f,
    0.85f,
    Color{0.80f, 0.82f, 0.85f, 1.0f}};

inline constexpr std::array<const Theme*, 2> kThemes{&kDarkTheme, &kLightTheme};

// "light, dark": what an error message lists as allowed.
inline std::string theme_names() {
  return "light, dark";
}

// The theme called `name`, or nullptr.
inline const Theme* find_theme(std::string_view name) {
  for (const Theme* t : kThemes)
    if (t->name == name) return t;
  return nullptr;
}

// The theme called `name`; throws std::invalid_argument naming the value and the allowed
// ones (a CLI turns it into exit 2).
inline const Theme& theme_by_name(std::string_view name) {
  if (const Theme* t = find_theme(name)) return *t;
  throw std::invalid_argument("unknown theme '" + std::string(name) +
                              "' (allowed: " + theme_names() + ")");
}

}  // namespace triax::render
