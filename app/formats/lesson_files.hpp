// The lessons' files at the app edge: presets with their captions (assets/lessons/NAME.toml,
// editable by a teacher) and a lesson's outputs (lesson.json with parameters and checks,
// curve.csv with its curve).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "engine/lessons/lesson.hpp"

namespace triax {

struct LessonPreset {
  std::string path;     // where it was read from ("" for the built-in defaults)
  std::string title;    // overrides LessonInfo::title when set
  std::string caption;  // a few sentences: what to look at, and why
  std::vector<std::pair<std::string, double>> values;  // [parameters] key = value
};

// The directory of the presets: `dir` if not empty, else assets/lessons beside the
// executable's build tree or in the source tree it was built from; "" if none is found.
std::string find_lessons_dir(const std::string& dir = "");
// Reads DIR/NAME.toml; a missing file gives an empty preset (the built-in defaults).
// Throws ConfigError for bad TOML (naming the file, the line and the key).
LessonPreset load_lesson_preset(const std::string& dir, const std::string& name);
// Applies the preset's values, then the "key=value" overrides. Throws LessonError or
// ConfigError naming the key, the value and the range.
LessonParameters lesson_parameters(const LessonInfo& info, const LessonPreset& preset,
                                   const std::vector<std::string>& overrides);

struct LessonRunInfo {
  double wall_seconds = 0;
  int64_t steps = 0;
  double simulated_seconds = 0;
  bool completed = true;
  std::string movie;  // path, if one was written
};
// DIR/lesson.json: name, title, caption, parameters, checks (name, measured, expected,
// tolerance, relation, unit, note, pass), all_pass, run information.
void write_lesson_json(const std::string& path, const Lesson& lesson, const LessonInfo& info,
                       const LessonPreset& preset, const LessonRunInfo& run);
void write_lesson_csv(const std::string& path, const LessonTable& table);

}  // namespace triax
