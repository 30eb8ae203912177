// The story a lesson movie tells: per lesson, its phases in order, each with the condition
// where it begins, a caption of at most three lines with this lesson's own numbers (its
// parameters and closed forms), and the checks that are reached in it (their measured and
// expected values appear from then on). The conditions read the lesson's public state only
// (its plot, table, snapshot stage, time), so the drivers need no hook for them. Lesson data,
// no I/O: the movie (app/cli/lesson_movie.hpp) and the studio read it alike.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "engine/lessons/lesson.hpp"

namespace triax {

// What a phase's condition looks at: the lesson and what the caller already read off it
// for this frame (reading a snapshot or a plot costs a copy of the state).
struct StoryState {
  const Lesson& lesson;
  const Snapshot& snapshot;  // lesson.snapshot()
  const LessonPlot& plot;    // lesson.plot()
};

struct StoryPhase {
  std::string caption;              // at most three lines of about 90 characters
  std::vector<std::string> checks;  // names (or their beginnings) of the checks reached here
  std::function<bool(const StoryState&)> begins;  // true once the lesson is in this phase
};

class LessonStory {
 public:
  LessonStory() = default;
  explicit LessonStory(std::vector<StoryPhase> phases) : phases_(std::move(phases)) {}
  const std::vector<StoryPhase>& phases() const { return phases_; }
  // Above each of the lesson's views() when it has more than one ("beta = 0", ...).
  std::vector<std::string> view_labels;
  // Written beside the tip of the plot's measured line number `line` (the triaxial's peak
  // friction angle beside each q-eps1 curve); empty: nothing.
  std::function<std::string(const StoryState&, size_t line)> line_note;
  // The phase the lesson is in now: from `previous` on, the last consecutive phase whose
  // condition holds (phases only advance). finished lessons are in the last phase.
  size_t phase_at(const StoryState& s, size_t previous) const;
  // Whether the check named `name` is reached by phase `phase`. A check that no phase names
  // is reached in the last one (every check shows by the end).
  bool reached(const std::string& name, size_t phase) const;

 private:
  std::vector<StoryPhase> phases_;
};

// The story of this lesson, with its parameters' numbers (the closed forms' values are the
// expected values of its checks). Throws LessonError for a lesson without a story.
LessonStory lesson_story(const Lesson& lesson);

}  // namespace triax
