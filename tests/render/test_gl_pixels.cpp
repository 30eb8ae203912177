// Off-screen OSMesa rendering of a known snapshot: three spheres and one contact, looked at
// along -z. Checks colours at projected sphere centres, background, depth order, chain
// width against force, and that the FBO path gives the same picture.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include <glad/gl.h>

#include "render/backend_osmesa.hpp"
#include "render/offscreen_target.hpp"
#include "render/scene.hpp"

using namespace triax;
using namespace triax::render;

namespace {

constexpr int kW = 320, kH = 240;

// A (left, smallest), B (right, largest), C (small, nearer the camera, in front of B).
Snapshot known_snapshot(double fn) {
  Snapshot s;
  s.positions = {Vec3(-1.5, 0, 0), Vec3(1.5, 0, 0), Vec3(1.0, 0.1, 3.0)};
  s.radii = {0.4, 0.8, 0.5};
  s.orientations.assign(3, Quat::Identity());
  SnapshotContact c;
  c.a = 0;
  c.b = 1;
  c.fn = fn;
  s.contacts = {c};
  return s;
}

OrbitCamera front_camera() {
  OrbitCamera cam;
  cam.azimuth_deg = 0;
  cam.elevation_deg = 0;
  cam.distance = 10;
  cam.target = Vec3f::Zero();
  cam.fov_y_deg = 35;
  return cam;
}

SceneOptions plain(View view) {
  SceneOptions o;
  o.view = view;
  o.hud = false;
  o.color_bar = false;
  o.walls = WallStyle::None;
  o.chain_threshold = 0;
  o.chain_force_ref = 1000;  // fixed, so width compares across snapshots
  return o;
}

// Pixel (column, row from top) where a world point lands.
std::pair<int, int> to_pixel(const OrbitCamera& cam, const Scene& scene, const Vec3f& p) {
  const float reach = scene.bounding_radius() + (scene.bounds_centre() - cam.target).norm();
  const Mat4f m = cam.projection(static_cast<float>(kW) / kH, reach) * cam.view();
  const Eigen::Vector4f c = m * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
  const float x = c.x() / c.w(), y = c.y() / c.w();
  return {static_cast<int>((x * 0.5f + 0.5f) * kW), static_cast<int>((0.5f - 0.5f * y) * kH)};
}

void expect_color(const Image& img, std::pair<int, int> px, const Color& want, int tol,
                  const char* what) {
  const auto got = img.pixel(px.first, px.second);
  const uint8_t w[3] = {to_byte(want.r), to_byte(want.g), to_byte(want.b)};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(got[k], w[k], tol)
        << what << " channel " << k << " at (" << px.first << ", " << px.second << ")";
  }
}

bool is_background(const Image& img, int x, int y, const Color& bg) {
  const auto p = img.pixel(x, y);
  return std::abs(p[0] - to_byte(bg.r)) <= 2 && std::abs(p[1] - to_byte(bg.g)) <= 2 &&
         std::abs(p[2] - to_byte(bg.b)) <= 2;
}

int chain_pixels_in_column(double fn) {
  OsMesaBackend b(kW, kH);
  const OrbitCamera cam = front_camera();
  const SceneOptions o = plain(View::Forces);
  const Scene scene = build_scene(known_snapshot(fn), nullptr, o);
  b.draw(scene, cam);
  const Image img = b.read_pixels();
  const int x = to_pixel(cam, scene, Vec3f(0, 0, 0)).first;  // midway between A and B
  int n = 0;
  for (int y = 0; y < kH; ++y) n += !is_background(img, x, y, o.theme->clear);
  return n;
}

}  // namespace

TEST(GlPixels, SphereCentresShowTheirMapColour) {
  OsMesaBackend b(kW, kH);
  const OrbitCamera cam = front_camera();
  const SceneOptions o = plain(View::Spheres);
  const Snapshot s = known_snapshot(100);
  const Scene scene = build_scene(s, nullptr, o);
  b.draw(scene, cam);
  const Image img = b.read_pixels();
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  // Radius colouring: A smallest (map start), B largest (map end), C a quarter along.
  const ColorScale sc = sphere_color_scale(ColorMode::Radius, {400, 800, 500}, o);
  expect_color(img, to_pixel(cam, scene, Vec3f(-1.5f, 0, 0)), sc.color(400), 4, "A");
  expect_color(img, to_pixel(cam, scene, Vec3f(1.0f, 0.1f, 3.0f)), sc.color(500), 4, "C");
  // Depth order: C is nearer and covers B's centre region; B shows where C does not.
  const auto b_centre = to_pixel(cam, scene, Vec3f(1.5f, 0, 0));
  const auto c_centre = to_pixel(cam, scene, Vec3f(1.0f, 0.1f, 3.0f));
  EXPECT_LT(std::abs(b_centre.first - c_centre.first) + std::abs(b_centre.second - c_centre.second),
            12)
      << "C must project onto B for this test to mean anything";
  const auto b_low = to_pixel(cam, scene, Vec3f(1.5f, -0.6f, 0.5f));  // below C's disc
  const auto p = img.pixel(b_low.first, b_low.second);
  const Color want_b = sc.color(800);  // yellow: red and green high, blue low
  EXPECT_GT(p[0], 100);
  EXPECT_GT(p[1], 100);
  EXPECT_LT(p[2], p[1] / 2) << "B's yellow expected below C, got blue " << int(p[2]);
  (void)want_b;
  // Background far from everything, in each corner.
  for (auto [x, y] : {std::pair{3, 3}, std::pair{kW - 4, 3}, std::pair{3, kH - 4},
                      std::pair{kW - 4, kH - 4}, std::pair{kW / 2, kH / 2 - 60}}) {
    EXPECT_TRUE(is_background(img, x, y, o.theme->clear)) << "(" << x << ", " << y << ")";
  }
  EXPECT_EQ(b.last_stats().spheres, 3u);
}

TEST(GlPixels, SpheresAreShadedTowardsTheRim) {
  OsMesaBackend b(kW, kH);
  const OrbitCamera cam = front_camera();
  const Scene scene = build_scene(known_snapshot(100), nullptr, plain(View::Spheres));
  b.draw(scene, cam);
  const Image img = b.read_pixels();
  const auto centre = img.pixel(to_pixel(cam, scene, Vec3f(-1.5f, 0, 0)).first,
                                to_pixel(cam, scene, Vec3f(-1.5f, 0, 0)).second);
  const auto rim_px = to_pixel(cam, scene, Vec3f(-1.5f - 0.36f, 0, 0));
  const auto rim = img.pixel(rim_px.first, rim_px.second);
  EXPECT_LT(rim[0] + rim[1] + rim[2], centre[0] + centre[1] + centre[2]);
  EXPECT_GT(rim[0] + rim[1] + rim[2], 0);
}

TEST(GlPixels, ChainWidthGrowsWithForce) {
  const int weak = chain_pixels_in_column(200);
  const int strong = chain_pixels_in_column(800);
  EXPECT_GT(weak, 0);
  EXPECT_GT(strong, weak * 2) << "weak " << weak << " strong " << strong;
  EXPECT_LT(strong, weak * 6);
}

TEST(GlPixels, BothViewShowsTheChainBetweenShrunkSpheres) {
  OsMesaBackend b(kW, kH);
  const OrbitCamera cam = front_camera();
  const SceneOptions o = plain(View::Both);
  const Scene scene = build_scene(known_snapshot(800), nullptr, o);
  b.draw(scene, cam);
  const Image img = b.read_pixels();
  const auto mid = to_pixel(cam, scene, Vec3f(-0.6f, 0, 0));
  EXPECT_FALSE(is_background(img, mid.first, mid.second, o.theme->clear));
  EXPECT_EQ(b.last_stats().segments, 1u);
  EXPECT_EQ(b.last_stats().spheres, 3u);
}

TEST(GlPixels, HudAndWallsDrawSomething) {
  OsMesaBackend b(kW, kH);
  const OrbitCamera cam = front_camera();
  SceneOptions o = plain(View::Spheres);
  const Scene bare = build_scene(known_snapshot(100), nullptr, o);
  b.draw(bare, cam);
  const Image without = b.read_pixels();
  o.hud = true;
  o.color_bar = true;
  o.walls = WallStyle::Translucent;
  const Scene full = build_scene(known_snapshot(100), nullptr, o);
  b.draw(full, cam);
  const Image with = b.read_pixels();
  int hud_changed = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 120; ++x) hud_changed += with.pixel(x, y) != without.pixel(x, y);
  EXPECT_GT(hud_changed, 50);
  EXPECT_EQ(b.last_stats().box_edges, 12u);
  EXPECT_GT(b.last_stats().overlay_triangles, 0u);
}

TEST(GlPixels, OffscreenTargetMatchesTheDefaultFramebuffer) {
  OsMesaBackend b(kW, kH);
  const OrbitCamera cam = front_camera();
  const Scene scene = build_scene(known_snapshot(500), nullptr, plain(View::Both));
  b.draw(scene, cam);
  const Image direct = b.read_pixels();
  b.make_current();
  OffscreenTarget target(kW, kH);
  target.bind();
  b.renderer().draw(scene, cam, kW, kH);
  OffscreenTarget::unbind();
  const Image fbo = target.read_pixels();
  EXPECT_NE(target.color_texture(), 0u);
  ASSERT_EQ(fbo.rgba.size(), direct.rgba.size());
  size_t differ = 0;
  for (size_t i = 0; i < fbo.rgba.size(); ++i) differ += std::abs(fbo.rgba[i] - direct.rgba[i]) > 1;
  EXPECT_LT(differ, fbo.rgba.size() / 1000);
  target.resize(64, 32);
  EXPECT_EQ(target.read_pixels().width, 64);
}
