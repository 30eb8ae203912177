// Errors the engine reports to its callers (never silently produced results).
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace triax {

// A run that cannot go on: blow-up (NaN/Inf, runaway velocity) or a stage that cannot
// reach its target. The message names the step, the particle and a hint.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(const std::string& what, int64_t step, int64_t particle)
      : std::runtime_error(what), step_(step), particle_(particle) {}
  int64_t step() const { return step_; }
  int64_t particle() const { return particle_; }  // stable id, -1 if none

 private:
  int64_t step_;
  int64_t particle_;
};

}  // namespace triax
