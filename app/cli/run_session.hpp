// `triax run`, `series` and `resume`: one test in its folder through app/session
// (RunDirectory, run_test), with what the command line adds: the progress line on stderr.
// (`triax run --movie` renders the run's snapshots after it: run_command.cpp.)
#pragma once
#include <atomic>
#include <string>

#include "app/cli/interrupt_flag.hpp"  // SessionOptions::interrupted
#include "app/session/checkpointing.hpp"
#include "app/session/run_loop.hpp"
#include "engine/triaxial_config.hpp"

namespace triax {

class World;

struct SessionOptions {
  std::string out_dir;
  std::string label;  // prefix of progress lines (e.g. "100 kPa")
  bool quiet = false;
  const std::atomic<bool>* interrupted = nullptr;  // set by SIGINT
  CheckpointPolicy checkpoint;  // DIR/checkpoint.h5 (checkpointing.hpp); also on SIGINT
  // A checkpoint to continue (triax resume): cfg must be its config (the thread count may
  // differ); results.h5 is rebuilt as it was then and the run goes on, bitwise.
  std::string resume_from;
  bool allow_other_engine = false;  // continue a checkpoint of another physics version
};

using SessionResult = RunResult;

// Runs a test built from cfg (or from a prepared world when `prepared` is set) in
// opt.out_dir. Throws std::runtime_error (directory), CheckpointError, ResultsError.
SessionResult run_session(const TriaxConfig& cfg, const SessionOptions& opt,
                          const World* prepared = nullptr);

}  // namespace triax
