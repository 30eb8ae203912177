// Leapfrog with Cundall's local damping for a range of particles, from the resultants of
// the step: the per-particle loop the compiler vectorises, compiled once per instruction
// set (isa.hpp) like the force pass, with the same guarantee: every level and every thread
// count give the same bits. Plain arrays of doubles, for the reason in contact_kernel.hpp.
#pragma once
#include <cstdint>

#include "engine/isa.hpp"

namespace triax {

struct IntegrationArgs {
  double* x;            // positions, 3 per slot
  double* v;            // velocities (half step), 3 per slot
  double* w;            // angular velocities (half step), 3 per slot
  double* q;            // orientations, 4 per slot: x, y, z, w (Eigen's coefficient order)
  const double* f;      // resultant force of the step, 3 per slot (without gravity)
  const double* t;      // resultant torque, 3 per slot
  const double* x0;     // positions at the last neighbour-list rebuild
  const double* inv_m;  // 1 / mass
  const double* inv_i;  // 1 / moment of inertia
  const double* r;      // radii
  double dt, damping;
  double g[3];  // gravity (m/s^2)
  bool gravity;
};

struct IntegrationResult {
  double max_disp2 = 0;   // largest squared displacement since the rebuild
  bool blown_up = false;  // a particle moved over half its radius in a step, or is not a number
};

// Integrates slots [s0, s1).
using IntegrationKernel = IntegrationResult (*)(const IntegrationArgs& a, int64_t s0, int64_t s1);
IntegrationKernel integration_kernel(Isa isa);  // falls back to the baseline if unsupported

}  // namespace triax
