// Off-screen (OSMesa) drawing of a lesson's picture (render/lesson_scene_renderer.hpp): a
// known scene (one sphere on a green board, a red arrow to its right) shows the board over a
// region, the arrow's pixels on the right, its value written; a real lesson frame is not
// blank and shows its board; the camera with a tilted up and the tight framing.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/lessons/lesson.hpp"
#include "render/lesson_scene_renderer.hpp"

using namespace triax;
using namespace triax::render;

namespace {

constexpr int kW = 480, kH = 270;

Snapshot one_sphere() {
  Snapshot s;
  s.positions = {Vec3(0, 0.5, 0)};
  s.radii = {0.5};
  s.orientations = {Quat::Identity()};
  return s;
}

LessonScene known_scene() {
  LessonScene sc;
  LessonSurface board;
  board.centre = Vec3(0, 0, 0);
  board.u = Vec3(0, 0, 3);
  board.v = Vec3(3, 0, 0);
  board.color = {0, 1, 0, 1};
  board.label = "board";
  sc.surfaces.push_back(board);
  LessonArrow a;
  a.origin = Vec3(2, 0.5, 0);
  a.vector = Vec3(0, 1.5, 0);
  a.value = 12;
  a.unit = "N";
  a.label = "F = 12 N";
  a.color = {1, 0, 0, 1};
  a.role = SceneRole::Force;
  sc.arrows.push_back(a);
  sc.labels.push_back({Vec3(0, 1.1, 0), "ball", {1, 1, 1, 1}, SceneRole::Body});
  sc.frame_min = Vec3(-3, 0, -3);
  sc.frame_max = Vec3(3, 2.5, 3);
  sc.azimuth_deg = 0;
  sc.elevation_deg = 25;
  sc.scale = 0.5;
  return sc;
}

LessonViewOptions plain() {
  LessonViewOptions o;
  o.spheres.color_bar = false;
  return o;
}

bool is_green(const std::array<uint8_t, 4>& p) {
  return p[1] > 60 && p[0] < 25 && p[2] < 25;
}
bool is_red(const std::array<uint8_t, 4>& p) {
  return p[0] > 200 && p[1] < 50 && p[2] < 50;
}

TEST(LessonSceneRender, BoardCoversARegionAndTheArrowShowsWithItsValue) {
  LessonFrameRenderer fr(kW, kH, plain());
  const Image img = fr.render(one_sphere(), known_scene());
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  int green = 0, red = 0, green_low = 0;
  double red_x = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const auto p = img.pixel(x, y);
      if (is_green(p)) ++green, green_low += y > kH / 2;
      if (is_red(p)) ++red, red_x += x;
    }
  // The board, seen from 25 degrees above, fills much of the lower half.
  EXPECT_GT(green, kW * kH / 6) << green;
  EXPECT_GT(green_low, green / 2);
  // The arrow: a shaft 4 px wide over about a third of the height, right of the centre.
  EXPECT_GT(red, 200) << red;
  ASSERT_GT(red, 0);
  EXPECT_GT(red_x / red, 0.6 * kW);
  // Its value and the body's label are written (inside the frame).
  bool value = false, body = false;
  for (const LessonOverlayItem& it : fr.last_labels()) {
    value = value || it.text == "F = 12 N";
    body = body || it.text == "ball";
    EXPECT_GE(it.x, 0);
    EXPECT_LT(it.x, kW);
    EXPECT_GE(it.y, 0);
    EXPECT_LT(it.y, kH);
  }
  EXPECT_TRUE(value);
  EXPECT_TRUE(body);
}

TEST(LessonSceneRender, WithoutTheSceneNoBoardAndNoArrow) {
  LessonFrameRenderer fr(kW, kH, plain());
  LessonScene bare = known_scene();
  bare.surfaces.clear();
  bare.arrows.clear();
  const Image img = fr.render(one_sphere(), bare);
  int green = 0, red = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      green += is_green(img.pixel(x, y));
      red += is_red(img.pixel(x, y));
    }
  EXPECT_EQ(green, 0);
  EXPECT_EQ(red, 0);
}

TEST(LessonSceneRender, RollingBallFrameShowsItsFloorAndIsNotBlank) {
  LessonParameters p = lesson_info("rolling-ball").defaults;
  auto l = make_lesson("rolling-ball", p);
  while (l->fraction_done() < 0.2 && l->advance(500)) {
  }
  LessonViewOptions o;
  o.spheres.color = ColorMode::Rotation;
  LessonFrameRenderer fr(kW, kH, o);
  const Image img = fr.render(l->snapshot(), l->scene());
  const Color bg = o.spheres.theme->clear;
  int board = 0, not_bg = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const auto q = img.pixel(x, y);
      not_bg += std::abs(q[0] - to_byte(bg.r)) + std::abs(q[1] - to_byte(bg.g)) +
                    std::abs(q[2] - to_byte(bg.b)) >
                12;
      // The floor's brown (kSceneBoard, shaded): red over green over blue.
      board += q[0] > q[1] + 10 && q[1] > q[2] + 10 && q[0] > 70;
    }
  EXPECT_GT(not_bg, kW * kH / 5);
  EXPECT_GT(board, kW * kH / 10);
  bool labelled = false;
  for (const LessonOverlayItem& it : fr.last_labels())
    labelled = labelled || it.text.rfind("rolling resistance", 0) == 0;
  EXPECT_TRUE(labelled);
}

// Displacement colours count from the first state of the scene's colour phase.
TEST(LessonSceneRender, DisplacementStartsAgainWithTheColourPhase) {
  LessonViewOptions o = plain();
  o.spheres.color = ColorMode::Displacement;
  LessonFrameRenderer fr(kW, kH, o);
  fr.camera_rate = 1;
  LessonScene sc = known_scene();
  sc.surfaces.clear();
  sc.arrows.clear();
  sc.labels.clear();
  sc.color_phase = "column";
  Snapshot s = one_sphere();
  const auto centre = [&](const Snapshot& snap) {
    const OrbitCamera& cam = fr.camera();
    const Mat4f m = cam.projection(static_cast<float>(kW) / kH, 10) * cam.view();
    const Vec3f p = snap.positions[0].cast<float>();
    const Eigen::Vector4f c = m * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
    const int x = static_cast<int>((c.x() / c.w() * 0.5f + 0.5f) * kW);
    const int y = static_cast<int>((0.5f - 0.5f * c.y() / c.w()) * kH);
    return std::make_pair(x, y);
  };
  const Image still = fr.render(s, sc);
  const auto c0 = centre(s);
  const auto at_rest = still.pixel(c0.first, c0.second);
  s.positions[0] += Vec3(0.3, 0, 0);
  const Image moved = fr.render(s, sc);
  const auto c1 = centre(s);
  const auto shifted = moved.pixel(c1.first, c1.second);
  int diff = 0;
  for (int k = 0; k < 3; ++k) diff += std::abs(shifted[k] - at_rest[k]);
  EXPECT_GT(diff, 60) << "a displaced sphere keeps the colour of zero displacement";
  sc.color_phase = "pile";  // a new phase: this state is the new reference
  const Image again = fr.render(s, sc);
  const auto back = again.pixel(c1.first, c1.second);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], at_rest[k], 3) << "channel " << k;
}

TEST(LessonCamera, TiltedUpFramesTheBoxWithTheBoardTilted) {
  LessonScene sc;
  const double tilt = 20 * M_PI / 180;
  sc.up = Vec3(-std::sin(tilt), std::cos(tilt), 0);
  sc.azimuth_deg = 0;
  sc.elevation_deg = 0;
  sc.frame_min = Vec3(-1, 0, -0.2);
  sc.frame_max = Vec3(3, 0.4, 0.2);
  const float aspect = 16.0f / 9.0f;
  const OrbitCamera cam = lesson_camera(sc, aspect);
  // The view's up row is the scene's up: the floor's +x goes down the screen by the tilt.
  const Mat4f v = cam.view();
  const Vec3f up = v.block<1, 3>(1, 0).transpose();
  EXPECT_NEAR(up.dot(sc.up.cast<float>()), 1.0f, 1e-5f);
  const Vec3f right = v.block<1, 3>(0, 0).transpose();
  EXPECT_NEAR(std::atan2(-Vec3f(1, 0, 0).dot(up), Vec3f(1, 0, 0).dot(right)), tilt, 1e-5);
  // Every corner in view, and one near an edge (tight, not the bounding sphere's fit).
  const Mat4f m = cam.projection(aspect, 5) * v;
  float widest = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector4f c =
        m * Eigen::Vector4f(k & 1 ? 3 : -1, k & 2 ? 0.4f : 0, k & 4 ? 0.2f : -0.2f, 1);
    const float x = c.x() / c.w(), y = c.y() / c.w();
    EXPECT_LE(std::abs(x), 1.0f);
    EXPECT_LE(std::abs(y), 1.0f);
    widest = std::max({widest, std::abs(x), std::abs(y)});
  }
  EXPECT_GT(widest, 0.85f);
  // Easing moves part of the way.
  OrbitCamera c0 = cam;
  c0.distance = 2 * cam.distance;
  ease_camera(c0, cam, 0.5f);
  EXPECT_NEAR(c0.distance, 1.5f * cam.distance, 1e-4f * cam.distance);
}

}  // namespace
