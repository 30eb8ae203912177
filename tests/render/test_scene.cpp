// Scene logic without GL: colour modes, chain selection, cut-away, the null back end.
#include <gtest/gtest.h>

#include <cmath>

#include "render/backend_null.hpp"
#include "render/color_mode.hpp"
#include "render/colormap.hpp"
#include "render/overlay.hpp"
#include "render/scene.hpp"

using namespace triax;
using namespace triax::render;

namespace {

Snapshot four_spheres() {
  Snapshot s;
  s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  s.radii = {0.1, 0.2, 0.3, 0.4};
  s.orientations.assign(4, Quat::Identity());
  s.velocities.assign(4, Vec3::Zero());
  for (int k = 0; k < 6; ++k) {
    s.walls[k].axis = k / 2;
    s.walls[k].side = k % 2;
    s.walls[k].position = k % 2 ? 2.0 : -1.0;
  }
  return s;
}

SnapshotContact contact(uint32_t a, uint32_t b, double fn, double rolling = 0,
                        bool sliding = false) {
  SnapshotContact c;
  c.a = a;
  c.b = b;
  c.fn = fn;
  c.rolling_ratio = rolling;
  c.sliding = sliding;
  return c;
}

bool near(const Color& a, const Color& b, float tol = 1e-5f) {
  return std::abs(a.r - b.r) < tol && std::abs(a.g - b.g) < tol && std::abs(a.b - b.b) < tol;
}

}  // namespace

TEST(ColorMap, EndsAndClamping) {
  const Color lo = sample_colormap(ColorMapKind::Viridis, 0.0);
  const Color hi = sample_colormap(ColorMapKind::Viridis, 1.0);
  EXPECT_TRUE(near(lo, Color{0.267f, 0.005f, 0.329f}));
  EXPECT_TRUE(near(hi, Color{0.993f, 0.906f, 0.144f}));
  EXPECT_TRUE(near(sample_colormap(ColorMapKind::Viridis, -3), lo));
  EXPECT_TRUE(near(sample_colormap(ColorMapKind::Viridis, 7), hi));
  ColorScale sc;
  sc.min = 10;
  sc.max = 20;
  EXPECT_DOUBLE_EQ(sc.normalized(15), 0.5);
  EXPECT_DOUBLE_EQ(sc.normalized(25), 1.0);
  sc.max = 10;  // empty range: middle of the map, not a division by zero
  EXPECT_DOUBLE_EQ(sc.normalized(10), 0.5);
}

TEST(ColorMode, ParseAndNames) {
  EXPECT_EQ(parse_color_mode("rolling"), ColorMode::Rolling);
  EXPECT_FALSE(parse_color_mode("speed").has_value());
  EXPECT_EQ(parse_view("both"), View::Both);
  EXPECT_FALSE(parse_view("all").has_value());
  for (const std::string& n : color_mode_names()) EXPECT_TRUE(parse_color_mode(n).has_value());
}

TEST(ColorMode, RadiusInMillimetres) {
  const Snapshot s = four_spheres();
  const std::vector<double> v = sphere_scalars(s, nullptr, ColorMode::Radius);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_DOUBLE_EQ(v[0], 100.0);
  EXPECT_DOUBLE_EQ(v[3], 400.0);
}

TEST(ColorMode, DisplacementSinceReference) {
  const Snapshot ref = four_spheres();
  Snapshot s = ref;
  s.positions[2] += Vec3(0.003, 0.004, 0);  // 5 mm
  const std::vector<double> v = sphere_scalars(s, &ref, ColorMode::Displacement);
  EXPECT_NEAR(v[2], 5.0, 1e-9);
  EXPECT_NEAR(v[0], 0.0, 1e-12);
  // No reference, or one with another count: zeros rather than garbage.
  for (double x : sphere_scalars(s, nullptr, ColorMode::Displacement)) EXPECT_EQ(x, 0.0);
  Snapshot other = ref;
  other.positions.pop_back();
  for (double x : sphere_scalars(s, &other, ColorMode::Displacement)) EXPECT_EQ(x, 0.0);
}

TEST(ColorMode, RotationAngleOfRelativeQuaternion) {
  const Snapshot ref = four_spheres();
  Snapshot s = ref;
  s.orientations[1] = Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  s.orientations[3] = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized()));
  const std::vector<double> v = sphere_scalars(s, &ref, ColorMode::Rotation);
  EXPECT_NEAR(v[1], 90.0, 1e-9);
  EXPECT_NEAR(v[3], 0.3 * 180 / M_PI, 1e-9);
  EXPECT_NEAR(v[0], 0.0, 1e-12);
  // q and -q are the same rotation; a reference that is itself rotated counts from there.
  const Quat q(Eigen::AngleAxisd(0.7, Vec3::UnitY()));
  EXPECT_NEAR(rotation_angle(q, Quat(-q.coeffs())), 0.0, 1e-9);
  const Quat q2 = q * Quat(Eigen::AngleAxisd(0.2, Vec3::UnitX()));
  EXPECT_NEAR(rotation_angle(q, q2), 0.2, 1e-9);
}

TEST(ColorMode, RollingMobilisationAveragedOverContacts) {
  Snapshot s = four_spheres();
  s.contacts = {contact(0, 1, 10, 1.0), contact(0, 2, 10, 0.0), contact(1, 2, 10, 0.5)};
  const std::vector<double> v = sphere_scalars(s, nullptr, ColorMode::Rolling);
  EXPECT_NEAR(v[0], 0.5, 1e-12);   // (1 + 0) / 2
  EXPECT_NEAR(v[1], 0.75, 1e-12);  // (1 + 0.5) / 2
  EXPECT_NEAR(v[2], 0.25, 1e-12);  // (0 + 0.5) / 2
  EXPECT_NEAR(v[3], 0.0, 1e-12);   // no contacts
}

TEST(Scene, SphereColoursFollowTheScale) {
  Snapshot s = four_spheres();
  SceneOptions o;
  const Scene sc = build_scene(s, nullptr, o);
  ASSERT_EQ(sc.spheres.size(), 4u);
  ASSERT_EQ(sc.color_bars.size(), 1u);
  EXPECT_DOUBLE_EQ(sc.color_bars[0].min, 100.0);
  EXPECT_DOUBLE_EQ(sc.color_bars[0].max, 400.0);
  EXPECT_TRUE(near(sc.spheres[0].color, sample_colormap(ColorMapKind::Viridis, 0)));
  EXPECT_TRUE(near(sc.spheres[3].color, sample_colormap(ColorMapKind::Viridis, 1)));
  EXPECT_TRUE(near(sc.spheres[1].color, sample_colormap(ColorMapKind::Viridis, 1.0 / 3)));
  // A fixed range overrides the data range.
  o.color_min = 0;
  o.color_max = 800;
  const Scene fixed = build_scene(s, nullptr, o);
  EXPECT_TRUE(near(fixed.spheres[3].color, sample_colormap(ColorMapKind::Viridis, 0.5)));
}

TEST(Scene, DisplacementModeColoursTheMovedSphere) {
  const Snapshot ref = four_spheres();
  Snapshot s = ref;
  s.positions[1] += Vec3(0, 0.01, 0);
  SceneOptions o;
  o.color = ColorMode::Displacement;
  const Scene sc = build_scene(s, &ref, o);
  EXPECT_TRUE(near(sc.spheres[1].color, sample_colormap(ColorMapKind::Plasma, 1)));
  EXPECT_TRUE(near(sc.spheres[0].color, sample_colormap(ColorMapKind::Plasma, 0)));
  EXPECT_DOUBLE_EQ(sc.color_bars[0].min, 0.0);
  EXPECT_NEAR(sc.color_bars[0].max, 10.0, 1e-6);
}

TEST(Scene, RollingModeHasAFixedUnitRange) {
  Snapshot s = four_spheres();
  s.contacts = {contact(0, 1, 10, 0.2)};
  SceneOptions o;
  o.color = ColorMode::Rolling;
  const Scene sc = build_scene(s, nullptr, o);
  EXPECT_DOUBLE_EQ(sc.color_bars[0].min, 0.0);
  EXPECT_DOUBLE_EQ(sc.color_bars[0].max, 1.0);
  EXPECT_TRUE(near(sc.spheres[0].color, sample_colormap(ColorMapKind::CoolWarm, 0.2)));
}

TEST(Scene, ChainsAboveAFractionOfTheMeanForce) {
  Snapshot s = four_spheres();
  s.contacts = {contact(0, 1, 1), contact(0, 2, 2), contact(0, 3, 3), contact(1, 2, 10)};
  SceneOptions o;
  o.view = View::Forces;
  o.chain_threshold = 1.0;  // mean 4: only the 10 N contact
  Scene sc = build_scene(s, nullptr, o);
  ASSERT_EQ(sc.segments.size(), 1u);
  EXPECT_TRUE(sc.spheres.empty());
  EXPECT_TRUE(sc.segments[0].a.isApprox(Vec3f(1, 0, 0)));
  o.chain_threshold = 0.5;  // >= 2 N
  sc = build_scene(s, nullptr, o);
  EXPECT_EQ(sc.segments.size(), 3u);
  // Width proportional to fn: 10 N is the reference (largest), 2 N a fifth of it.
  float w2 = 0, w10 = 0;
  for (const Segment& g : sc.segments) {
    if (g.a.isApprox(Vec3f(0, 0, 0)) && g.b.isApprox(Vec3f(0, 1, 0))) w2 = g.width;
    if (g.a.isApprox(Vec3f(1, 0, 0))) w10 = g.width;
  }
  const float mean_r = 0.25f;
  EXPECT_NEAR(w10, o.chain_width * mean_r, 1e-6);
  EXPECT_NEAR(w2, o.chain_width * mean_r / 5, 1e-6);
  // Colour by force: the strongest chain gets the top of the scale.
  ASSERT_EQ(sc.color_bars.size(), 1u);
  EXPECT_DOUBLE_EQ(sc.color_bars[0].max, 10.0);
  EXPECT_EQ(sc.color_bars[0].title, "|Fn| (N)");
}

TEST(Scene, ChainStateColouring) {
  Snapshot s = four_spheres();
  s.contacts = {contact(0, 1, 5, 0.2, true), contact(0, 2, 5, 1.0), contact(0, 3, 5, 0.3)};
  SceneOptions o;
  o.view = View::Forces;
  o.chain_threshold = 0;
  o.chain_coloring = ChainColoring::State;
  const Scene sc = build_scene(s, nullptr, o);
  ASSERT_EQ(sc.segments.size(), 3u);
  EXPECT_TRUE(near(sc.segments[0].color, kSlidingColor));
  EXPECT_TRUE(near(sc.segments[1].color, kRollingPlasticColor));
  EXPECT_TRUE(near(sc.segments[2].color, kElasticColor));
  EXPECT_EQ(sc.legend.size(), 3u);
  EXPECT_TRUE(sc.color_bars.empty());
}

TEST(Scene, BothViewShrinksSpheresAndShowsTwoBars) {
  Snapshot s = four_spheres();
  s.contacts = {contact(0, 1, 5)};
  SceneOptions o;
  o.view = View::Both;
  o.chain_threshold = 0;
  const Scene sc = build_scene(s, nullptr, o);
  EXPECT_EQ(sc.spheres.size(), 4u);
  EXPECT_EQ(sc.segments.size(), 1u);
  EXPECT_FLOAT_EQ(sc.spheres[3].radius, 0.4f * o.both_sphere_scale);
  EXPECT_EQ(sc.color_bars.size(), 2u);
}

TEST(Scene, ClipPlaneCutsAwayWholeSpheresAndTheirChains) {
  Snapshot s = four_spheres();
  s.contacts = {contact(0, 1, 5), contact(0, 2, 5)};
  SceneOptions o;
  o.view = View::Both;
  o.chain_threshold = 0;
  o.clip.enabled = true;
  o.clip.normal = Vec3f(1, 0, 0);
  o.clip.offset = 0.5f;  // removes the sphere at x = 1
  const Scene sc = build_scene(s, nullptr, o);
  EXPECT_EQ(sc.spheres.size(), 3u);
  for (const SphereInstance& sp : sc.spheres) EXPECT_NE(sp.id, 1u);
  ASSERT_EQ(sc.segments.size(), 1u);
  EXPECT_TRUE(sc.segments[0].b.isApprox(Vec3f(0, 1, 0)));
}

TEST(Scene, WallBoxFromWallsOrBounds) {
  Snapshot s = four_spheres();
  Scene sc = build_scene(s, nullptr, SceneOptions{});
  EXPECT_TRUE(sc.box.visible);
  EXPECT_TRUE(sc.box.min.isApprox(Vec3f(-1, -1, -1)));
  EXPECT_TRUE(sc.box.max.isApprox(Vec3f(2, 2, 2)));
  s.walls = {};  // unset walls: the spheres' bounds
  sc = build_scene(s, nullptr, SceneOptions{});
  EXPECT_TRUE(sc.box.min.isApprox(Vec3f(-0.4f, -0.4f, -0.3f)));
  EXPECT_TRUE(sc.box.max.isApprox(Vec3f(1.2f, 1.3f, 1.4f)));
}

TEST(Scene, HudShowsStepStrainAndStresses) {
  Snapshot s = four_spheres();
  s.step = 4242;
  s.test.stage = "shear";
  s.test.axial_strain = 0.0123;
  s.test.deviator = 250e3;
  s.test.sigma3 = 100e3;
  const std::vector<std::string> h = hud_lines(s);
  ASSERT_GE(h.size(), 3u);
  EXPECT_NE(h[0].find("step 4242"), std::string::npos);
  EXPECT_NE(h[0].find("shear"), std::string::npos);
  EXPECT_NE(h[1].find("1.230 %"), std::string::npos);
  EXPECT_NE(h[2].find("q = 250.0 kPa"), std::string::npos);
  EXPECT_NE(h[2].find("sigma3 = 100.0 kPa"), std::string::npos);
  SceneOptions o;
  o.hud = false;
  EXPECT_TRUE(build_scene(s, nullptr, o).hud.empty());
}

TEST(NullBackend, RecordsWhatWouldBeDrawn) {
  Snapshot s = four_spheres();
  s.contacts = {contact(0, 1, 5), contact(2, 3, 1)};
  SceneOptions o;
  o.view = View::Both;
  o.chain_threshold = 1.0;  // mean 3: one chain
  NullBackend b(640, 360);
  b.draw(build_scene(s, nullptr, o), OrbitCamera{});
  const FrameStats& st = b.last_stats();
  EXPECT_EQ(st.spheres, 4u);
  EXPECT_EQ(st.segments, 1u);
  EXPECT_EQ(st.box_edges, 12u);
  EXPECT_EQ(st.box_faces, 6u);
  EXPECT_EQ(st.color_bars, 2u);
  EXPECT_EQ(st.hud_lines, 4u);
  EXPECT_GT(st.overlay_triangles, 100u);
  EXPECT_EQ(b.frames_drawn(), 1u);
  o.walls = WallStyle::Wire;
  o.hud = false;
  o.color_bar = false;
  b.draw(build_scene(s, nullptr, o), OrbitCamera{});
  EXPECT_EQ(b.last_stats().box_faces, 0u);
  EXPECT_EQ(b.last_stats().box_edges, 12u);
  EXPECT_EQ(b.last_stats().overlay_triangles, 0u);
  const Image img = b.read_pixels();
  EXPECT_EQ(img.pixel(10, 10)[0], to_byte(o.theme->clear.r));
}

TEST(Overlay, TextStaysInsideTheFrame) {
  Scene sc;
  sc.hud = {"step 1", "a much longer line of text"};
  ColorScale bar;
  bar.title = "radius (mm)";
  sc.color_bars = {bar};
  const std::vector<OverlayVertex> v = build_overlay(sc, 1280, 720);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.size() % 3, 0u);
  for (const OverlayVertex& p : v) {
    EXPECT_GE(p.x, 0);
    EXPECT_LE(p.x, 1280);
    EXPECT_GE(p.y, 0);
    EXPECT_LE(p.y, 720);
  }
  EXPECT_GT(text_width("abc", 2), text_width("abc", 1));
}

// Wide labels (five significant characters and a sign) and a long title: the bar shrinks
// or moves in, nothing is cut at the right edge, at a movie's size and a small view's.
TEST(Overlay, ColorBarLabelsStayInsideTheFrame) {
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{704, 720}, std::pair{160, 120}}) {
    Scene sc;
    ColorScale wide;
    wide.title = "pile height above the floor (mm)";
    wide.min = -0.0123;
    wide.max = 12345.6;
    ColorScale plain;
    plain.title = "radius (mm)";
    sc.color_bars = {wide, plain};
    const std::vector<OverlayVertex> v = build_overlay(sc, w, h);
    ASSERT_FALSE(v.empty());
    float xmax = 0, ymax = 0;
    for (const OverlayVertex& p : v) {
      EXPECT_GE(p.x, 0) << w << "x" << h;
      EXPECT_GE(p.y, 0) << w << "x" << h;
      xmax = std::max(xmax, p.x);
      ymax = std::max(ymax, p.y);
    }
    EXPECT_LE(xmax, w) << w << "x" << h;
    EXPECT_LE(ymax, h) << w << "x" << h;
    const auto layout = color_bar_layout(sc, w, h);
    ASSERT_EQ(layout.size(), 2u);
    for (const ColorBarLayout& b : layout) {
      EXPECT_GE(b.block_x0, 0);
      EXPECT_LE(b.block_x1, w);
      EXPECT_LT(b.bar_x0, b.bar_x1);
      EXPECT_LT(b.bar_y0, b.bar_y1);
    }
    EXPECT_LE(layout[0].block_y1, layout[1].block_y0);  // stacked, not overlapping
  }
}

// The overlay's text takes the scene's theme: light ink for dark, dark ink for light.
TEST(Overlay, TextTakesTheTheme) {
  for (const Theme* t : {&kDarkTheme, &kLightTheme}) {
    Snapshot s = four_spheres();
    SceneOptions o;
    o.theme = t;
    const Scene sc = build_scene(s, nullptr, o);
    EXPECT_EQ(sc.background, t->clear);
    EXPECT_EQ(sc.box.edge, t->wall_edge);
    const std::vector<OverlayVertex> v = build_overlay(sc, 640, 360);
    size_t ink = 0;
    for (const OverlayVertex& p : v) ink += p.color == t->overlay_text;
    EXPECT_GT(ink, 100u) << t->name;
  }
}
