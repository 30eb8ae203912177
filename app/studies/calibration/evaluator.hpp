// What the calibration needs from an evaluation back end: "run this batch of complete test
// configs, give me each one's summary (and curve)". The sweep farm (farm.hpp: local J tests
// at once, or MPI ranks) plugs in through farm_evaluator.hpp; tests or other back ends can
// implement it directly.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/curve.hpp"
#include "engine/triaxial_config.hpp"
#include "engine/triaxial_test.hpp"

namespace triax::studies {

struct EvalJob {
  int64_t id = 0;
  TriaxConfig config;  // complete and validated
  std::string label;   // for messages
  bool keep_curve = false;
};

struct EvalResult {
  int64_t id = 0;
  bool ok = false;      // the test reached its end
  std::string error;    // why not
  TestSummary summary;  // NaN measures where the test did not get that far
  std::vector<CurvePoint> curve;
  double wall_seconds = 0;
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Runs every job; `on_done` is called once per job as it finishes (serialised, on any
  // thread). Returns the results in the order of `jobs`. Jobs not started because `stop`
  // was set come back with ok = false and error "not started".
  virtual std::vector<EvalResult> evaluate(
      const std::vector<EvalJob>& jobs, const std::function<void(const EvalResult&)>& on_done) = 0;
  virtual int workers() const = 0;
  virtual std::string describe() const = 0;
};

}  // namespace triax::studies
