// Records RGBA frames to an H.264 mp4 by piping them to the ffmpeg CLI (yuv420p,
// faststart). GL rows come bottom-up; ffmpeg flips them (-vf vflip).
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace triax::studio {

class MovieRecorder {
 public:
  MovieRecorder() = default;
  ~MovieRecorder();
  MovieRecorder(const MovieRecorder&) = delete;
  MovieRecorder& operator=(const MovieRecorder&) = delete;

  // Size is fixed for the whole movie (even numbers: yuv420p needs them). Returns false
  // with `error` set if ffmpeg cannot be started.
  bool open(const std::string& path, int width, int height, int fps, std::string* error);
  // Bottom-up RGBA rows of exactly width x height.
  bool write(const std::vector<uint8_t>& rgba);
  // Closes the pipe and waits for ffmpeg; returns its success.
  bool close();
  bool recording() const { return pipe_ != nullptr; }
  int width() const { return width_; }
  int height() const { return height_; }
  int64_t frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  FILE* pipe_ = nullptr;
  int width_ = 0, height_ = 0;
  int64_t frames_ = 0;
  std::string path_;
};

}  // namespace triax::studio
