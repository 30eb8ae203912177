#include "app/studio/probe_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "app/studio/helper_process.hpp"
#include "app/studio/saved_state.hpp"

extern char** environ;

namespace triax::studio {

int probe_checkpoint_main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "triax-studio: %s PATH (used by the studio itself)\n",
                 kProbeCheckpointFlag);
    return 2;
  }
  become_helper_process();
  if (const char* c = std::getenv("TRIAX_PROBE_HELPER_CRASH"); c && std::string(c) == "1")
    std::abort();
  try {
    (void)load_checkpoint(argv[2], 1, nullptr);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s", e.what());
    return 2;
  }
}

ProbeResult run_probe_process(const std::vector<std::string>& args, double timeout_s) {
  ProbeResult r;
  int err[2];
  if (pipe2(err, O_CLOEXEC) != 0) {
    r.message = std::string("cannot start the checkpoint probe: ") + std::strerror(errno);
    return r;
  }
  std::vector<std::string> a{self_executable()};
  a.insert(a.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, err[1], STDERR_FILENO);
  posix_spawn_file_actions_adddup2(&fa, err[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclosefrom_np(&fa, 3);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(err[1]);
  if (rc != 0) {
    close(err[0]);
    r.message = std::string("cannot start the checkpoint probe: ") + std::strerror(rc);
    return r;
  }
  // Read its message until it closes the pipe (it exits) or the time is up.
  std::string text;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  bool timed_out = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          until - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{err[0], POLLIN, 0};
    const int pr = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (pr < 0 && errno == EINTR) continue;
    if (pr <= 0) continue;
    char buf[4096];
    const ssize_t got = read(err[0], buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    if (text.size() < 64 * 1024) text.append(buf, static_cast<size_t>(got));
  }
  close(err[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (timed_out) {
    r.message = "the checkpoint reader did not finish in " +
                std::to_string(static_cast<int>(timeout_s)) + " s: refused";
  } else if (WIFSIGNALED(status)) {
    r.message = std::string("the checkpoint reader crashed on it (signal ") +
                std::to_string(WTERMSIG(status)) + ", " + strsignal(WTERMSIG(status)) +
                "): refused, nothing was loaded";
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    r.ok = true;
  } else {
    r.message = text.empty()
                    ? "the checkpoint reader failed (exit " +
                          std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")"
                    : text;
  }
  return r;
}

}  // namespace triax::studio
