// The lesson movies' stories (engine/lessons/lesson_story.hpp): stepped as a movie steps
// them, each lesson goes through every phase of its story in order, each caption carries the
// lesson's own numbers and fits three lines, and every check is reached by the end.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/lessons/lesson.hpp"
#include "engine/lessons/lesson_story.hpp"

namespace triax {
namespace {

// The lesson run in small chunks, the story's phase followed after each; returns the phases
// in the order they were entered.
std::vector<size_t> phases_seen(const std::string& name,
                                const std::vector<std::pair<std::string, double>>& set,
                                LessonStory& story, std::unique_ptr<Lesson>& l) {
  LessonParameters p = lesson_info(name).defaults;
  for (const auto& [k, v] : set) p.set(k, v);
  l = make_lesson(name, p);
  story = lesson_story(*l);
  std::vector<size_t> seen{0};
  size_t phase = 0;
  while (true) {
    const Snapshot s = l->snapshot();
    const LessonPlot plot = l->plot();
    phase = story.phase_at({*l, s, plot}, phase);
    if (phase != seen.back()) seen.push_back(phase);
    if (l->finished()) break;
    l->advance(100);
  }
  return seen;
}

void expect_story(const std::string& name,
                  const std::vector<std::pair<std::string, double>>& set = {}) {
  LessonStory story;
  std::unique_ptr<Lesson> l;
  const std::vector<size_t> seen = phases_seen(name, set, story, l);
  ASSERT_GE(story.phases().size(), 3u) << name;
  std::vector<size_t> all(story.phases().size());
  for (size_t k = 0; k < all.size(); ++k) all[k] = k;
  EXPECT_EQ(seen, all) << name << ": a phase was skipped or its condition never held";
  for (const StoryPhase& ph : story.phases()) {
    // Three lines of about 100 characters on a 1280-wide frame.
    EXPECT_LE(ph.caption.size(), 300u) << name << ": " << ph.caption;
    EXPECT_EQ(ph.caption.find("nan"), std::string::npos) << name << ": " << ph.caption;
  }
  const size_t last = story.phases().size() - 1;
  for (const LessonCheck& c : l->checks()) {
    EXPECT_TRUE(story.reached(c.name, last)) << name << ": " << c.name;
    EXPECT_TRUE(c.pass()) << name << ": " << c.name;
  }
}

TEST(LessonStory, OneContactLoadsCapsReversesAndCloses) {
  expect_story("one-contact");
  // The caption of the cap carries the lesson's Mpl = eta r Fn = 1 x 0.05 x 1000 = 50 N m.
  LessonParameters p = lesson_info("one-contact").defaults;
  const LessonStory s = lesson_story(*make_lesson("one-contact", p));
  EXPECT_NE(s.phases()[1].caption.find("= 50 N m"), std::string::npos) << s.phases()[1].caption;
  // The loop area is reached only in the last phase, the loading slope from the start.
  EXPECT_FALSE(s.reached("loop area (plastic work per cycle)", 2));
  EXPECT_TRUE(s.reached("elastic slope kr (loading)", 0));
}

TEST(LessonStory, RollingBallSlowsStopsRocks) {
  expect_story("rolling-ball");
}

TEST(LessonStory, InclineHoldsThenPassesTheThreshold) {
  expect_story("incline", {{"duration_s", 0.2}, {"sweep_rate_deg_per_s", 20}});
  LessonParameters p = lesson_info("incline").defaults;
  const LessonStory s = lesson_story(*make_lesson("incline", p));
  EXPECT_NE(s.phases().back().caption.find("atan η = 21.8°"), std::string::npos)
      << s.phases().back().caption;
}

TEST(LessonStory, SandpileSettlesCollapsesRests) {
  expect_story("sandpile", {{"count", 200}, {"fill_s", 0.5}, {"max_time_s", 1.5}});
}

TEST(LessonStory, TriaxialRollingPreparesShearsInStep) {
  expect_story("triaxial-rolling",
               {{"count", 200}, {"porosity", 0.45}, {"axial_strain_max", 0.01}, {"threads", 1}});
  // Two views, beta = 0 beside beta > 0, at the same axial strain: the run behind goes first
  // (this tiny sample shears 7.5e-6 per step: 10 steps per run and chunk).
  LessonParameters p = lesson_info("triaxial-rolling").defaults;
  for (auto [k, v] : std::vector<std::pair<std::string, double>>{
           {"count", 200}, {"porosity", 0.45}, {"axial_strain_max", 0.01}, {"threads", 1}})
    p.set(k, v);
  auto l = make_lesson("triaxial-rolling", p);
  while (l->advance(20)) {
    const std::vector<Lesson::View> v = l->views();
    if (v.size() == 2 && v[1].snapshot.test.stage == "shear") {
      EXPECT_NEAR(v[0].snapshot.test.axial_strain, v[1].snapshot.test.axial_strain, 1.5e-4);
    }
  }
  EXPECT_EQ(l->views().size(), 2u);
  EXPECT_EQ(lesson_story(*l).view_labels.size(), 2u);
}

}  // namespace
}  // namespace triax
