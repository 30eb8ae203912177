// What each lesson's picture shows (Lesson::scene(), engine/lessons/lesson_scene.hpp) holds
// the engine's numbers: the board at the lesson's tilt, gravity against the picture's up,
// the normal force and rolling moment arrows at the contact's values, paths that grow with
// the distance travelled, the sandpile's drawn flank at the lesson's angle of repose.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/lessons/lesson.hpp"

namespace triax {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::unique_ptr<Lesson> make(const std::string& name,
                             const std::vector<std::pair<std::string, double>>& set = {}) {
  LessonParameters p = lesson_info(name).defaults;
  for (const auto& [k, v] : set) p.set(k, v);
  return make_lesson(name, p);
}

void advance_to(Lesson& l, double fraction) {
  while (l.fraction_done() < fraction && l.advance(200)) {
  }
}

const LessonArrow* arrow_with(const LessonScene& s, SceneRole role, bool curl) {
  for (const LessonArrow& a : s.arrows)
    if (a.role == role && a.curl == curl) return &a;
  return nullptr;
}

bool has_label(const LessonScene& s, const std::string& start) {
  for (const LessonLabel& l : s.labels)
    if (l.text.rfind(start, 0) == 0) return true;
  return false;
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

void expect_framed(const LessonScene& s, const Snapshot& snap) {
  EXPECT_TRUE((s.frame_max.array() > s.frame_min.array()).all());
  for (const Vec3& p : snap.positions)
    EXPECT_TRUE((p.array() >= s.frame_min.array()).all() &&
                (p.array() <= s.frame_max.array()).all())
        << "a body outside the framing box: " << p.transpose();
}

TEST(LessonScene, InclineBoardAtTheTiltGravityDownLabelsAndGrowingPaths) {
  auto l = make("incline");  // 20 deg, reached at 40 deg/s and held 0.8 s
  advance_to(*l, 0.3);
  const LessonScene a = l->scene();
  ASSERT_FALSE(a.surfaces.empty());
  // The board is the floor; the picture's up is against gravity: their angle is the tilt.
  EXPECT_NEAR(angle_between(a.surfaces[0].normal(), a.up) / kDeg, 20.0, 1e-9);
  const LessonArrow* g = arrow_with(a, SceneRole::Gravity, false);
  ASSERT_NE(g, nullptr);
  EXPECT_NEAR(angle_between(g->vector, -a.up), 0.0, 1e-9);
  EXPECT_NEAR(g->value, 9.81, 1e-12);
  EXPECT_TRUE(has_label(a, "no friction: slides"));
  EXPECT_TRUE(has_label(a, "friction: rolls"));
  EXPECT_TRUE(has_label(a, "rolling resistance: stays"));
  ASSERT_EQ(a.paths.size(), 3u);
  expect_framed(a, l->snapshot());
  // Paths grow as the balls go down; the sliding one's is its distance down the board.
  advance_to(*l, 0.45);
  const LessonScene b = l->scene();
  ASSERT_EQ(b.paths.size(), 3u);
  EXPECT_GT(b.paths[0].length(), a.paths[0].length() + 0.1);
  EXPECT_GT(b.paths[1].length(), a.paths[1].length() + 0.05);
  const Snapshot s = l->snapshot();
  EXPECT_NEAR(b.paths[0].length(), s.positions[0].x(), 1e-3);
  EXPECT_LT(b.paths[2].length(), 0.01 * 0.1);  // the third ball stays (within 1 % of R)
  // The rolling moment holding the third ball: below the cap, as its elastic state says.
  const LessonArrow* m = arrow_with(b, SceneRole::Moment, true);
  ASSERT_NE(m, nullptr);
  EXPECT_GT(m->value, 0);
  EXPECT_NE(m->label.find("elastic"), std::string::npos) << m->label;
  // The threshold phase: the board's tilt follows the sweep.
  while (l->advance(2000)) {
  }
  const LessonScene c = l->scene();
  const double tilt = angle_between(c.surfaces[0].normal(), c.up) / kDeg;
  double onset = 0;
  for (const LessonCheck& k : l->checks())
    if (k.name.rfind("threshold tilt (slow sweep) vs atan(eta R", 0) == 0) onset = k.measured;
  EXPECT_GT(tilt, onset);         // it ends past the onset ...
  EXPECT_LT(tilt, onset + 1.01);  // ... by the lesson's 1 degree
  EXPECT_TRUE(has_label(c, "rolling resistance: rolls"));
}

TEST(LessonScene, OneContactArrowsCarryTheContactForceAndMoment) {
  auto l = make("one-contact");
  const double r = l->parameters().get("radius_m"), fn = l->parameters().get("fn_n");
  const double m_pl = l->parameters().get("eta") * r * fn;
  for (double f : {0.03, 0.09, 0.5}) {
    advance_to(*l, f);
    const LessonScene sc = l->scene();
    const Snapshot s = l->snapshot();
    ASSERT_EQ(s.contacts.size(), 1u);
    const SnapshotContact& c = s.contacts.front();
    const LessonArrow* force = arrow_with(sc, SceneRole::Force, false);
    ASSERT_NE(force, nullptr);
    EXPECT_DOUBLE_EQ(force->value, c.fn);
    EXPECT_EQ(force->unit, "N");
    // Drawn 1.2 r long at the set force, along the contact normal.
    EXPECT_NEAR(force->vector.norm(), 1.2 * r * c.fn / fn, 1e-12);
    EXPECT_NEAR(std::abs(force->vector.normalized().dot(c.normal)), 1.0, 1e-12);
    EXPECT_NE(force->label.find("Fn = 1000 N"), std::string::npos) << force->label;
    const LessonArrow* m = arrow_with(sc, SceneRole::Moment, true);
    ASSERT_NE(m, nullptr);
    EXPECT_DOUBLE_EQ(m->value, c.moment.norm());
    // The curl's axis is the moment on A (the table's moment_nm is its z component).
    const LessonTable t = l->table();
    const double mz = t.rows.back()[3];
    EXPECT_NEAR(m->value, std::abs(mz), 1e-9 * m_pl);
    EXPECT_NEAR(m->vector.z() * m->value, mz, 1e-9 * m_pl);
    EXPECT_LE(m->value, m_pl * (1 + 1e-9));
    EXPECT_NEAR(m->curl_fraction, std::max(0.1, 0.85 * m->value / m_pl), 1e-12);
    expect_framed(sc, s);
  }
}

TEST(LessonScene, RollingBallMomentAtTheCapAndPathAsFarAsItRolled) {
  auto l = make("rolling-ball");
  advance_to(*l, 0.2);
  const LessonScene a = l->scene();
  const LessonTable ta = l->table();
  const LessonArrow* m = arrow_with(a, SceneRole::Moment, true);
  ASSERT_NE(m, nullptr);
  // Plastic while it rolls: |M| = eta R |Fn| (the table's moment column at this step).
  EXPECT_NE(m->label.find("plastic"), std::string::npos) << m->label;
  EXPECT_NEAR(m->value, ta.rows.back()[5], 1e-3 * m->value);
  // It resists the rolling (+x, omega along -z): the moment is along +z.
  EXPECT_GT(m->vector.z(), 0.99);
  ASSERT_NE(arrow_with(a, SceneRole::Gravity, false), nullptr);
  ASSERT_NE(arrow_with(a, SceneRole::Velocity, false), nullptr);
  EXPECT_TRUE(has_label(a, "rolling resistance"));
  ASSERT_EQ(a.surfaces.size(), 1u);
  EXPECT_NEAR(angle_between(a.surfaces[0].normal(), a.up), 0.0, 1e-12);
  ASSERT_EQ(a.paths.size(), 1u);
  const Snapshot sa = l->snapshot();
  EXPECT_NEAR(a.paths[0].length(), sa.positions[0].x(), 1e-6);
  advance_to(*l, 0.5);
  const LessonScene b = l->scene();
  EXPECT_GT(b.paths[0].length(), a.paths[0].length() + 0.1);
  expect_framed(b, l->snapshot());
  EXPECT_LE(b.frame_min.x(), 0.0);  // the start stays in the picture
}

TEST(LessonScene, SandpileFlankDrawnAtTheMeasuredAngleOfRepose) {
  auto l = make("sandpile", {{"count", 300}});
  while (l->advance(5000)) {
  }
  const LessonScene sc = l->scene();
  double measured = NAN;
  for (const LessonCheck& c : l->checks())
    if (c.name == "angle of repose") measured = c.measured;
  ASSERT_TRUE(std::isfinite(measured));
  int flanks = 0;
  for (const LessonSceneLine& line : sc.lines) {
    const Vec3 d = line.b - line.a;
    if (std::abs(d.y()) < 1e-12) continue;  // the level at the foot
    ++flanks;
    // Least squares of the surface profile, drawn in the plane through the axis: its angle
    // from the horizontal is the lesson's angle of repose.
    const double angle = std::atan2(-d.y(), std::abs(d.x())) / kDeg;
    EXPECT_NEAR(angle, measured, 1e-9);
    EXPECT_GT(line.a.y(), line.b.y());  // from the top down
    EXPECT_TRUE(line.on_top);
  }
  EXPECT_EQ(flanks, 2);
  bool written = false;
  for (const LessonSceneLine& line : sc.lines)
    written = written || line.label.find("angle of repose") != std::string::npos;
  EXPECT_TRUE(written);
  ASSERT_FALSE(sc.surfaces.empty());
  EXPECT_NE(sc.surfaces[0].label.find("rough floor"), std::string::npos);
}

TEST(LessonScene, TriaxialSampleBetweenItsPlatens) {
  auto l = make("triaxial-rolling", {{"count", 100}, {"threads", 1}});
  l->advance(50);
  const LessonScene sc = l->scene();
  ASSERT_EQ(sc.surfaces.size(), 2u);
  EXPECT_TRUE(sc.wall_box);
  EXPECT_LT(sc.surfaces[0].centre.y(), sc.surfaces[1].centre.y());
  EXPECT_TRUE(has_label(sc, "preparing the sample"));
  expect_framed(sc, l->snapshot());
}

}  // namespace
}  // namespace triax
