#include "app/studio/movie_recorder.hpp"

#include <csignal>
#include <cstdlib>

namespace triax::studio {

namespace {
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

MovieRecorder::~MovieRecorder() {
  close();
}

bool MovieRecorder::open(const std::string& path, int width, int height, int fps,
                         std::string* error) {
  close();
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    if (error) *error = "ffmpeg is not installed (needed to record movies)";
    return false;
  }
  width_ = width & ~1;
  height_ = height & ~1;
  if (width_ < 2 || height_ < 2) {
    if (error) *error = "the 3D view is too small to record";
    return false;
  }
  const std::string cmd = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
                          std::to_string(width_) + "x" + std::to_string(height_) + " -r " +
                          std::to_string(fps) +
                          " -i - -vf vflip -c:v libx264 -preset veryfast -crf 20 "
                          "-pix_fmt yuv420p -movflags +faststart " +
                          shell_quote(path);
  // A dying ffmpeg must not kill the studio with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  pipe_ = popen(cmd.c_str(), "w");
  if (!pipe_) {
    if (error) *error = "cannot start ffmpeg";
    return false;
  }
  path_ = path;
  frames_ = 0;
  return true;
}

bool MovieRecorder::write(const std::vector<uint8_t>& rgba) {
  if (!pipe_) return false;
  const size_t bytes = static_cast<size_t>(width_) * static_cast<size_t>(height_) * 4;
  if (rgba.size() != bytes) return false;
  if (std::fwrite(rgba.data(), 1, bytes, pipe_) != bytes) {
    close();
    return false;
  }
  ++frames_;
  return true;
}

bool MovieRecorder::close() {
  if (!pipe_) return false;
  const int rc = pclose(pipe_);
  pipe_ = nullptr;
  return rc == 0;
}

}  // namespace triax::studio
