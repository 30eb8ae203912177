// The lesson thread (app/studio/lesson_thread.hpp): a lesson runs off the calling thread,
// publishes immutable views, takes live changes at step boundaries and refuses others.
// Built under ThreadSanitizer like the simulation thread's test.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/studio/lesson_thread.hpp"

namespace triax::studio {
namespace {

std::shared_ptr<const LessonView> wait_for(const LessonThread& t, LessonState s, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  auto v = t.view();
  while (v->state != s && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    v = t.view();
  }
  return v;
}

TEST(LessonThread, RunsALessonToItsChecks) {
  LessonThread t;
  const LessonInfo info = lesson_info("one-contact");
  LessonParameters p = info.defaults;
  p.set("steps_per_cap", 20);
  t.start(info, p, 0);
  const auto v = wait_for(t, LessonState::Finished, 120);
  ASSERT_EQ(v->state, LessonState::Finished) << v->error;
  ASSERT_FALSE(v->checks.empty());
  for (const LessonCheck& c : v->checks) EXPECT_TRUE(c.pass()) << c.name;
  ASSERT_TRUE(v->plot);
  EXPECT_FALSE(v->plot->lines.empty());
  ASSERT_TRUE(v->snapshot);
  EXPECT_EQ(v->snapshot->positions.size(), 2u);
}

TEST(LessonThread, LiveChangeAppliesAndOthersAreRefused) {
  LessonThread t;
  const LessonInfo info = lesson_info("incline");
  LessonParameters p = info.defaults;
  p.set("duration_s", 20);  // stays in the first phase while we poke it
  t.start(info, p, 1.0);
  ASSERT_EQ(wait_for(t, LessonState::Running, 60)->state, LessonState::Running);
  t.set_live("tilt_deg", 10);
  t.set_live("eta", 0.9);  // not live: refused, the view says why
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  std::shared_ptr<const LessonView> v = t.view();
  while ((v->parameters.all().empty() || v->parameters.get("tilt_deg") != 10 || v->error.empty()) &&
         std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    v = t.view();
  }
  EXPECT_EQ(v->parameters.get("tilt_deg"), 10);
  EXPECT_EQ(v->parameters.get("eta"), 0.4);
  EXPECT_NE(v->error.find("cannot change while the lesson runs"), std::string::npos) << v->error;
  t.pause();
  EXPECT_EQ(wait_for(t, LessonState::Paused, 30)->state, LessonState::Paused);
  const int64_t steps = t.view()->steps;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(t.view()->steps, steps);  // paused: no step
  t.stop();
  EXPECT_EQ(wait_for(t, LessonState::Idle, 30)->state, LessonState::Idle);
}

}  // namespace
}  // namespace triax::studio
