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

void ContactStore::build_adjacency(size_t particles, std::vector<uint32_t>& rows, ThreadPool& pool,
                                   int64_t grain) {
  const int64_t np = static_cast<int64_t>(size());
  const int64_t n = static_cast<int64_t>(particles);
  row.swap(rows);
  // Slot s lists its pairs as j in pair order. Each block of pairs counts its j's over the
  // span [jlo, jhi] they fall in, a little more than the block's i range in cell order.
  const int parts = pool.blocks(np, grain);
  struct Span {
    uint32_t lo = 0;
    std::vector<uint32_t> count;  // per j in [lo, lo + count.size())
  };
  std::vector<Span> span(parts);
  pool.for_blocks(np, parts, [&](int b, int64_t k0, int64_t k1) {
    if (k0 == k1) return;
    uint32_t lo = j[k0], hi = j[k0];
    for (int64_t k = k0; k < k1; ++k) {
      lo = std::min(lo, j[k]);
      hi = std::max(hi, j[k]);
    }
    span[b].lo = lo;
    span[b].count.assign(hi - lo + 1, 0);
    for (int64_t k = k0; k < k1; ++k) ++span[b].count[j[k] - lo];
  });
  auto as_j = [&](int b, int64_t s) -> uint32_t {
    const Span& sp = span[b];
    return s >= sp.lo && s - sp.lo < static_cast<int64_t>(sp.count.size()) ? sp.count[s - sp.lo]
                                                                           : 0;
  };
  // Degrees, then their exclusive scan (integers: any split gives the same sums).
  j_start.resize(n + 1);
  const int sparts = pool.blocks(n, grain);
  std::array<uint32_t, 64> base{};
  pool.for_blocks(n, sparts, [&](int t, int64_t s0, int64_t s1) {
    uint32_t sum = 0;
    for (int64_t s = s0; s < s1; ++s) {
      uint32_t d = 0;
      for (int b = 0; b < parts; ++b) d += as_j(b, s);
      j_start[s] = d;
      sum += d;
    }
    base[t] = sum;
  });
  uint32_t total = 0;
  for (int t = 0; t < sparts; ++t) {
    const uint32_t sum = base[t];
    base[t] = total;
    total += sum;
  }
  pool.for_blocks(n, sparts, [&](int t, int64_t s0, int64_t s1) {
    uint32_t at = base[t];
    for (int64_t s = s0; s < s1; ++s) {
      const uint32_t d = j_start[s];
      j_start[s] = at;
      at += d;
    }
  });
  j_start[n] = total;
  regrow(at_j, np);
  // Block b's first entry for slot j follows those of the earlier blocks (counted before
  // any block starts to fill); its own entries for j then follow in pair order.
  std::vector<std::vector<uint32_t>> next(parts);
  pool.for_blocks(np, parts, [&](int b, int64_t, int64_t) {
    const Span& sp = span[b];
    next[b].resize(sp.count.size());
    for (size_t o = 0; o < sp.count.size(); ++o) {
      const int64_t s = sp.lo + static_cast<int64_t>(o);
      uint32_t at = j_start[s];
      for (int e = 0; e < b; ++e) at += as_j(e, s);
      next[b][o] = at;
    }
  });
  pool.for_blocks(np, parts, [&](int b, int64_t k0, int64_t k1) {
    uint32_t* __restrict at = next[b].data();
    const uint32_t lo = span[b].lo;
    for (int64_t k = k0; k < k1; ++k) at_j[k] = at[j[k] - lo]++;
  });
  // The entries of pairs that do not touch stay zero; the row sums are written whole by
  // every force pass.
  regrow(contrib, np);
  pool.for_range(
      np,
      [&](int64_t e0, int64_t e1) {
        std::fill(contrib.begin() + e0, contrib.begin() + e1,
                  Contribution{Vec3::Zero(), Vec3::Zero()});
      },
      grain);
  regrow(row_sum, particles);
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
