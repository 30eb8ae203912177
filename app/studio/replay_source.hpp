// A results.h5 read in a helper process, so that no libhdf5 call on an untrusted file runs in
// the studio: libhdf5 1.10.8 has known crashes on crafted files (its SECURITY.md advises a
// sandbox), and a studio with kept runs and a live test must survive them.
//
// The studio starts itself again as `/proc/self/exe --replay-helper FILE` (posix_spawn: the
// studio has threads). The helper opens the file, runs ResultsReader::verify() (every
// dataset's Fletcher-32, every group's digest) and answers requests on a socket pair:
// curve, config, summary, snapshot k, as length-prefixed plain binary (app/studies/wire.hpp).
// Here a worker thread talks to it; everything that comes back is checked (message sizes
// against a limit, array lengths against each other, contact ids against the particle count)
// before the GUI sees it. A crash or kill of the helper, a damaged file (verify()'s message,
// naming the dataset), a reply that does not parse or a helper that does not answer in time
// put the source in the Failed state with a message; the studio then closes the replay.
//
// Test hooks (documented in README.md, studio section), read by the helper only:
//   TRIAX_REPLAY_HELPER_KILL_AFTER=N     the helper SIGKILLs itself on request N+1
//   TRIAX_REPLAY_HELPER_GARBAGE_AFTER=N  the helper answers request N+1 with garbage
// (the opening takes 4 requests: curve, config, summary, snapshot 0).
#pragma once
#include <sys/types.h>

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/curve.hpp"
#include "engine/fabric.hpp"
#include "engine/snapshot.hpp"

namespace triax::studio {

inline constexpr const char* kReplayHelperFlag = "--replay-helper";

// What the helper hands back on opening, validated.
struct ReplayInfo {
  std::vector<CurvePoint> curve;
  std::string config_toml;
  std::optional<double> summary_sigma3;  // Pa, from /summary when the file has one
  size_t snapshots = 0;
  std::shared_ptr<const Snapshot> first;  // snapshot 0 (null when there is none)
  std::shared_ptr<const Fabric> first_fabric;
};

// One snapshot read on request, with its fabric (computed on the worker thread).
struct ReplayFrame {
  size_t index = 0;
  std::shared_ptr<const Snapshot> snapshot;
  std::shared_ptr<const Fabric> fabric;
};

struct ReplaySourceOptions {
  // argv of the helper before the file's path; empty: this executable + kReplayHelperFlag.
  std::vector<std::string> helper;
  double open_timeout_s = 120;    // opening verifies every dataset: large files take a while
  double request_timeout_s = 30;  // one snapshot
  uint64_t max_message_bytes = uint64_t{2} << 30;  // larger replies are refused as garbage
};

class ReplaySource {
 public:
  enum class State { Opening, Ready, Failed };

  // Starts the helper and the worker thread; never throws (a failed start is State::Failed).
  ReplaySource(std::string path, ReplaySourceOptions options = {});
  ~ReplaySource();  // kills the helper if it still runs, joins the worker, reaps the child
  ReplaySource(const ReplaySource&) = delete;
  ReplaySource& operator=(const ReplaySource&) = delete;

  const std::string& path() const { return path_; }
  State state() const;
  std::string error() const;                       // why, when Failed
  std::shared_ptr<const ReplayInfo> info() const;  // set once Ready
  pid_t helper_pid() const;                        // -1 when none was started
  int requests_answered() const;

  // Asks for snapshot k (k < info()->snapshots); a newer request replaces one not yet sent.
  void request_snapshot(size_t k);
  // The last snapshot read since the previous call, if any.
  std::optional<ReplayFrame> take_frame();
  bool snapshot_pending() const;  // a request not yet answered

  // Blocks until the state is no longer Opening and no snapshot is pending, or `seconds`
  // pass (tests and the scripted mode; the GUI polls instead). True when settled.
  bool wait_settled(double seconds) const;

 private:
  void run();
  void fail(const std::string& why);
  std::string child_end_reason();

  std::string path_;
  ReplaySourceOptions opt_;
  int fd_ = -1;     // our end of the socket pair (worker thread only, after the start)
  pid_t pid_ = -1;  // guarded by m_ once the worker runs
  bool reaped_ = false;
  bool stop_ = false;
  State state_ = State::Opening;
  std::string error_;
  std::shared_ptr<const ReplayInfo> info_;
  std::optional<size_t> wanted_;  // next snapshot to ask for
  bool in_flight_ = false;
  std::optional<ReplayFrame> frame_;
  int answered_ = 0;
  mutable std::mutex m_;
  mutable std::condition_variable cv_;
  std::thread worker_;
};

const char* replay_state_name(ReplaySource::State s);

// A snapshot as the helper sends it, and read back with every check the studio makes (throws
// std::runtime_error on anything inconsistent: lengths, contact ids, radii, wall codes).
std::vector<char> encode_replay_snapshot(const Snapshot& s);
Snapshot decode_replay_snapshot(std::vector<char> bytes);

// The helper's side: opens and verifies `path`, then serves requests read from `in_fd` on
// `out_fd` until end of file. Returns the process exit code (0, or 2 when the file is refused).
int run_replay_helper(const std::string& path, int in_fd, int out_fd);

// The studio's entry for the hidden helper mode: argv = {exe, kReplayHelperFlag, FILE}.
// Serves on stdin/stdout (stdout is moved away first so that stray prints cannot mix in).
int replay_helper_main(int argc, char** argv);

}  // namespace triax::studio
