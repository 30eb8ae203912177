#include "engine/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/thread_pool.hpp"

namespace triax {

void CellGrid::setup(const Particles& p, double skin, ThreadPool& pool, int64_t grain) {
  const int64_t n = static_cast<int64_t>(p.size());
  // Bounds per block; min and max do not depend on how they are combined.
  const int parts = pool.blocks(n, grain);
  std::array<Vec3, 64> lo_b, hi_b;
  std::array<double, 64> rmax_b{};
  pool.for_blocks(n, parts, [&](int b, int64_t s0, int64_t s1) {
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    double rmax = 0;
    for (int64_t s = s0; s < s1; ++s) {
      lo = lo.cwiseMin(p.x[s]);
      hi = hi.cwiseMax(p.x[s]);
      rmax = std::max(rmax, p.r[s]);
    }
    lo_b[b] = lo;
    hi_b[b] = hi;
    rmax_b[b] = rmax;
  });
  Vec3 lo = lo_b[0], hi = hi_b[0];
  double rmax = rmax_b[0];
  for (int b = 1; b < parts; ++b) {
    lo = lo.cwiseMin(lo_b[b]);
    hi = hi.cwiseMax(hi_b[b]);
    rmax = std::max(rmax, rmax_b[b]);
  }
  if (n == 0) lo = hi = Vec3::Zero();
  cell_ = 2 * rmax + skin;
  lo_ = lo;
  const Vec3 ext = hi - lo;
  // Cap the cell count so a few far-flung particles cannot explode memory.
  const double cap = std::cbrt(8.0 * static_cast<double>(n) + 1.0) * 4.0;
  nx_ = std::clamp(static_cast<int>(ext.x() / cell_) + 1, 1, static_cast<int>(cap));
  ny_ = std::clamp(static_cast<int>(ext.y() / cell_) + 1, 1, static_cast<int>(cap));
  nz_ = std::clamp(static_cast<int>(ext.z() / cell_) + 1, 1, static_cast<int>(cap));
  cell_of_.resize(n);
  pool.for_range(
      n,
      [&](int64_t s0, int64_t s1) {
        for (int64_t s = s0; s < s1; ++s) {
          const Vec3 u = (p.x[s] - lo_) / cell_;
          const int cx = std::clamp(static_cast<int>(u.x()), 0, nx_ - 1);
          const int cy = std::clamp(static_cast<int>(u.y()), 0, ny_ - 1);
          const int cz = std::clamp(static_cast<int>(u.z()), 0, nz_ - 1);
          cell_of_[s] = static_cast<uint32_t>((cz * ny_ + cy) * nx_ + cx);
        }
      },
      grain);
}

void CellGrid::sort_order(const Particles& p, double skin, ThreadPool& pool, int64_t grain,
                          std::vector<uint32_t>& order) {
  setup(p, skin, pool, grain);
  const int64_t n = static_cast<int64_t>(p.size());
  const size_t cells = static_cast<size_t>(nx_) * ny_ * nz_;
  // Counting sort with one histogram per block of slots: block b places its particles of
  // cell c after those of the earlier blocks, which is the serial stable order.
  const int parts = pool.blocks(n, grain);
  std::vector<std::vector<uint32_t>> count(parts);
  pool.for_blocks(n, parts, [&](int b, int64_t s0, int64_t s1) {
    count[b].assign(cells, 0);
    for (int64_t s = s0; s < s1; ++s) ++count[b][cell_of_[s]];
  });
  cell_start_.resize(cells + 1);
  // Exclusive scan over (cell, block), split by cells: first each range's total.
  std::array<uint32_t, 64> range_base{};
  pool.for_blocks(static_cast<int64_t>(cells), parts, [&](int b, int64_t c0, int64_t c1) {
    uint32_t sum = 0;
    for (int64_t c = c0; c < c1; ++c)
      for (int t = 0; t < parts; ++t) sum += count[t][c];
    range_base[b] = sum;
  });
  uint32_t total = 0;
  for (int b = 0; b < parts; ++b) {
    const uint32_t sum = range_base[b];
    range_base[b] = total;
    total += sum;
  }
  pool.for_blocks(static_cast<int64_t>(cells), parts, [&](int b, int64_t c0, int64_t c1) {
    uint32_t at = range_base[b];
    for (int64_t c = c0; c < c1; ++c) {
      cell_start_[c] = at;
      for (int t = 0; t < parts; ++t) {
        const uint32_t k = count[t][c];
        count[t][c] = at;  // now where block t writes its first particle of cell c
        at += k;
      }
    }
  });
  cell_start_[cells] = static_cast<uint32_t>(n);
  order.resize(n);
  pool.for_blocks(n, parts, [&](int b, int64_t s0, int64_t s1) {
    std::vector<uint32_t>& fill = count[b];
    for (int64_t s = s0; s < s1; ++s) order[fill[cell_of_[s]]++] = static_cast<uint32_t>(s);
  });
  count.clear();
  // The cells in the new slot order, for find_pairs.
  std::vector<uint32_t> sorted(n);
  pool.for_range(
      n,
      [&](int64_t s0, int64_t s1) {
        for (int64_t s = s0; s < s1; ++s) sorted[s] = cell_of_[order[s]];
      },
      grain);
  cell_of_.swap(sorted);
}

void CellGrid::find_pairs(const Particles& p, double skin, ThreadPool& pool,
                          std::vector<uint32_t>& pi, std::vector<uint32_t>& pj) {
  const int threads = pool.size();
  const int64_t n = static_cast<int64_t>(p.size());
  std::vector<std::vector<uint32_t>> bi(threads), bj(threads);
  // Thread t gets the t-th contiguous block of slots, so concatenating the blocks in
  // thread order gives pairs sorted by (i, j) for any thread count. Block 0 is written
  // straight into pi and pj (less memory held), the others are copied after it.
  bi[0].swap(pi);
  bj[0].swap(pj);
  // The last list's size, a little more, saves the regrowth of the block buffers.
  const size_t guess = (bi[0].size() + bi[0].size() / 16) / threads;
  pool.for_threads([&](int t) {
    bi[t].clear();
    bj[t].clear();
    if (bi[t].capacity() < guess) {
      std::vector<uint32_t>().swap(bi[t]);  // its content is dead: no copy while growing
      std::vector<uint32_t>().swap(bj[t]);
      bi[t].reserve(guess);
      bj[t].reserve(guess);
    }
    std::vector<uint32_t>& out_i = bi[t];
    std::vector<uint32_t>& out_j = bj[t];
    for (int64_t i = n * t / threads; i < n * (t + 1) / threads; ++i) {
      const uint32_t c = cell_of_[i];
      const int cx = static_cast<int>(c % nx_), cy = static_cast<int>((c / nx_) % ny_),
                cz = static_cast<int>(c / (static_cast<uint32_t>(nx_) * ny_));
      const Vec3 xi = p.x[i];
      const double ri = p.r[i];
      const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, nx_ - 1);
      // The three cells of a row along x are consecutive in slot order, and the rows are
      // visited in increasing cell index: the j come out sorted.
      for (int dz = -1; dz <= 1; ++dz) {
        const int z = cz + dz;
        if (z < 0 || z >= nz_) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          const int y = cy + dy;
          if (y < 0 || y >= ny_) continue;
          const uint32_t row = static_cast<uint32_t>((z * ny_ + y) * nx_);
          const uint32_t end = cell_start_[row + x1 + 1];
          for (uint32_t j = std::max<uint32_t>(cell_start_[row + x0], static_cast<uint32_t>(i + 1));
               j < end; ++j) {
            const double cut = ri + p.r[j] + skin;
            if ((p.x[j] - xi).squaredNorm() < cut * cut) {
              out_i.push_back(static_cast<uint32_t>(i));
              out_j.push_back(j);
            }
          }
        }
      }
    }
  });
  std::vector<size_t> base(threads + 1, 0);
  for (int t = 0; t < threads; ++t) base[t + 1] = base[t] + bi[t].size();
  const size_t total = base[threads];
  bi[0].swap(pi);
  bj[0].swap(pj);
  for (auto* v : {&pi, &pj}) {
    if (total > v->capacity()) v->reserve(total + total / 64);  // not doubled
    v->resize(total);
  }
  pool.for_threads([&](int t) {
    if (t == 0) return;
    std::copy(bi[t].begin(), bi[t].end(), pi.begin() + base[t]);
    std::copy(bj[t].begin(), bj[t].end(), pj.begin() + base[t]);
  });
}

}  // namespace triax
