// Slot order and candidate pairs (closer than r_i + r_j + skin) for polydisperse samples.
// One grid sized for the largest sphere makes every small sphere test the ~30 spheres of
// each of its neighbour cells: with the paper's radii (0.043-0.175 m, most near the
// minimum) that was ~400 distance tests per sphere. Here slots are sorted by a fine grid
// (cell 2 r_split + skin), which gives the pairs of spheres up to r_split; the few larger
// ones also live in a coarse grid (cell 2 r_max + skin) that gives every pair with one of
// them. r_split is chosen from the radii to minimise the tests (~75 per sphere then).
#pragma once
#include <cstdint>
#include <vector>

#include "engine/particles.hpp"

namespace triax {

class ThreadPool;

class PairSearch {
 public:
  // The slot order that sorts spheres by fine cell (stable): new slot s holds old order[s].
  std::vector<uint32_t> sort_order(const Particles& p, double skin);
  // Pairs (i < j), sorted by (i, j), the same for any thread count, for the spheres in the
  // order sort_order gave (same positions, radii and skin).
  void find(const Particles& p, double skin, ThreadPool& pool, std::vector<uint32_t>& pi,
            std::vector<uint32_t>& pj);
  double split_radius() const { return r_split_; }
  size_t memory_bytes() const;

 private:
  // Spheres binned by cell (counting sort): the members of cell c are
  // items[start[c] .. start[c + 1]), ascending. `large`: only the spheres above r_split.
  struct Grid {
    Vec3 lo = Vec3::Zero();
    double cell = 1;
    int nx = 1, ny = 1, nz = 1;
    std::vector<uint32_t> start, items;
    void bin(const Particles& p, const Vec3& lo, const Vec3& hi, double cell, bool large,
             double r_split);
    int coord(double x, double lo_, int n) const;
    uint32_t cell_index(const Vec3& x) const;
  };
  double choose_split(const Particles& p, double skin, double volume, double r_max);
  // The fine grid keeps only its cell starts after sort_order: once the slots are in its
  // order, cell c holds slots [start[c], start[c + 1]) and needs no item list.
  Grid fine_, coarse_;
  double r_split_ = 0;
  // Pairs found by threads 1.. (thread 0 writes straight into the output).
  std::vector<std::vector<uint32_t>> bi_, bj_;
};

}  // namespace triax
