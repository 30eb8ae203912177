// World::rebuild: the Verlet list built anew (the slots reordered along the cell grid, the
// candidate pairs found, the history carried over to the new rows), apart from the step
// that reads it (world.cpp).
#include <algorithm>
#include <chrono>
#include <limits>
#include <utility>
#include <vector>

#include "engine/error.hpp"
#include "engine/huge_pages.hpp"
#include "engine/world.hpp"

namespace triax {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

void World::rebuild() {
  const auto t0 = Clock::now();
  auto tp = t0;
  auto lap = [&tp](double& phase) {
    const auto now = Clock::now();
    phase += std::chrono::duration<double>(now - tp).count();
    tp = now;
  };
  StepTimings::Rebuild& tr = timings_.rebuild;
  ThreadPool& pool = pool_.get(threads());
  const int64_t n = static_cast<int64_t>(p_.size());
  // Its loops are light (a few loads and stores per item): waking the pool pays off only
  // for larger blocks than in the step.
  const int64_t grain = 16 * grain_;
  if (skin_ < 0) {
    double rmin = std::numeric_limits<double>::max();
    for (double r : p_.r) rmin = std::min(rmin, r);
    skin_ = n ? 0.1 * rmin : 0.0;
  }
  // Every phase below runs on static blocks whose results land at fixed places (or are
  // combined in block order), so the arrays are the same for any thread count.
  // 1. The new slot order (by cell, for locality): new slot s holds old slot order[s].
  const std::vector<uint32_t> order = search_.sort_order(p_, skin_);
  lap(tr.order);

  // 2. Wall history keyed by id * 8 + wall (few entries: the sample's surface).
  std::vector<std::pair<uint64_t, std::pair<Vec3, Vec3>>> kept_wall;
  for (size_t e = 0; e < wc_.size(); ++e)
    if (wc_.flags[e] & kTouching)
      kept_wall.push_back(
          {uint64_t(p_.id[wc_.slot[e]]) * 8 + wc_.wall[e], {wc_.ft[e], wc_.theta[e]}});
  std::sort(kept_wall.begin(), kept_wall.end(),
            [](const auto& l, const auto& r) { return l.first < r.first; });
  lap(tr.walls);

  // 3. Reorder (x_rebuild, reset below, lends its buffer to the permutation).
  p_.permute_for_rebuild(order, pool, grain);
  pool.for_range(
      n,
      [&](int64_t s0, int64_t s1) {
        for (int64_t s = s0; s < s1; ++s) slot_of_id_[p_.id[s]] = static_cast<uint32_t>(s);
      },
      grain);
  lap(tr.permute);

  // 4. New candidate pairs (sorted by (i, j), i < j). The old list's pairs of old slot a
  //    are [rows[a], rows[a + 1]); with rows known, its i is no longer needed, so the new
  //    i goes there and the new j into at_j, which is rebuilt last. The buffers of the
  //    list are reused from rebuild to rebuild: fresh pages cost more than the copies.
  std::vector<uint32_t> rows;
  rows.swap(c_.row);  // the old list's rows, unless particles came since
  if (rows.size() != static_cast<size_t>(n) + 1)
    pair_rows(c_.i, static_cast<size_t>(n), pool, grain, rows);
  search_.find(p_, skin_, pool, c_.i, c_.at_j);
  const int64_t np = static_cast<int64_t>(c_.i.size());
  lap(tr.pairs);

  // 5. History: each new pair looks itself up in the old list. Touching pairs keep their
  //    shear force and rolling rotation, oriented from the smaller new slot to the larger
  //    (swapping i and j negates both), written to the spare arrays: the old ones are
  //    read until the last new pair has found its old one.
  std::vector<Vec3>& new_ft = c_.spare_ft;
  std::vector<Vec3>& new_theta = c_.spare_theta;
  regrow(new_ft, np);
  regrow(new_theta, np);
  regrow(c_.fn, np);
  std::vector<uint8_t> flags(np);
  {
    const uint32_t* __restrict pi = c_.i.data();
    const uint32_t* __restrict pj = c_.at_j.data();
    const uint32_t* __restrict old_j = c_.j.data();
    const Vec3* __restrict old_ft = c_.ft.data();
    const Vec3* __restrict old_theta = c_.theta.data();
    const uint8_t* __restrict old_flags = c_.flags.data();
    Vec3* __restrict ft = new_ft.data();
    Vec3* __restrict theta = new_theta.data();
    double* __restrict fn = c_.fn.data();
    uint8_t* __restrict new_flags = flags.data();
    pool.for_range(
        np,
        [&](int64_t k0, int64_t k1) {
          for (int64_t k = k0; k < k1; ++k) {
            const uint32_t i = pi[k], j = pj[k];
            const uint32_t a = order[i], b = order[j];
            const uint32_t lo = std::min(a, b), hi = std::max(a, b);
            int64_t m = rows[lo + 1];
            for (int64_t e = rows[lo]; e < rows[lo + 1] && old_j[e] <= hi; ++e)
              if (old_j[e] == hi) m = e;
            if (m < rows[lo + 1] && (old_flags[m] & kTouching)) {
              const double sign = a < b ? 1.0 : -1.0;
              ft[k] = sign * old_ft[m];
              theta[k] = sign * old_theta[m];
              new_flags[k] = kTouching;
            } else {
              ft[k] = theta[k] = Vec3::Zero();
              new_flags[k] = 0;
            }
            fn[k] = 0;
          }
        },
        grain);
  }
  c_.j.swap(c_.at_j);
  c_.flags.swap(flags);
  c_.ft.swap(new_ft);
  c_.theta.swap(new_theta);
  lap(tr.history);
  pair_rows(c_.i, static_cast<size_t>(n), pool, grain, rows);
  c_.row.swap(rows);
  c_.plan(static_cast<size_t>(n), pool.blocks(n, grain_), max_ring_span_, pool, grain);
  lap(tr.adjacency);

  // 6. Wall candidates: particles within the skin of each active wall, by slot; each
  //    block lists its own, concatenated in block order.
  const int parts = pool.blocks(n, grain);
  std::vector<std::vector<uint32_t>> slots(parts);
  std::vector<std::vector<uint8_t>> which(parts);
  wc_.start.resize(n + 1);
  wc_.start[0] = 0;
  pool.for_blocks(n, parts, [&](int b, int64_t s0, int64_t s1) {
    for (int64_t s = s0; s < s1; ++s) {
      for (int k = 0; k < 6; ++k) {
        const Wall& wall = walls_[k];
        if (!wall.active) continue;
        const double d = wall.inward() * (p_.x[s][wall.axis] - wall.position);
        if (d - p_.r[s] < skin_) {
          slots[b].push_back(static_cast<uint32_t>(s));
          which[b].push_back(static_cast<uint8_t>(k));
        }
      }
      wc_.start[s + 1] = static_cast<uint32_t>(slots[b].size());  // block-relative
    }
  });
  std::vector<uint32_t> block_base(parts + 1, 0);
  for (int b = 0; b < parts; ++b) block_base[b + 1] = block_base[b] + slots[b].size();
  const size_t nw = block_base[parts];
  wc_.resize(nw);
  pool.for_blocks(n, parts, [&](int b, int64_t s0, int64_t s1) {
    for (int64_t s = s0; s < s1; ++s) wc_.start[s + 1] += block_base[b];
    std::copy(slots[b].begin(), slots[b].end(), wc_.slot.begin() + block_base[b]);
    std::copy(which[b].begin(), which[b].end(), wc_.wall.begin() + block_base[b]);
  });
  pool.for_range(
      static_cast<int64_t>(nw),
      [&](int64_t e0, int64_t e1) {
        for (int64_t e = e0; e < e1; ++e) {
          const uint64_t key = uint64_t(p_.id[wc_.slot[e]]) * 8 + wc_.wall[e];
          auto it = std::lower_bound(kept_wall.begin(), kept_wall.end(), key,
                                     [](const auto& l, uint64_t v) { return l.first < v; });
          if (it != kept_wall.end() && it->first == key) {
            wc_.ft[e] = it->second.first;
            wc_.theta[e] = it->second.second;
            wc_.flags[e] = kTouching;
          }
        }
      },
      grain);
  for (int k = 0; k < 6; ++k) wall_pos_rebuild_[k] = walls_[k].position;
  pool.for_range(
      n,
      [&](int64_t s0, int64_t s1) {
        std::copy(p_.x.begin() + s0, p_.x.begin() + s1, p_.x_rebuild.begin() + s0);
      },
      grain);
  lap(tr.walls);
  max_disp2_ = 0;
  grown_ = 0;
  wall_move_ = 0;
  need_rebuild_ = false;
  ++timings_.rebuilds;
  timings_.detection += seconds_since(t0);
}

}  // namespace triax
