// Ctrl-C for the commands that run tests: the first SIGINT/SIGTERM sets a flag, so that
// runs stop at a step boundary and still write what they recorded.
#pragma once
#include <atomic>

namespace triax {

// Installs the handler (once is enough; again is harmless) and returns the flag.
const std::atomic<bool>& install_interrupt_flag();

}  // namespace triax
