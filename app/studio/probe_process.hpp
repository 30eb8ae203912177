// Runs a reading probe of an untrusted file in a helper process (this executable again,
// started with posix_spawn: the studio has threads, so no bare fork), so that a crash of
// libhdf5 on a damaged or crafted file ends the helper, not a session with kept runs.
// Used before the studio opens a checkpoint in its own process (Continue from checkpoint):
// the same binary and library reading the same bytes, so a file the helper read to the end
// without a crash reads the same way here (replays go further: replay_source.hpp keeps all
// their reads in the helper).
#pragma once
#include <string>
#include <vector>

namespace triax::studio {

// The hidden helper mode: `triax-studio --probe-checkpoint PATH` reads the checkpoint
// completely (state, config, the results.h5 beside it) and exits 0, or prints why not on
// stderr and exits 2.
inline constexpr const char* kProbeCheckpointFlag = "--probe-checkpoint";
int probe_checkpoint_main(int argc, char** argv);

struct ProbeResult {
  bool ok = false;
  std::string message;  // the helper's stderr (its reason), or how it ended (signal, timeout)
};

// Starts `/proc/self/exe ARGS...` and waits for it, at most `timeout_s` seconds (then it is
// killed and the probe fails). Test hook: TRIAX_PROBE_HELPER_CRASH=1 in the environment
// makes the helper abort before reading, as a library crash would.
ProbeResult run_probe_process(const std::vector<std::string>& args, double timeout_s);

}  // namespace triax::studio
