#include "app/cli/child_probe.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <exception>

namespace triax {

std::string run_in_child(const std::function<void()>& probe) {
  int fd[2];
  if (pipe(fd) != 0) return std::string("cannot create a pipe: ") + std::strerror(errno);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    close(fd[0]);
    close(fd[1]);
    return std::string("cannot fork: ") + std::strerror(errno);
  }
  if (pid == 0) {
    close(fd[0]);
    int code = 0;
    std::string why;
    try {
      probe();
    } catch (const std::exception& e) {
      why = e.what();
      code = 2;
    } catch (...) {
      why = "unknown error";
      code = 2;
    }
    if (!why.empty()) (void)!write(fd[1], why.data(), why.size());
    close(fd[1]);
    _exit(code);  // no destructors or atexit handlers of the parent's state
  }
  close(fd[1]);
  std::string why;
  char buf[512];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    why.append(buf, static_cast<size_t>(n));
  }
  close(fd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status))
    return "damaged: the HDF5 library crashed reading it (signal " +
           std::to_string(WTERMSIG(status)) + ", " + strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  return why.empty() ? "the check failed (exit " + std::to_string(WEXITSTATUS(status)) + ")" : why;
}

}  // namespace triax
