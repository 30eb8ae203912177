// The lesson set a teacher opens (`triax lesson --all --movies DIR`): DIR/index.html shows
// each lesson's movie (<video> with a relative link), its still frame, its captions and its
// checks (measured, expected, pass) as its DIR/NAME/lesson.json has them. A static page:
// it opens from the disk in a browser, no server.
#pragma once
#include <string>
#include <vector>

namespace triax {

struct LessonSetEntry {
  std::string name;                   // the lesson, and DIR/NAME/lesson.json
  std::string movie, still;           // file names relative to DIR ("" if none)
  std::vector<std::string> captions;  // the movie's captions, phase by phase
  double seconds = 0;                 // to make it (lesson + movie), wall clock
  int exit_code = 0;                  // of the lesson (0 passed, 4 a check failed, ...)
};

// Writes DIR/index.html from the entries and their lesson.json files; throws
// std::runtime_error naming a file it cannot read or write.
void write_lesson_index(const std::string& dir, const std::vector<LessonSetEntry>& entries);

}  // namespace triax
