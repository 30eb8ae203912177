// H.264 movies through the ffmpeg command-line tool: raw RGBA frames are piped to its
// standard input (libx264, yuv420p so every player takes it, +faststart for streaming).
#pragma once
#include <optional>
#include <string>

#include "render/image.hpp"

namespace triax::render {

struct MovieOptions {
  std::string path;  // e.g. out/movie.mp4; its directory is created if missing
  int width = 1280, height = 720;
  int fps = 30;
  int crf = 20;
  std::string preset = "veryfast";
  std::string ffmpeg = "ffmpeg";  // a name looked up on PATH, or a path
};

// Full path of an executable found on PATH (or `name` itself when it holds a '/' and is
// executable); nullopt when there is none.
std::optional<std::string> find_executable(const std::string& name);

class MovieWriter {
 public:
  // Checks ffmpeg and the output directory, then starts ffmpeg; throws RenderError with a
  // clear message when either is missing or unusable.
  explicit MovieWriter(const MovieOptions& options);
  ~MovieWriter();  // finishes quietly if finish() was not called
  MovieWriter(const MovieWriter&) = delete;
  MovieWriter& operator=(const MovieWriter&) = delete;

  // Sends one frame (must be width x height). Throws RenderError if ffmpeg has stopped;
  // a closed pipe never raises SIGPIPE in the caller.
  void add_frame(const Image& frame);
  // Closes the pipe and waits for ffmpeg; throws RenderError with ffmpeg's own message
  // when it failed. Idempotent.
  void finish();
  size_t frames() const { return frames_; }
  const std::string& path() const { return options_.path; }

 private:
  std::string log_tail() const;
  int wait_child();
  MovieOptions options_;
  int pid_ = -1;
  int pipe_fd_ = -1;
  std::string log_path_;
  size_t frames_ = 0;
  bool finished_ = false;
};

}  // namespace triax::render
