#include "engine/lessons/lesson_story.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace triax {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// printf into a std::string (the captions are built once per movie).
template <typename... A>
std::string say(const char* f, A... a) {
  char b[600];
  std::snprintf(b, sizeof b, f, a...);
  return b;
}

// The expected value of the first check whose name begins with `name` (NaN if none): the
// closed form's number, as the lesson computes it.
double expected(const std::vector<LessonCheck>& checks, const std::string& name) {
  for (const LessonCheck& c : checks)
    if (c.name.rfind(name, 0) == 0) return c.expected;
  return NAN;
}

// The last value of a table column (NaN when there is no row or no such column).
double last(const LessonTable& t, const std::string& column) {
  for (size_t k = 0; k < t.columns.size(); ++k)
    if (t.columns[k] == column) return t.rows.empty() ? NAN : t.rows.back()[k];
  return NAN;
}

// The first measured (not closed-form) line of a plot, or nullptr.
const LessonLine* engine_line(const LessonPlot& p) {
  for (const LessonLine& l : p.lines)
    if (!l.analytic && !l.x.empty()) return &l;
  return nullptr;
}

bool always(const StoryState&) {
  return true;
}

auto stage_is(std::string stage) {
  return [stage](const StoryState& s) { return s.snapshot.test.stage == stage; };
}

LessonStory one_contact(const Lesson& l) {
  const LessonParameters& p = l.parameters();
  const auto checks = l.checks();
  const double kr = expected(checks, "elastic slope kr (loading)");
  const double mpl = expected(checks, "plastic moment cap (largest");
  const double area = expected(checks, "loop area");
  const double theta_c = mpl / kr;
  const int last_loop = 2 * static_cast<int>(p.get("cycles")) - 1;  // its first leg
  std::vector<StoryPhase> ph;
  ph.push_back({say("Two spheres pressed together by Fn = %g N are rolled against each other. "
                    "The rolling moment M rises with the rotation θr along the elastic slope "
                    "kr = β Ks r² = %.4g N m/rad (β = %g).",
                    p.get("fn_n"), kr, p.get("beta")),
                {"elastic slope kr (loading)"},
                always});
  ph.push_back({say("At θc = Mpl / kr = %.3g mrad the moment reaches its cap Mpl = η r |Fn| = "
                    "%.4g N m (η = %g): the contact rolls plastically and M stays at the cap.",
                    1e3 * theta_c, mpl, p.get("eta")),
                {"plastic moment cap"},
                [](const StoryState& s) {
                  const LessonTable t = s.lesson.table();
                  return last(t, "rolling_plastic") == 1 || last(t, "leg") >= 1;
                }});
  ph.push_back({say("The rotation reverses at A = %g θc: M unloads elastically with the same "
                    "slope kr, passes zero and caps again at −Mpl: plastic rolling the other way.",
                    p.get("amplitude")),
                {"elastic slope kr (unloading)", "normal force"},
                [](const StoryState& s) { return last(s.lesson.table(), "leg") >= 1; }});
  ph.push_back(
      {say("Each loop +A → −A → +A encloses 4 Mpl (A − θc) = %.4g J: the work the "
           "contact dissipates by rolling in one cycle.",
           area),
       {"loop area"},
       [last_loop](const StoryState& s) { return last(s.lesson.table(), "leg") >= last_loop; }});
  return LessonStory(std::move(ph));
}

LessonStory rolling_ball(const Lesson& l) {
  const LessonParameters& p = l.parameters();
  const auto checks = l.checks();
  std::vector<StoryPhase> ph;
  if (!(p.get("beta") > 0 && p.get("eta") > 0)) {
    ph.push_back({say("A ball launched at v0 = %g m/s rolls without slip on a floor without "
                      "rolling resistance (β = %g, η = %g): no rolling moment, nothing slows it: "
                      "it rolls on at v0.",
                      p.get("v0_m_per_s"), p.get("beta"), p.get("eta")),
                  {},
                  always});
    return LessonStory(std::move(ph));
  }
  const double a = expected(checks, "deceleration vs eta g R d");
  const double a5 = expected(checks, "deceleration vs (5/7)");
  const double s = expected(checks, "stopping distance vs v0^2");
  const double s7 = expected(checks, "stopping distance vs 7");
  const double rock = expected(checks, "rocking amplitude");
  ph.push_back({say("A ball launched at v0 = %g m/s rolls without slip on a floor with rolling "
                    "resistance (β = %g, η = %g). Its rolling moment stays at the cap η R |Fn|: "
                    "it slows down uniformly, a = %.3g m/s² ((5/7) η g = %.3g).",
                    p.get("v0_m_per_s"), p.get("beta"), p.get("eta"), a, a5),
                {"deceleration"},
                always});
  // The turn: the speed reaches zero.
  auto turn_time = [](const StoryState& st) {
    const LessonLine* e = engine_line(st.plot);
    if (e)
      for (size_t k = 0; k < e->x.size(); ++k)
        if (e->y[k] <= 0) return e->x[k];
    return -1.0;
  };
  ph.push_back({say("It stops after s = %.3g m (textbook 7 v0²/(10 η g) = %.3g m): its kinetic "
                    "energy went into plastic rolling work.",
                    s, s7),
                {"stopping distance"},
                [turn_time](const StoryState& st) { return turn_time(st) >= 0; }});
  ph.push_back({say("At rest, the rolling spring gives back what it stored (θc = Mpl / kr): the "
                    "ball rocks about its rest point by d θc = %.3g mm, undamped (the law has no "
                    "rolling dashpot).",
                    1e3 * rock),
                {"rocking amplitude"},
                [turn_time](const StoryState& st) {
                  const double t = turn_time(st);
                  return t >= 0 && st.lesson.simulated_time() > 1.08 * t;
                }});
  return LessonStory(std::move(ph));
}

LessonStory incline(const Lesson& l) {
  const LessonParameters& p = l.parameters();
  const auto checks = l.checks();
  const double tilt = p.get("tilt_deg"), eta = p.get("eta");
  const double threshold = expected(checks, "threshold tilt (slow sweep) vs atan(eta R");
  // The textbook accelerations at the set tilt (the checks' expected values are those at
  // the tilt measured when the hold ends, known only then).
  const double g = p.get("g");
  const double a0 = g * std::sin(tilt * kDeg), a1 = 5.0 / 7.0 * a0;
  std::vector<StoryPhase> ph;
  ph.push_back({say("The board tilts to θ = %g° at %g°/s, like a board tilted by hand. Left to "
                    "right: a ball without friction, one with friction, one with friction and "
                    "rolling resistance (β = %g, η = %g).",
                    tilt, p.get("tilt_rate_deg_per_s"), p.get("beta"), eta),
                {},
                always});
  const bool stays = tilt <= threshold;
  ph.push_back(
      {say("Held at θ = %g°: the frictionless ball slides with g sin θ = %.3g m/s², the "
           "frictional one rolls with (5/7) g sin θ = %.3g m/s², %s",
           tilt, a0, a1,
           stays ? say("the third stays: tan θ = %.3f is below η = %g.", std::tan(tilt * kDeg), eta)
                       .c_str()
                 : say("the third rolls too: tan θ = %.3f is above η = %g.", std::tan(tilt * kDeg),
                       eta)
                       .c_str()),
       {},
       [tilt](const StoryState& s) {
         return last(s.lesson.table(), "tilt_deg") >= tilt * (1 - 1e-12) ||
                s.snapshot.test.stage == "tilt sweep";
       }});
  ph.push_back({say("Now the board under the third ball tilts slowly, %g°/s: its rolling moment "
                    "rises as M / Mpl = d tan θ / (η R) towards the cap.",
                    p.get("sweep_rate_deg_per_s")),
                {"frictionless", "frictional", "rolling resistance"},  // measured over the hold
                stage_is("tilt sweep")});
  ph.push_back({say("The board passes atan η = %.1f°: the third ball starts to roll (the law's "
                    "threshold, with the arm d = R − Un: atan(η R / d) = %.2f°).",
                    std::atan(eta) / kDeg, threshold),
                {"threshold tilt"},
                [](const StoryState& s) {
                  const LessonLine* e = engine_line(s.plot);
                  return s.snapshot.test.stage == "tilt sweep" && e && e->y.back() >= 0.999;
                }});
  return LessonStory(std::move(ph));
}

LessonStory sandpile(const Lesson& l) {
  const LessonParameters& p = l.parameters();
  std::vector<StoryPhase> ph;
  ph.push_back(
      {say("%g grains settle in a square column %g m wide on a rough floor: friction "
           "μ = %g°, rolling resistance β = %g, η = %g.",
           p.get("count"), p.get("column_width_m"), p.get("mu_deg"), p.get("beta"), p.get("eta")),
       {},
       always});
  ph.push_back({say("The box opens (its walls move out at %g m/s): the column collapses and the "
                    "grains spread over the floor into a pile.",
                    p.get("release_speed_m_per_s")),
                {},
                stage_is("collapse")});
  ph.push_back({say("At rest: the flank, fitted over the surface's rings, gives the angle of "
                    "repose. Rolling resistance (η = %g) holds grains on the flank: with η = 0 the "
                    "pile is flatter.",
                    p.get("eta")),
                {"angle of repose", "rings"},
                stage_is("at rest")});
  return LessonStory(std::move(ph));
}

LessonStory triaxial_rolling(const Lesson& l) {
  const LessonParameters& p = l.parameters();
  const double e_max = p.get("axial_strain_max");
  auto eps1_beyond = [](double e) {
    return [e](const StoryState& s) {
      const LessonLine* line = engine_line(s.plot);
      return line && line->x.back() >= 100 * e;
    };
  };
  std::vector<StoryPhase> ph;
  ph.push_back({say("A sample of %g spheres is made by radius expansion to porosity %.2f, then "
                    "copied: the same sample twice.",
                    p.get("count"), p.get("porosity")),
                {},
                always});
  ph.push_back({say("Both copies are compressed to σ3 = %g kPa and sheared in step on ε1: left "
                    "without rolling resistance (β = 0), right with β = %g, η = %g.",
                    p.get("sigma3_kpa"), p.get("beta"), p.get("eta")),
                {},
                [](const StoryState& s) {
                  const std::string& st = s.snapshot.test.stage;
                  return st == "isotropic" || st == "shear" || st == "done";
                }});
  ph.push_back({say("With rolling resistance the grains roll less and the peak deviator rises: "
                    "a higher peak friction angle φ (paper §6: β controls the peak)."),
                {"peak friction angle"},
                eps1_beyond(0.3 * e_max)});
  ph.push_back({say("Both samples dilate (εv falls below zero: they swell as they shear). With "
                    "β = %g some contacts roll at the cap η r |Fn|; without kr none do.",
                    p.get("beta")),
                {"dilatancy", "largest fraction", "fraction of rolling"},
                eps1_beyond(0.7 * e_max)});
  LessonStory story(std::move(ph));
  story.view_labels = {"β = 0: no rolling resistance",
                       say("β = %g, η = %g: rolling resistance", p.get("beta"), p.get("eta"))};
  // The peak friction angle so far, sin φ = q / (q + 2 σ3) at the largest q; once the lesson
  // has finished, the checks' values (from the runs' macro parameters).
  const double sigma3 = p.get("sigma3_kpa");
  story.line_note = [sigma3](const StoryState& s, size_t line) -> std::string {
    if (s.lesson.finished()) {
      const char* name =
          line == 0 ? "peak friction angle, beta = 0" : "peak friction angle, beta > 0";
      for (const LessonCheck& c : s.lesson.checks())
        if (c.name == name) return say("φ = %.1f°", c.measured);
    }
    size_t k = 0;
    for (const LessonLine& l : s.plot.lines) {
      if (l.analytic || l.y.empty()) continue;
      if (k++ != line) continue;
      double q = 0;
      for (double y : l.y) q = std::max(q, y);
      return say("φ = %.1f°", std::asin(q / (q + 2 * sigma3)) / kDeg);
    }
    return "";
  };
  return story;
}

}  // namespace

size_t LessonStory::phase_at(const StoryState& s, size_t previous) const {
  if (phases_.empty()) return 0;
  if (s.lesson.finished()) return phases_.size() - 1;
  size_t k = previous;
  while (k + 1 < phases_.size() && phases_[k + 1].begins(s)) ++k;
  return k;
}

bool LessonStory::reached(const std::string& name, size_t phase) const {
  for (size_t k = 0; k < phases_.size(); ++k)
    for (const std::string& c : phases_[k].checks)
      if (name.rfind(c, 0) == 0) return k <= phase;
  return phases_.empty() || phase + 1 >= phases_.size();
}

LessonStory lesson_story(const Lesson& lesson) {
  const std::string n = lesson.name();
  if (n == "one-contact") return one_contact(lesson);
  if (n == "rolling-ball") return rolling_ball(lesson);
  if (n == "incline") return incline(lesson);
  if (n == "sandpile") return sandpile(lesson);
  if (n == "triaxial-rolling") return triaxial_rolling(lesson);
  throw LessonError("lesson '" + n + "' has no story (engine/lessons/lesson_story.cpp)");
}

}  // namespace triax
