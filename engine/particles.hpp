// Particle state as structure-of-arrays, indexed by slot. The engine reorders slots along
// its cell grid when it rebuilds the neighbour list (memory locality); `id` keeps each
// particle's stable identity for snapshots and history.
#pragma once
#include <cstdint>
#include <vector>

#include "engine/vec.hpp"

namespace triax {

class ThreadPool;

struct Particles {
  // hot: read or written every step
  std::vector<Vec3> x;        // position (m)
  std::vector<Vec3> v;        // velocity (m/s), at the half step
  std::vector<Vec3> w;        // angular velocity (rad/s), at the half step
  std::vector<Vec3> f;        // resultant force of the step (N)
  std::vector<Vec3> t;        // resultant torque of the step (N m)
  std::vector<Quat> q;        // orientation
  std::vector<double> r;      // radius (m)
  std::vector<double> inv_m;  // 1 / mass
  std::vector<double> inv_i;  // 1 / moment of inertia (sphere: 2/5 m r^2)
  std::vector<double> kn;     // normal stiffness modulus (Pa)
  std::vector<double> ks;     // shear stiffness modulus (Pa)
  // cold
  std::vector<uint32_t> id;     // stable id of the particle in this slot
  std::vector<Vec3> x_rebuild;  // position at the last neighbour-list rebuild

  size_t size() const { return x.size(); }
  void resize(size_t n);
  // Reorders every array but x_rebuild: new slot s holds old slot order[s]. x_rebuild's
  // buffer is the scratch of the other vectors and its content is left undefined (the
  // neighbour list resets it). Blocks of `grain` slots or more run on the pool.
  void permute_for_rebuild(const std::vector<uint32_t>& order, ThreadPool& pool, int64_t grain);
};

}  // namespace triax
