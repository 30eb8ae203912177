// The abstract, back-end-independent picture of one snapshot: sphere instances, force-chain
// segments, the wall box, colour bars, a legend and HUD text. Built without any GL, so
// the colour and selection logic is testable anywhere; every back end draws a Scene.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "engine/snapshot.hpp"
#include "render/color.hpp"
#include "render/color_mode.hpp"
#include "render/colormap.hpp"
#include "render/theme.hpp"

namespace triax::render {

using Vec3f = Eigen::Vector3f;

enum class View { Spheres, Forces, Both };
std::string_view to_string(View v);
std::optional<View> parse_view(std::string_view s);  // "spheres", "forces", "both"

enum class WallStyle { None, Wire, Translucent };
enum class ChainColoring { Force, State };  // by |Fn|, or sliding / rolling-plastic / elastic

// Cut-away: spheres whose centre lies on the positive side (normal . c > offset) are left
// out, so the inside of the sample shows. Whole spheres go, which keeps the cut readable.
struct ClipPlane {
  bool enabled = false;
  Vec3f normal = Vec3f(0, 0, 1);
  float offset = 0;
};

struct SceneOptions {
  View view = View::Spheres;
  ColorMode color = ColorMode::Radius;
  // Fixed colour-bar range in the mode's unit; automatic (data min..max) when unset.
  std::optional<double> color_min, color_max;
  // Spheres are shrunk in the "both" view so the chains between centres show.
  float both_sphere_scale = 0.45f;
  // Every sphere in this one colour, no sphere colour bar (the force chains carry the
  // colour: the run movie's look, theme.muted_sphere); unset: coloured by `color`.
  std::optional<Color> sphere_tint;
  // Force chains: only contacts with fn >= chain_threshold * mean fn (and fn > 0) are drawn.
  double chain_threshold = 1.0;
  // Force at which a chain is chain_width wide; 0 = the largest fn in the snapshot.
  double chain_force_ref = 0;
  // Width (units of the mean radius) at chain_force_ref; width is proportional to fn,
  // never below chain_min_width.
  float chain_width = 0.6f;
  float chain_min_width = 0.04f;
  ChainColoring chain_coloring = ChainColoring::Force;
  WallStyle walls = WallStyle::Translucent;
  ClipPlane clip;
  bool hud = true;
  bool color_bar = true;
  std::vector<std::string> extra_hud;  // appended under the standard lines
  // Clear colour, wall box, overlay text and colour bars; a static table (render/theme.hpp).
  const Theme* theme = &kDarkTheme;
};

struct SphereInstance {
  Vec3f centre;
  float radius = 0;
  Color color;
  uint32_t id = 0;  // snapshot id
};

struct Segment {
  Vec3f a, b;
  float width = 0;  // world units (m)
  Color color;
};

struct WallBox {
  bool visible = false;
  WallStyle style = WallStyle::None;
  Vec3f min = Vec3f::Zero(), max = Vec3f::Zero();
  Color face = kDarkTheme.wall_face;
  Color edge = kDarkTheme.wall_edge;
};

struct LegendEntry {
  Color color;
  std::string label;
};

struct Scene {
  std::vector<SphereInstance> spheres;
  std::vector<Segment> segments;
  WallBox box;
  std::vector<ColorScale> color_bars;  // drawn right to left
  std::vector<LegendEntry> legend;
  std::vector<std::string> hud;
  Color background = kDarkTheme.clear;
  const Theme* theme = &kDarkTheme;                              // the overlay's colours
  Vec3f bounds_min = Vec3f::Zero(), bounds_max = Vec3f::Zero();  // all drawn geometry

  float bounding_radius() const { return 0.5f * (bounds_max - bounds_min).norm(); }
  Vec3f bounds_centre() const { return 0.5f * (bounds_min + bounds_max); }
};

// Chain colours in the State colouring (also the legend's).
inline constexpr Color kSlidingColor{0.95f, 0.25f, 0.20f, 1.0f};
inline constexpr Color kRollingPlasticColor{1.00f, 0.72f, 0.10f, 1.0f};
inline constexpr Color kElasticColor{0.62f, 0.68f, 0.75f, 1.0f};

// The scale of the sphere colours for this snapshot and options (auto or fixed range).
ColorScale sphere_color_scale(ColorMode mode, const std::vector<double>& values,
                              const SceneOptions& opt);

// `reference` is the snapshot displacement and rotation are measured from (may be null).
Scene build_scene(const Snapshot& s, const Snapshot* reference, const SceneOptions& opt);

// The wall box of a snapshot (the walls' planes), or the spheres' bounds when the walls are
// unset (all at zero).
void snapshot_box(const Snapshot& s, Vec3f& min, Vec3f& max);

// HUD lines: step and stage, strains (%) and stresses (kPa).
std::vector<std::string> hud_lines(const Snapshot& s);

}  // namespace triax::render
