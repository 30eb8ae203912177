// Sample preparation by radius expansion (paper §8.1): radii drawn from a truncated
// Weibull distribution, placed at random without overlap at a low solid fraction, then
// grown together (frictionless, damped dynamics between growth increments) until the
// target porosity; radii are reduced only at the very end to remove remaining overlaps.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "engine/packing_io.hpp"
#include "engine/triaxial_config.hpp"

namespace triax {

// Deterministic, platform-independent random numbers (splitmix64 -> xoshiro256**).
class Rng {
 public:
  explicit Rng(uint64_t seed);
  uint64_t next();
  double uniform();  // [0, 1)
 private:
  uint64_t s_[4];
};

// Radii from Weibull(shape, scale) truncated to [r_min, r_max] (inverse CDF).
std::vector<double> weibull_radii(const SampleConfig& c, Rng& rng);

// Random sequential placement of the given radii in the box without overlap (largest
// first). Throws SimulationError if it cannot place them.
Packing place_without_overlap(const std::vector<double>& radii, const Vec3& lo, const Vec3& hi,
                              Rng& rng);

}  // namespace triax
