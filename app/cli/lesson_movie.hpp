// A lesson movie that is the lesson page (`triax lesson NAME --movie`), composed like
// `triax render --with-plots`: the title on top; the 3-D view on the left (two views side by
// side, in step, for a lesson with two scenes: triaxial-rolling's beta = 0 and beta > 0);
// on the right the lesson's plot with its closed form dashed and a marker at the tip of the
// engine's curve, and under it the checks, each with its measured and expected values from
// the moment the story reaches it; at the bottom the caption of the story's phase
// (engine/lessons/lesson_story.hpp, at most three lines). Frames are composed while the
// lesson runs (the caller steps it); the last one is held so that the checks can be read.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/lessons/lesson.hpp"
#include "engine/lessons/lesson_story.hpp"
#include "render/image.hpp"

namespace triax {

struct LessonMovieOptions {
  std::string path;       // the H.264 movie (ffmpeg)
  std::string still_png;  // optional: the last frame as a PNG (the set's index.html)
  std::string title;      // one line on top
  std::string color_mode = "radius";
  std::string theme = "dark";  // dark | light
  int width = 1280, height = 720, fps = 30;
  double hold_s = 2.0;  // the last frame repeated (the checks to read)
};

// "WIDTHxHEIGHT", each even (yuv420p), width 320..3840, height 240..2160; nullopt otherwise.
std::optional<std::pair<int, int>> parse_movie_size(const std::string& text);
inline constexpr const char* kMovieSizeRange = "WIDTHxHEIGHT, even, 320..3840 x 240..2160";

class LessonMovie {
 public:
  // Starts ffmpeg and the off-screen GL context; throws RenderError (no ffmpeg, no GL, an
  // unwritable path) or std::invalid_argument (an unknown theme or colour mode).
  LessonMovie(const Lesson& lesson, LessonMovieOptions options);
  ~LessonMovie();
  LessonMovie(const LessonMovie&) = delete;
  LessonMovie& operator=(const LessonMovie&) = delete;

  // One frame of the lesson as it is now.
  void add(const Lesson& lesson);
  // The final frame, held hold_s; the still; the movie closed (throws RenderError).
  void finish(const Lesson& lesson);

  size_t frames() const;  // written so far
  // The captions the movie showed, in order (the set's index.html lists them).
  std::vector<std::string> captions_shown() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace triax
