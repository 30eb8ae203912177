// Checkpoints of a running session (`triax run --checkpoint-every`) and continuing one
// (`triax resume`, `series --resume`): when to write DIR/checkpoint.h5, what goes in it
// besides the engine's state (the results.h5 snapshots written so far), and reading one
// back. A resumed session's results.h5 is rebuilt by RunDirectory::resume
// (run_directory.hpp), so that the finished files are those of the uninterrupted run.
#pragma once
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "engine/state_archive.hpp"
#include "engine/triaxial_config.hpp"
#include "engine/triaxial_test.hpp"

namespace triax {

struct CheckpointPolicy {
  // Wall seconds between checkpoints. The default (60 s) also keeps a checkpoint's cost
  // under 2 % of the run (the interval grows to 50 times the last write's time), so runs
  // shorter than a minute write none.
  double every_seconds = 60;
  bool adaptive = true;     // the 2 % rule (off when the user chose the interval)
  double every_strain = 0;  // > 0: every this much axial strain in shear instead
  bool off = false;
};
// "30s", "5min", "1h", "0.5%" (axial strain), "off" or "0"; throws std::invalid_argument
// with a message naming the value.
CheckpointPolicy parse_checkpoint_every(const std::string& text);

// DIR/checkpoint.h5 of the test running in DIR (RunDirectory::create removed an older
// run's); `snapshots`: how many results.h5 holds now.
class Checkpointer {
 public:
  Checkpointer(const CheckpointPolicy& policy, const std::string& dir, const TriaxConfig& cfg);
  // Between chunks: writes DIR/checkpoint.h5 if the policy says it is time.
  void after_chunk(const TriaxialTest& test, size_t snapshots);
  // Writes one now (on SIGINT/SIGTERM), unless checkpoints are off. A failed write is
  // reported on stderr and the run goes on.
  void save(const TriaxialTest& test, size_t snapshots);
  int written() const { return written_; }

 private:
  using Clock = std::chrono::steady_clock;
  CheckpointPolicy policy_;
  std::string path_;
  TriaxConfig cfg_;
  Clock::time_point last_;
  double last_cost_ = 0;  // seconds the last write took
  double next_strain_ = 0;
  bool shear_seen_ = false;
  int written_ = 0;
};

// The one writer of a session's checkpoint (Checkpointer, the studio's Save state): `path`
// (checkpoint_file.hpp's format, atomic, _prev kept) with cfg's TOML (without the thread
// count: any count may resume), the engine state that `state` writes (TriaxialTest::
// save_state, or a copy of it) and the number of results.h5 snapshots written before it.
// Throws CheckpointError.
void write_session_checkpoint(const std::string& path, const TriaxConfig& cfg,
                              const std::function<void(StateWriter&)>& state, size_t snapshots);

// DIR/checkpoint.h5 (or checkpoint_prev.h5 with `previous`).
std::string checkpoint_path(const std::string& dir, bool previous = false);

// The config a checkpoint was written with (reads only its header). Throws
// CheckpointError (format version, not a checkpoint, truncated) or ConfigError.
TriaxConfig checkpoint_config(const std::string& path);

// Checks that `cfg` is the checkpoint's config (all keys but test.threads); throws
// CheckpointError listing the keys that differ.
void check_same_config(const TriaxConfig& cfg, const TriaxConfig& checkpoint_cfg,
                       const std::string& what);

struct ResumePoint {
  std::unique_ptr<TriaxialTest> test;
  size_t snapshots = 0;  // results.h5 snapshots written before the checkpoint
};
// Opens the checkpoint (every dataset checked), checks its engine version and config
// against cfg, and restores the test with cfg's thread count. Throws CheckpointError.
// Another state layout is always refused; another physics version too unless
// allow_other_engine, which continues it, says so on stderr and in the test's notes
// (summary.json, results.h5's /summary).
ResumePoint load_resume_point(const std::string& path, const TriaxConfig& cfg,
                              bool allow_other_engine = false);

}  // namespace triax
