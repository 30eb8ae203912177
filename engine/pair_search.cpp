#include "engine/pair_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/huge_pages.hpp"
#include "engine/thread_pool.hpp"

namespace triax {

namespace {
// At most this many cells per grid: a sparse cloud gets larger cells, never a huge array.
constexpr double kMaxCells = 1 << 24;
}  // namespace

int PairSearch::Grid::coord(double x, double lo_, int n) const {
  return std::clamp(static_cast<int>((x - lo_) / cell), 0, n - 1);
}

uint32_t PairSearch::Grid::cell_index(const Vec3& x) const {
  return static_cast<uint32_t>(
      (static_cast<size_t>(coord(x.z(), lo.z(), nz)) * ny + coord(x.y(), lo.y(), ny)) * nx +
      coord(x.x(), lo.x(), nx));
}

void PairSearch::Grid::bin(const Particles& p, const Vec3& lo_, const Vec3& hi, double cell_,
                           bool large, double r_split) {
  lo = lo_;
  const Vec3 ext = (hi - lo).cwiseMax(1e-300);
  cell = cell_;
  // Enlarge the cells if the box would need too many.
  while ((ext.x() / cell + 1) * (ext.y() / cell + 1) * (ext.z() / cell + 1) > kMaxCells)
    cell *= 1.25;
  nx = static_cast<int>(ext.x() / cell) + 1;
  ny = static_cast<int>(ext.y() / cell) + 1;
  nz = static_cast<int>(ext.z() / cell) + 1;
  const size_t cells = static_cast<size_t>(nx) * ny * nz;
  start.assign(cells + 1, 0);
  const size_t n = p.size();
  // The cell index is computed twice rather than stored: n words less at the rebuild's
  // peak, for a few arithmetic operations per sphere.
  for (size_t s = 0; s < n; ++s)
    if (!large || p.r[s] > r_split) ++start[cell_index(p.x[s]) + 1];
  for (size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  items.resize(start[cells]);
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (size_t s = 0; s < n; ++s)  // in slot order: each cell's members ascend
    if (!large || p.r[s] > r_split) items[fill[cell_index(p.x[s])]++] = static_cast<uint32_t>(s);
}

// Expected distance tests per sphere for a split at radius r: the fine search (27 cells,
// more for the large spheres) plus the coarse one (27 cells), at the number density of the
// sample. The candidate splits are quantiles of the radii, read off a histogram (a sort
// of the radii cost as much as the search).
double PairSearch::choose_split(const Particles& p, double skin, double volume, double r_max) {
  constexpr int kBins = 512;
  double r_min = r_max;
  for (double r : p.r) r_min = std::min(r_min, r);
  if (!(r_max > r_min)) return r_max;
  std::array<uint32_t, kBins> hist{};
  const double width = (r_max - r_min) / kBins;
  for (double r : p.r) ++hist[std::min(static_cast<int>((r - r_min) / width), kBins - 1)];
  const double n = static_cast<double>(p.size());
  const double density = n / std::max(volume, 1e-300);
  double best = r_max, best_cost = 1e300;
  uint64_t below = 0;
  for (int b = 0; b < kBins; ++b) {
    below += hist[b];
    const double small = below / n, large = 1 - small;
    // only where a quantile step of about 5 % ends, and at the top
    if (b + 1 < kBins && std::floor(20 * small) == std::floor(20 * (below - hist[b]) / n)) continue;
    const double r = b + 1 < kBins ? r_min + (b + 1) * width : r_max;
    const double cf = 2 * r + skin, cc = 2 * r_max + skin;
    const double reach = std::ceil((r_max + r + skin) / cf);
    const double per_fine = density * cf * cf * cf;  // every sphere is in the fine grid
    const double per_coarse = density * large * cc * cc * cc;
    const double cost = n * small * 13.5 * per_fine +
                        n * large * 0.5 * std::pow(2 * reach + 1, 3) * per_fine +
                        (large > 0 ? n * 27 * per_coarse : 0.0);
    if (cost < best_cost) best_cost = cost, best = r;
  }
  return best;
}

namespace {
struct Bounds {
  Vec3 lo, hi;
  double r_max = 0, volume = 0;
};
Bounds bounds(const Particles& p) {
  Bounds b;
  b.lo = b.hi = p.x[0];
  for (size_t s = 0; s < p.size(); ++s) {
    b.lo = b.lo.cwiseMin(p.x[s]);
    b.hi = b.hi.cwiseMax(p.x[s]);
    b.r_max = std::max(b.r_max, p.r[s]);
  }
  const Vec3 ext = b.hi - b.lo;
  b.volume = std::max(ext.x(), 2 * b.r_max) * std::max(ext.y(), 2 * b.r_max) *
             std::max(ext.z(), 2 * b.r_max);
  return b;
}
}  // namespace

std::vector<uint32_t> PairSearch::sort_order(const Particles& p, double skin) {
  std::vector<uint32_t> order(p.size());
  if (p.size() == 0) return order;
  const Bounds b = bounds(p);
  r_split_ = choose_split(p, skin, b.volume, b.r_max);
  fine_.bin(p, b.lo, b.hi, 2 * r_split_ + skin, false, r_split_);
  order.swap(fine_.items);  // all spheres, by cell, stable
  std::vector<uint32_t>().swap(fine_.items);
  return order;
}

void PairSearch::find(const Particles& p, double skin, ThreadPool& pool, std::vector<uint32_t>& pi,
                      std::vector<uint32_t>& pj) {
  pi.clear();
  pj.clear();
  const int64_t n = static_cast<int64_t>(p.size());
  if (n == 0) return;
  const Bounds bd = bounds(p);
  // The fine grid of sort_order still holds: the positions are the same, only permuted
  // into its order, so each cell is a contiguous run of slots and the partners j > i of a
  // row of cells are one slot range from i + 1 on.
  coarse_.bin(p, bd.lo, bd.hi, 2 * bd.r_max + skin, true, r_split_);
  const double r_split = r_split_;
  const Grid& fine = fine_;
  const Grid& coarse = coarse_;

  const int threads = pool.size();
  bi_.resize(threads);
  bj_.resize(threads);
  // Thread t takes the t-th contiguous block of slots; each sphere's partners are sorted,
  // so the blocks concatenated in thread order are sorted by (i, j) for any thread count.
  pool.for_threads([&](int t) {
    std::vector<uint32_t>& out_i = t == 0 ? pi : bi_[t];
    std::vector<uint32_t>& out_j = t == 0 ? pj : bj_[t];
    out_i.clear();
    out_j.clear();
    std::vector<uint32_t> local(256);
    size_t found = 0;
    // Appends the spheres member(b .. e-1) that pass `keep`, without branching on it: the
    // tests are true for a random part of the members and would be mispredicted as often.
    auto scan = [&](uint32_t b, uint32_t e, auto member, const Vec3& xi, double ri, auto keep) {
      if (local.size() < found + (e - b)) local.resize(2 * (found + (e - b)));
      uint32_t* out = local.data() + found;
      for (; b != e; ++b) {
        const uint32_t j = member(b);
        const Vec3& xj = p.x[j];
        const double dx = xj.x() - xi.x(), dy = xj.y() - xi.y(), dz = xj.z() - xi.z();
        const double cut = ri + p.r[j] + skin;
        *out = j;
        out += keep(j) & (dx * dx + dy * dy + dz * dz < cut * cut);
      }
      found = out - local.data();
    };
    auto cells = [](const Grid& g, const Vec3& xi, int reach, auto row_fn) {
      const int cx = g.coord(xi.x(), g.lo.x(), g.nx), cy = g.coord(xi.y(), g.lo.y(), g.ny),
                cz = g.coord(xi.z(), g.lo.z(), g.nz);
      const int x0 = std::max(cx - reach, 0), x1 = std::min(cx + reach, g.nx - 1);
      for (int z = std::max(cz - reach, 0); z <= std::min(cz + reach, g.nz - 1); ++z)
        for (int y = std::max(cy - reach, 0); y <= std::min(cy + reach, g.ny - 1); ++y) {
          const size_t row = (static_cast<size_t>(z) * g.ny + y) * g.nx;
          row_fn(g.start[row + x0], g.start[row + x1 + 1]);  // the row's cells are adjacent
        }
    };
    for (int64_t i = n * t / threads; i < n * (t + 1) / threads; ++i) {
      found = 0;
      const Vec3 xi = p.x[i];
      const double ri = p.r[i];
      const uint32_t next = static_cast<uint32_t>(i + 1);
      // Small partners (large ones come from the coarse grid, once).
      const int reach =
          ri <= r_split ? 1 : static_cast<int>(std::ceil((ri + r_split + skin) / fine.cell));
      cells(fine, xi, reach, [&](uint32_t b, uint32_t e) {
        b = std::max(b, next);  // j > i is a slot range
        if (b < e)
          scan(
              b, e, [](uint32_t k) { return k; }, xi, ri,
              [&](uint32_t j) { return p.r[j] <= r_split; });
      });
      // Large partners.
      if (!coarse.items.empty())
        cells(coarse, xi, 1, [&](uint32_t b, uint32_t e) {
          scan(
              b, e, [&](uint32_t k) { return coarse.items[k]; }, xi, ri,
              [&](uint32_t j) { return j > i; });
        });
      std::sort(local.begin(), local.begin() + found);
      for (size_t k = 0; k < found; ++k) {
        out_i.push_back(static_cast<uint32_t>(i));
        out_j.push_back(local[k]);
      }
    }
  });
  size_t total = pi.size();
  for (int t = 1; t < threads; ++t) total += bi_[t].size();
  reserve_huge(pi, total);
  reserve_huge(pj, total);
  for (int t = 1; t < threads; ++t) {
    pi.insert(pi.end(), bi_[t].begin(), bi_[t].end());
    pj.insert(pj.end(), bj_[t].begin(), bj_[t].end());
  }
}

size_t PairSearch::memory_bytes() const {
  size_t b = (fine_.start.capacity() + fine_.items.capacity() + coarse_.start.capacity() +
              coarse_.items.capacity()) *
             sizeof(uint32_t);
  for (const auto& v : bi_) b += v.capacity() * sizeof(uint32_t);
  for (const auto& v : bj_) b += v.capacity() * sizeof(uint32_t);
  return b;
}

}  // namespace triax
