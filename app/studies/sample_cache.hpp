// Prepared samples shared between jobs: the world at the end of generation (radius
// expansion), made once per generation key and copied into each job that needs it, as
// `triax series` does. Two configs share a sample only when generation would give the same
// bits for both: same sample.* keys and the same material except mu_deg and beta (growth
// is frictionless and without rolling resistance), same time-step settings. A job started
// from the shared world continues bit for bit as `triax run` would (TestEvents::
// on_sample_ready). Thread-safe: concurrent requests for one key wait for one preparation.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <list>
#include <memory>
#include <mutex>
#include <string>

#include "engine/triaxial_config.hpp"

namespace triax {
class World;
}

namespace triax::studies {

// The generation key of a config; "" when its sample cannot be shared (a packing file:
// reading it is the preparation).
std::string sample_key(const TriaxConfig& cfg);

class SampleCache {
 public:
  explicit SampleCache(size_t capacity = 4) : capacity_(capacity < 1 ? 1 : capacity) {}

  // The prepared world for cfg, generated on the first request (by the caller's thread).
  // Returns null when cfg cannot share (sample_key empty) or `stop` was set meanwhile.
  // Rethrows the preparation's error (SimulationError: generation jammed) to every caller.
  // `prepare_seconds` gets the generation time when this call prepared it, else 0.
  std::shared_ptr<const World> get(const TriaxConfig& cfg, const std::atomic<bool>* stop,
                                   double* prepare_seconds = nullptr);
  // Whether `key` is ready or being prepared; whether it is ready (schedulers prefer jobs
  // whose sample is ready, then ones that need a new sample over waiting for one).
  bool has(const std::string& key) const;
  bool ready(const std::string& key) const;

 private:
  struct Entry {
    std::string key;
    bool ready = false;
    std::shared_ptr<const World> world;
    std::exception_ptr error;
  };
  size_t capacity_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::list<std::shared_ptr<Entry>> entries_;  // most recently used first
};

// Generates cfg's sample and returns the world at the end of generation (null if stopped).
std::shared_ptr<const World> prepare_sample(const TriaxConfig& cfg, const std::atomic<bool>* stop);

}  // namespace triax::studies
