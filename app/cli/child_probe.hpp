// Runs a reading probe in a forked child process, so that a library crash on a damaged or
// crafted file (libhdf5 1.10.8 has known ones) ends the child, not the command.
#pragma once
#include <functional>
#include <string>

namespace triax {

// Empty when `probe` returned normally in the child; otherwise why it did not: the
// exception's message, or the signal that ended the child. Call it before starting threads.
std::string run_in_child(const std::function<void()>& probe);

}  // namespace triax
