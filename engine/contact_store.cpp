#include "engine/contact_store.hpp"

#include <algorithm>
#include <array>

#include "engine/huge_pages.hpp"
#include "engine/thread_pool.hpp"

namespace triax {

void ContactStore::resize(size_t n) {
  i.resize(n);
  j.resize(n);
  ft.assign(n, Vec3::Zero());
  theta.assign(n, Vec3::Zero());
  fn.assign(n, 0.0);
  flags.assign(n, 0);
}

void pair_rows(const std::vector<uint32_t>& i, size_t particles, ThreadPool& pool, int64_t grain,
               std::vector<uint32_t>& rows) {
  const int64_t np = static_cast<int64_t>(i.size());
  rows.resize(particles + 1);
  // Pair k starts the rows of the slots after its predecessor's i up to its own i: each
  // slot is written once, by the block holding the pair that starts it.
  pool.for_range(
      np,
      [&](int64_t k0, int64_t k1) {
        int64_t prev = k0 == 0 ? -1 : static_cast<int64_t>(i[k0 - 1]);
        for (int64_t k = k0; k < k1; ++k) {
          for (int64_t s = prev + 1; s <= i[k]; ++s) rows[s] = static_cast<uint32_t>(k);
          prev = i[k];
        }
      },
      grain);
  const size_t tail = np == 0 ? 0 : i[np - 1] + 1;
  std::fill(rows.begin() + tail, rows.end(), static_cast<uint32_t>(np));
}

void ContactStore::plan(size_t particles, int parts, uint32_t max_span, ThreadPool& pool,
                        int64_t grain) {
  constexpr uint32_t kNone = 0xffffffffu;
  const int64_t np = static_cast<int64_t>(size());
  const int64_t n = static_cast<int64_t>(particles);
  parts = std::max(parts, 1);
  // Per block of pairs, over the span [lo, hi] of its j's (a little more than the block's
  // i range in cell order): each j's first i there (pairs are sorted by i: the smallest)
  // and its number of pairs.
  const int bparts = pool.blocks(np, grain);
  struct Span {
    uint32_t lo = 0;
    std::vector<uint32_t> first, count;  // per j in [lo, lo + count.size())
  };
  std::vector<Span> span(bparts);
  pool.for_blocks(np, bparts, [&](int b, int64_t k0, int64_t k1) {
    if (k0 == k1) return;
    uint32_t lo = j[k0], hi = j[k0];
    for (int64_t k = k0; k < k1; ++k) {
      lo = std::min(lo, j[k]);
      hi = std::max(hi, j[k]);
    }
    Span& sp = span[b];
    sp.lo = lo;
    sp.first.assign(hi - lo + 1, kNone);
    sp.count.assign(hi - lo + 1, 0);
    for (int64_t k = k0; k < k1; ++k) {
      const uint32_t o = j[k] - lo;
      if (sp.count[o]++ == 0) sp.first[o] = i[k];
    }
  });
  auto in_span = [&](int b, int64_t s) -> int64_t {  // offset of s in block b's span, or -1
    const Span& sp = span[b];
    const int64_t o = s - sp.lo;
    return o >= 0 && o < static_cast<int64_t>(sp.count.size()) ? o : -1;
  };
  // Each slot's first i as j (the earliest block holding it has it).
  std::vector<uint32_t> scratch(n);
  pool.for_range(
      n,
      [&](int64_t s0, int64_t s1) {
        for (int64_t s = s0; s < s1; ++s) {
          uint32_t first = kNone;
          for (int b = 0; b < bparts && first == kNone; ++b)
            if (const int64_t o = in_span(b, s); o >= 0) first = span[b].first[o];
          scratch[s] = first;
        }
      },
      grain);
  // Deferred slots (an i in an earlier chunk, or too far back) in slot order; scratch
  // becomes each slot's index in that list.
  deferred.clear();
  late.clear();
  handoff.clear();
  handoff_start.assign(parts + 1, 0);
  side_start.assign(1, 0);
  ring_span = 0;
  for (int c = 0; c < parts; ++c) {
    const int64_t c0 = n * c / parts, c1 = n * (c + 1) / parts;
    for (int64_t s = c0; s < c1; ++s) {
      const uint32_t first = scratch[s];
      if (first == kNone) continue;
      const uint32_t reach = static_cast<uint32_t>(s) - first;
      if (first >= c0 && reach <= max_span) {
        ring_span = std::max(ring_span, reach);
        scratch[s] = kNone;
        continue;
      }
      uint32_t count = 0;
      for (int b = 0; b < bparts; ++b)
        if (const int64_t o = in_span(b, s); o >= 0) count += span[b].count[o];
      const uint32_t d = static_cast<uint32_t>(deferred.size());
      scratch[s] = d;
      deferred.push_back(static_cast<uint32_t>(s));
      side_start.push_back(side_start.back() + count);
      // To the previous chunk's thread if all its i are there or in its own chunk.
      const bool to_previous = c > 0 && first >= n * (c - 1) / parts && first < c0;
      (to_previous ? handoff : late).push_back(d);
    }
    handoff_start[c + 1] = static_cast<uint32_t>(handoff.size());
  }
  // Entries: block b's first for a deferred j follows those of the earlier blocks, its
  // own then follow in pair order.
  regrow(at_j, np);
  pool.for_blocks(np, bparts, [&](int b, int64_t k0, int64_t k1) {
    Span& sp = span[b];
    std::vector<uint32_t>& next = sp.first;  // reused: the next entry per deferred j
    for (size_t o = 0; o < sp.count.size(); ++o) {
      const uint32_t d = scratch[sp.lo + o];
      if (d == kNone) continue;
      uint32_t at = side_start[d];
      for (int e = 0; e < b; ++e)
        if (const int64_t oe = in_span(e, sp.lo + static_cast<int64_t>(o)); oe >= 0)
          at += span[e].count[oe];
      next[o] = at;
    }
    for (int64_t k = k0; k < k1; ++k) {
      const uint32_t d = scratch[j[k]];
      at_j[k] = d == kNone ? kInRing : next[j[k] - sp.lo]++;
    }
  });
  // The entries of pairs that do not touch stay zero (the force pass writes the others).
  side.assign(side_start.back(), Contribution{Vec3::Zero(), Vec3::Zero()});
  side_row.resize(deferred.size());
  plan_parts = parts;
}

void WallContacts::resize(size_t n) {
  slot.resize(n);
  wall.resize(n);
  ft.assign(n, Vec3::Zero());
  theta.assign(n, Vec3::Zero());
  fn.assign(n, 0.0);
  kn.assign(n, 0.0);
  flags.assign(n, 0);
}

}  // namespace triax
