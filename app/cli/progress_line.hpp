// Rate-limited progress lines on stderr: stage, % of strain, steps/s, ETA.
#pragma once
#include <chrono>
#include <string>

#include "engine/triaxial_test.hpp"

namespace triax {

class ProgressLine {
 public:
  explicit ProgressLine(std::string label, bool quiet = false);
  // Prints at most once per `interval` seconds (always when `force`).
  void update(const TriaxialTest& test, bool force = false);
  void finish(const std::string& text);

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  bool quiet_;
  Clock::time_point start_, last_print_, stage_start_;
  int64_t last_step_ = 0;
  Stage last_stage_ = Stage::Generation;
  double stage_fraction0_ = 0;
};

}  // namespace triax
