#include "render/movie_writer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace triax::render {
namespace fs = std::filesystem;

std::optional<std::string> find_executable(const std::string& name) {
  if (name.empty()) return std::nullopt;
  const auto runnable = [](const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos) {
    if (runnable(name)) return name;
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (runnable(candidate)) return candidate;
  }
  return std::nullopt;
}

namespace {

// Writes everything, with SIGPIPE blocked on this thread: a dead reader gives EPIPE (and
// the pending signal is consumed) instead of killing the process.
bool write_all(int fd, const uint8_t* data, size_t n, int& err) {
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  bool ok = true;
  err = 0;
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      err = errno;
      ok = false;
      break;
    }
    data += w;
    n -= static_cast<size_t>(w);
  }
  if (err == EPIPE) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

void ensure_writable_dir(const fs::path& dir, const std::string& what) {
  std::error_code ec;
  if (!dir.empty() && !fs::exists(dir, ec)) fs::create_directories(dir, ec);
  const fs::path d = dir.empty() ? fs::path(".") : dir;
  if (ec || !fs::is_directory(d)) {
    throw RenderError("cannot create the directory " + d.string() + " for " + what +
                      (ec ? ": " + ec.message() : ""));
  }
  if (::access(d.c_str(), W_OK) != 0) {
    throw RenderError("the directory " + d.string() + " is not writable (for " + what + ")");
  }
}

}  // namespace

MovieWriter::MovieWriter(const MovieOptions& options) : options_(options) {
  if (options_.path.empty()) throw RenderError("movie: no output path");
  if (options_.width <= 0 || options_.height <= 0 || options_.fps <= 0) {
    throw RenderError("movie: width, height and fps must be positive");
  }
  const std::optional<std::string> exe = find_executable(options_.ffmpeg);
  if (!exe) {
    throw RenderError("movie: '" + options_.ffmpeg +
                      "' was not found on PATH; install ffmpeg (apt-get install ffmpeg) or "
                      "render PNG frames only");
  }
  const fs::path out(options_.path);
  if (fs::is_directory(out)) throw RenderError("movie: " + options_.path + " is a directory");
  ensure_writable_dir(out.parent_path(), "the movie " + options_.path);

  // ffmpeg's messages go to a temporary log, read back only if it fails.
  std::string tmpl = (fs::temp_directory_path() / "triax-ffmpeg-XXXXXX").string();
  const int log_fd = ::mkostemp(tmpl.data(), O_CLOEXEC);
  if (log_fd < 0) throw RenderError("movie: cannot create a temporary log file");
  log_path_ = tmpl;

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    ::close(log_fd);
    throw RenderError(std::string("movie: pipe failed: ") + std::strerror(errno));
  }
  const std::string size = std::to_string(options_.width) + "x" + std::to_string(options_.height);
  // yuv420p needs even sizes: pad odd ones by a pixel rather than refuse them.
  std::string filter = "vflip";
  if (options_.width % 2 || options_.height % 2) filter += ",pad=ceil(iw/2)*2:ceil(ih/2)*2";
  std::vector<std::string> args = {*exe,
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgba",
                                   "-s",
                                   size,
                                   "-r",
                                   std::to_string(options_.fps),
                                   "-i",
                                   "-",
                                   "-vf",
                                   filter,
                                   "-c:v",
                                   "libx264",
                                   "-preset",
                                   options_.preset,
                                   "-crf",
                                   std::to_string(options_.crf),
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-movflags",
                                   "+faststart",
                                   options_.path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe->c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  ::close(log_fd);
  if (rc != 0) {
    ::close(fds[1]);
    ::unlink(log_path_.c_str());
    throw RenderError("movie: cannot start " + *exe + ": " + std::strerror(rc));
  }
  pid_ = pid;
  pipe_fd_ = fds[1];
}

MovieWriter::~MovieWriter() {
  try {
    finish();
  } catch (...) {
    // Destructors stay quiet; callers who care call finish().
  }
}

std::string MovieWriter::log_tail() const {
  std::ifstream in(log_path_);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  if (s.size() > 600) s = "..." + s.substr(s.size() - 600);
  return s;
}

int MovieWriter::wait_child() {
  if (pid_ < 0) return 0;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

void MovieWriter::add_frame(const Image& frame) {
  if (finished_) throw RenderError("movie: add_frame after finish");
  if (frame.width != options_.width || frame.height != options_.height) {
    throw RenderError("movie: frame is " + std::to_string(frame.width) + "x" +
                      std::to_string(frame.height) + ", the movie " +
                      std::to_string(options_.width) + "x" + std::to_string(options_.height));
  }
  // The vflip filter expects GL's bottom-up rows.
  const Image flipped = frame.bottom_up ? Image{} : frame.flipped();
  const Image& src = frame.bottom_up ? frame : flipped;
  int err = 0;
  if (!write_all(pipe_fd_, src.rgba.data(), src.rgba.size(), err)) {
    ::close(pipe_fd_);
    pipe_fd_ = -1;
    const int code = wait_child();
    finished_ = true;
    const std::string log = log_tail();
    ::unlink(log_path_.c_str());
    throw RenderError("movie: ffmpeg stopped (exit " + std::to_string(code) + ") after " +
                      std::to_string(frames_) + " frames" + (log.empty() ? "" : ": " + log));
  }
  ++frames_;
}

void MovieWriter::finish() {
  if (finished_) return;
  finished_ = true;
  if (pipe_fd_ >= 0) ::close(pipe_fd_);
  pipe_fd_ = -1;
  const int code = wait_child();
  const std::string log = log_tail();
  ::unlink(log_path_.c_str());
  if (code != 0) {
    throw RenderError("movie: ffmpeg failed writing " + options_.path + " (exit " +
                      std::to_string(code) + ")" + (log.empty() ? "" : ": " + log));
  }
  if (frames_ == 0) throw RenderError("movie: no frames were written to " + options_.path);
}

}  // namespace triax::render
