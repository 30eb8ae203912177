#include "app/studio/helper_process.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdio>

namespace triax::studio {

std::string self_executable() {
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  return n > 0 ? std::string(exe, static_cast<size_t>(n)) : std::string("/proc/self/exe");
}

void become_helper_process() {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (std::FILE* f = std::fopen("/proc/self/oom_score_adj", "w")) {
    std::fputs("1000", f);
    std::fclose(f);
  }
}

}  // namespace triax::studio
