#include "engine/neighbor_list.hpp"

#include "engine/thread_pool.hpp"

#include <algorithm>
#include <cmath>

namespace triax {

void CellGrid::setup(const Particles& p, double skin) {
  const size_t n = p.size();
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  double rmax = 0;
  for (size_t s = 0; s < n; ++s) {
    lo = lo.cwiseMin(p.x[s]);
    hi = hi.cwiseMax(p.x[s]);
    rmax = std::max(rmax, p.r[s]);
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
  for (size_t s = 0; s < n; ++s) {
    const Vec3 u = (p.x[s] - lo_) / cell_;
    const int cx = std::clamp(static_cast<int>(u.x()), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>(u.y()), 0, ny_ - 1);
    const int cz = std::clamp(static_cast<int>(u.z()), 0, nz_ - 1);
    cell_of_[s] = static_cast<uint32_t>((cz * ny_ + cy) * nx_ + cx);
  }
  const size_t cells = static_cast<size_t>(nx_) * ny_ * nz_;
  cell_start_.assign(cells + 1, 0);
  for (size_t s = 0; s < n; ++s) ++cell_start_[cell_of_[s] + 1];
  for (size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
}

std::vector<uint32_t> CellGrid::sort_order(const Particles& p, double skin) {
  setup(p, skin);
  std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  std::vector<uint32_t> order(p.size());
  for (size_t s = 0; s < p.size(); ++s) order[fill[cell_of_[s]]++] = static_cast<uint32_t>(s);
  return order;
}

void CellGrid::find_pairs(const Particles& p, double skin, ThreadPool& pool,
                          std::vector<uint32_t>& pi, std::vector<uint32_t>& pj) {
  setup(p, skin);
  const int threads = pool.size();
  const int64_t n = static_cast<int64_t>(p.size());
  std::vector<std::vector<uint32_t>> bi(threads), bj(threads);
  // Thread t gets the t-th contiguous block of slots, so concatenating the blocks in
  // thread order gives pairs sorted by (i, j) for any thread count.
  pool.for_threads([&](int t) {
    std::vector<uint32_t> local;
    for (int64_t i = n * t / threads; i < n * (t + 1) / threads; ++i) {
      const uint32_t c = cell_of_[i];
      const int cx = static_cast<int>(c % nx_), cy = static_cast<int>((c / nx_) % ny_),
                cz = static_cast<int>(c / (static_cast<uint32_t>(nx_) * ny_));
      local.clear();
      const Vec3 xi = p.x[i];
      const double ri = p.r[i];
      for (int dz = -1; dz <= 1; ++dz) {
        const int z = cz + dz;
        if (z < 0 || z >= nz_) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          const int y = cy + dy;
          if (y < 0 || y >= ny_) continue;
          for (int dx = -1; dx <= 1; ++dx) {
            const int x = cx + dx;
            if (x < 0 || x >= nx_) continue;
            const uint32_t cc = static_cast<uint32_t>((z * ny_ + y) * nx_ + x);
            for (uint32_t j = std::max<uint32_t>(cell_start_[cc], static_cast<uint32_t>(i + 1));
                 j < cell_start_[cc + 1]; ++j) {
              const double cut = ri + p.r[j] + skin;
              if ((p.x[j] - xi).squaredNorm() < cut * cut) local.push_back(j);
            }
          }
        }
      }
      std::sort(local.begin(), local.end());
      for (uint32_t j : local) {
        bi[t].push_back(static_cast<uint32_t>(i));
        bj[t].push_back(j);
      }
    }
  });
  pi.clear();
  pj.clear();
  for (int t = 0; t < threads; ++t) {
    pi.insert(pi.end(), bi[t].begin(), bi[t].end());
    pj.insert(pj.end(), bj[t].begin(), bj[t].end());
  }
}

}  // namespace triax
