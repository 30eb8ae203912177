// What the studio's helper processes (replay_source.hpp, probe_process.hpp) share: the
// studio's own executable to start again, and the set-up a helper does first.
#pragma once
#include <string>

namespace triax::studio {

// The path of this executable (its real name, for ps and messages), or /proc/self/exe.
std::string self_executable();

// In a helper, first: it ends with the studio (even in the middle of a long read), and the
// kernel's out-of-memory killer picks it before the studio should a crafted file make
// libhdf5 allocate without end.
void become_helper_process();

}  // namespace triax::studio
