// Broad phase: a uniform cell grid (cell >= 2 r_max + skin) that sorts particles by cell and
// lists every pair closer than r_i + r_j + skin. Rebuilt only when some particle moved
// more than half the skin, so detection stays apart from force evaluation. Every phase runs
// on static blocks of the pool and gives the same arrays for any thread count.
#pragma once
#include <cstdint>
#include <vector>

#include "engine/particles.hpp"

namespace triax {

class ThreadPool;

class CellGrid {
 public:
  // Slot order that sorts particles by cell (stable, so deterministic): new slot s holds old
  // slot order[s]. The grid is kept, in the new order, for find_pairs.
  void sort_order(const Particles& p, double skin, ThreadPool& pool, int64_t grain,
                  std::vector<uint32_t>& order);
  // Candidate pairs (i < j, sorted) for the particles of the last sort_order, permuted by
  // its order.
  void find_pairs(const Particles& p, double skin, ThreadPool& pool, std::vector<uint32_t>& pi,
                  std::vector<uint32_t>& pj);

  size_t memory_bytes() const {
    return (cell_of_.capacity() + cell_start_.capacity()) * sizeof(uint32_t);
  }

 private:
  void setup(const Particles& p, double skin, ThreadPool& pool, int64_t grain);
  Vec3 lo_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<uint32_t> cell_of_;     // per slot
  std::vector<uint32_t> cell_start_;  // per cell, into slot order
};

}  // namespace triax
