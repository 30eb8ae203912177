// The lessons against their closed forms (engine/lessons/); the World feature they added
// (kinematic particles) is tested with the engine (tests/engine/test_kinematic.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/lessons/lesson.hpp"
#include "engine/lessons/lesson_closed_forms.hpp"

namespace triax {
namespace {

std::unique_ptr<Lesson> run(const std::string& name,
                            const std::vector<std::pair<std::string, double>>& set = {}) {
  LessonParameters p = lesson_info(name).defaults;
  for (const auto& [k, v] : set) p.set(k, v);
  std::unique_ptr<Lesson> l = make_lesson(name, p);
  while (l->advance(5000)) {
  }
  EXPECT_TRUE(l->finished());
  return l;
}

const LessonCheck& check(const std::vector<LessonCheck>& cs, const std::string& prefix) {
  for (const LessonCheck& c : cs)
    if (c.name.rfind(prefix, 0) == 0) return c;
  static const LessonCheck none = [] {
    LessonCheck c;
    c.name = "missing";
    c.measured = NAN;
    return c;
  }();
  ADD_FAILURE() << "no check named '" << prefix << "...'";
  return none;
}

void expect_all_pass(const Lesson& l) {
  for (const LessonCheck& c : l.checks())
    EXPECT_TRUE(c.pass()) << l.name() << ": " << c.name << ": measured " << c.measured
                          << ", expected " << c.expected << " (" << c.tolerance << ")";
}

TEST(LessonParameters, NamesKeyValueAndRange) {
  LessonParameters p = lesson_info("one-contact").defaults;
  try {
    p.set("bta", 0.2);
    FAIL();
  } catch (const LessonError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'beta'"), std::string::npos) << e.what();
  }
  try {
    p.set("eta", -1);
    FAIL();
  } catch (const LessonError& e) {
    EXPECT_NE(std::string(e.what()).find("[0.001, 10]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(lesson_info("rolling"), LessonError);
  EXPECT_EQ(lesson_catalog().size(), 5u);
}

// The M-theta_r loop: slope kr = beta Ks r^2, cap eta r |Fn| to 1e-9, for two parameter sets.
TEST(LessonOneContact, LoopMatchesTheMomentTransferLaw) {
  for (const auto& set : std::vector<std::vector<std::pair<std::string, double>>>{
           {}, {{"beta", 0.5}, {"eta", 0.3}, {"fn_n", 50}, {"radius_m", 0.2}}}) {
    auto l = run("one-contact", set);
    expect_all_pass(*l);
    const LessonParameters& p = l->parameters();
    const double r = p.get("radius_m"), ks = p.get("alpha") * p.get("kn_pa");
    const double Ks = ks * ks / (ks + ks) * r;  // springs in series, mean radius r
    const double kr = p.get("beta") * Ks * r * r;
    const auto cs = l->checks();
    EXPECT_NEAR(check(cs, "elastic slope kr (loading)").measured / kr, 1.0, 1e-9);
    EXPECT_NEAR(check(cs, "elastic slope kr (unloading)").measured / kr, 1.0, 1e-9);
    EXPECT_NEAR(
        check(cs, "plastic moment cap (largest").measured / (p.get("eta") * r * p.get("fn_n")), 1.0,
        1e-9);
    EXPECT_EQ(check(cs, "plastic moment cap (largest").tolerance, 1e-9);
  }
}

TEST(LessonRollingBall, DeceleratesAtFiveSeventhsEtaGAndStops) {
  auto l = run("rolling-ball");
  expect_all_pass(*l);
  const auto cs = l->checks();
  const double eta = l->parameters().get("eta"), g = l->parameters().get("g");
  const double v0 = l->parameters().get("v0_m_per_s");
  EXPECT_NEAR(check(cs, "deceleration vs (5/7)").measured / (5.0 / 7.0 * eta * g), 1.0, 0.02);
  EXPECT_NEAR(check(cs, "stopping distance vs 7").measured / (7 * v0 * v0 / (10 * eta * g)), 1.0,
              0.02);
  // The law's own closed form holds much tighter than the 2 % of the issue.
  EXPECT_NEAR(check(cs, "deceleration vs eta g R d").measured /
                  check(cs, "deceleration vs eta g R d").expected,
              1.0, 1e-3);
}

TEST(LessonRollingBall, RollsOnWithoutRollingResistance) {
  auto l = run("rolling-ball", {{"beta", 0}});
  expect_all_pass(*l);
  EXPECT_NEAR(check(l->checks(), "rolls on").measured, 1.0, 1e-3);
}

TEST(LessonRollingBall, SlipWithTooLittleFrictionFailsTheNoSlipClosedForm) {
  // 5/7 eta g needs tan(mu) >= 5/7 eta; with mu = 1 deg the ball slides and the check says so.
  auto l = run("rolling-ball", {{"wall_mu_deg", 1}, {"eta", 0.3}});
  EXPECT_FALSE(check(l->checks(), "deceleration vs (5/7)").pass());
}

TEST(LessonIncline, SlidesRollsStaysAndStartsPastTheThreshold) {
  auto l = run("incline");  // 20 deg, eta = 0.4: below the threshold, the third ball stays
  expect_all_pass(*l);
  const auto cs = l->checks();
  const double tilt = 20 * std::numbers::pi / 180, g = 9.81;
  EXPECT_NEAR(check(cs, "frictionless").measured / (g * std::sin(tilt)), 1.0, 0.01);
  EXPECT_NEAR(
      check(cs, "frictional: acceleration vs (5/7)").measured / (5.0 / 7.0 * g * std::sin(tilt)),
      1.0, 0.01);
  EXPECT_TRUE(check(cs, "rolling resistance: stays").pass());
  EXPECT_NEAR(check(cs, "threshold tilt (slow sweep) vs atan(eta)").measured,
              std::atan(0.4) * 180 / std::numbers::pi, 0.5);
  // Tilted past it (23 deg > 21.8 deg), the third ball rolls, with the plastic closed form.
  auto past = run("incline", {{"tilt_deg", 23}});
  expect_all_pass(*past);
  EXPECT_GT(check(past->checks(), "rolling resistance: acceleration past").measured, 0.05);
}

TEST(LessonSandpile, AngleOfReposeRisesWithEta) {
  auto with = run("sandpile", {{"eta", 1.0}});
  auto without = run("sandpile", {{"eta", 0.0}});
  const double a1 = check(with->checks(), "angle of repose").measured;
  const double a0 = check(without->checks(), "angle of repose").measured;
  std::printf("sandpile angle of repose: eta = 1: %.2f deg, eta = 0: %.2f deg\n", a1, a0);
  expect_all_pass(*with);
  expect_all_pass(*without);
  EXPECT_GT(a1, a0 + 5.0);  // a clear margin
  EXPECT_GT(a1, 25.0);
}

TEST(LessonTriaxialRolling, PeakRisesWithRollingResistance) {
  auto l = run("triaxial-rolling",
               {{"count", 300}, {"porosity", 0.45}, {"axial_strain_max", 0.02}, {"threads", 1}});
  expect_all_pass(*l);
  const auto cs = l->checks();
  EXPECT_GT(check(cs, "peak friction angle rises").measured, 0.5);
  EXPECT_GT(check(cs, "largest fraction of rolling-plastic").measured, 0.0);
  EXPECT_EQ(check(cs, "fraction of rolling-plastic contacts, beta = 0").measured, 0.0);
  EXPECT_FALSE(l->table().rows.empty());
}

TEST(ClosedForms, TextbookLimits) {
  EXPECT_DOUBLE_EQ(closed_form::rolling_deceleration(0.1, 9.81, 0.1, 0.1), 5.0 / 7.0 * 0.981);
  EXPECT_NEAR(closed_form::rolling_stop_distance(1, 0.1, 9.81, 0.1, 0.1, 0),
              closed_form::textbook_stop_distance(1, 0.1, 9.81), 1e-12);
  EXPECT_NEAR(closed_form::rolling_threshold(0.4, 0.1, 1.0, 9.81, 1e30), std::atan(0.4), 1e-12);
  EXPECT_DOUBLE_EQ(closed_form::roll_acceleration(9.81, 0.3, 0.1, 0.1),
                   5.0 / 7.0 * 9.81 * std::sin(0.3));
}

}  // namespace
}  // namespace triax
