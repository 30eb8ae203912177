// One triaxial test run to completion with its outputs: results.h5 (curve appended as it
// goes, snapshots, fabric, summary), curve.csv, summary.json, optional movie frames, and
// progress on stderr. Shared by `triax run` and `triax series`.
#pragma once
#include <atomic>
#include <string>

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
};

struct SessionResult {
  TestSummary summary;
  bool completed = false;
  std::string error;  // why it did not complete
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
