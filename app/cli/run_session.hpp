// One triaxial test run to completion with its outputs: results.h5 (curve appended as it
// goes, snapshots, fabric, summary), curve.csv, summary.json, optional movie frames, and
// progress on stderr. Shared by `triax run` and `triax series`.
#pragma once
#include <atomic>
#include <string>

#include "app/studies/checkpointing.hpp"
#include "engine/triaxial_config.hpp"
#include "engine/triaxial_test.hpp"

namespace triax {

class World;

struct SessionOptions {
  std::string out_dir;
  std::string movie;  // empty: no movie
  std::string label;  // prefix of progress lines (e.g. "100 kPa")
  bool quiet = false;
  const std::atomic<bool>* interrupted = nullptr;  // set by SIGINT
  CheckpointPolicy checkpoint;  // DIR/checkpoint.h5 (checkpointing.hpp); also on SIGINT
  // A checkpoint to continue (triax resume): cfg must be its config (the thread count may
  // differ); results.h5 is rebuilt as it was then and the run goes on, bitwise.
  std::string resume_from;
  bool allow_other_engine = false;  // continue a checkpoint of another physics version
};

struct SessionResult {
  TestSummary summary;
  bool completed = false;
  std::string error;        // why it did not complete
  uint64_t state_hash = 0;  // of the final state (engine/state_hash.hpp)
  int checkpoints = 0;      // checkpoints written
};

// Runs a test built from cfg (or from a prepared world when `prepared` is set).
SessionResult run_session(const TriaxConfig& cfg, const SessionOptions& opt,
                          const World* prepared = nullptr);

// Creates the directory (and parents) and checks that it is writable; throws
// std::runtime_error with a clear message.
void ensure_output_dir(const std::string& dir);

// Installs a SIGINT/SIGTERM handler that sets the returned flag (first signal), so runs
// stop at a step boundary and still write what they recorded.
const std::atomic<bool>& install_interrupt_flag();

}  // namespace triax
