// The one step loop of a run (`triax run`, `series`, `resume`, every sweep row and
// calibration's kept tests): the test advanced in chunks of steps, its curve points,
// snapshots and fabrics written into its RunDirectory as they come, a checkpoint after each
// chunk when the policy says so and when the stop flag is seen, and the folder finished
// whatever ended the run. What only one caller needs (the CLI's progress line, the movie
// frames of `triax run --movie`, a sweep's live curves) comes in as hooks, so this library
// depends on neither the CLI nor the renderer.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "app/session/checkpointing.hpp"
#include "engine/triaxial_test.hpp"

namespace triax {

class RunDirectory;

struct RunHooks {
  // Each curve point, once results.h5 has it (movie frames, live curves).
  std::function<void(const TriaxialTest&, const CurvePoint&)> on_point;
  // After each chunk of steps, and once more (`last`) when the run has ended.
  std::function<void(const TriaxialTest&, bool last)> on_chunk;
};

struct RunLoopOptions {
  // DIR/checkpoint.h5 by this policy (with a folder only); also when the stop flag is seen.
  CheckpointPolicy checkpoint = CheckpointPolicy{.off = true};
  // Set (SIGINT, a farm's stop): the run stops at the next chunk boundary, after a
  // checkpoint, and its folder is finished with what it recorded.
  const std::atomic<bool>* stop = nullptr;
  int64_t chunk = 200;  // steps between stop checks: short enough to react to Ctrl-C
};

struct RunResult {
  TestSummary summary;
  bool completed = false;
  bool simulation_failed = false;  // a SimulationError ended it (error is its message)
  bool stopped = false;            // the stop flag ended it
  std::string error;               // why it did not complete
  uint64_t state_hash = 0;         // of the final state (engine/state_hash.hpp)
  int checkpoints = 0;             // written by this run
};

// Runs `test` to its end (or until stopped or failed) writing into `dir`, which it
// finishes; without a folder (nullptr) nothing is written and no checkpoint taken.
// Errors other than SimulationError (results.h5 cannot be written) are thrown.
RunResult run_test(TriaxialTest& test, RunDirectory* dir, const RunLoopOptions& opt,
                   const RunHooks& hooks = {});

}  // namespace triax
