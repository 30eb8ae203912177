#include "app/cli/interrupt_flag.hpp"

#include <csignal>

namespace triax {

namespace {
std::atomic<bool> g_interrupted{false};  // written only by the signal handler
extern "C" void on_signal(int) {
  g_interrupted.store(true);
}
}  // namespace

const std::atomic<bool>& install_interrupt_flag() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  return g_interrupted;
}

}  // namespace triax
