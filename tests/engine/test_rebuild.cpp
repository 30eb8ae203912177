// The neighbour-list rebuild (grid sort, permutation, pairs, history, adjacency) runs on
// static blocks of the thread pool: its arrays must not depend on the thread count, and
// must match the serial definitions.
#include <gtest/gtest.h>

#include <vector>

#include "engine/sample_generation.hpp"
#include "engine/thread_pool.hpp"
#include "engine/world.hpp"

using namespace triax;

namespace {
// A squeezed cloud with many contacts, rebuilt every few steps.
World squeezed(int threads) {
  Rng rng(21);
  SampleConfig sc;
  sc.count = 600;
  sc.r_min = 0.05;
  sc.r_max = 0.1;
  sc.weibull_shape = 2;
  sc.weibull_scale = 0.07;
  const std::vector<double> radii = weibull_radii(sc, rng);
  const Packing pk = place_without_overlap(radii, Vec3::Zero(), Vec3::Constant(1.45), rng);
  World w{Material{}};
  for (size_t k = 0; k < pk.centers.size(); ++k) w.add_particle(pk.centers[k], pk.radii[k]);
  w.set_box(Vec3::Zero(), Vec3::Constant(1.45));
  w.set_gravity(Vec3(0, -9.81, 0));
  w.set_threads(threads);
  w.set_parallel_grain(1);  // split even this small sample across the threads
  w.scale_radii(1.3);
  w.step();
  w.set_dt(0.5 * w.critical_time_step());
  for (int k = 0; k < 60; ++k) {
    if (k % 5 == 0) w.invalidate_neighbors();
    w.step();
  }
  w.invalidate_neighbors();
  w.step();
  return w;
}
}  // namespace

TEST(Rebuild, ArraysDoNotDependOnTheThreadCount) {
  const World a = squeezed(1);
  for (int threads : {2, 3}) {
    const World b = squeezed(threads);
    const ContactStore &ca = a.contacts(), &cb = b.contacts();
    EXPECT_EQ(a.slot_of_id(), b.slot_of_id()) << threads;
    EXPECT_EQ(ca.i, cb.i) << threads;
    EXPECT_EQ(ca.j, cb.j) << threads;
    EXPECT_EQ(ca.row, cb.row) << threads;
    EXPECT_EQ(ca.flags, cb.flags) << threads;
    ASSERT_EQ(ca.ft.size(), cb.ft.size());
    for (size_t k = 0; k < ca.ft.size(); ++k) {
      EXPECT_EQ(ca.ft[k], cb.ft[k]) << k;
      EXPECT_EQ(ca.theta[k], cb.theta[k]) << k;
    }
  }
}

// The plan of the particle pass (ContactStore) against its definition: a slot is deferred
// exactly when one of its pairs as j has its i in an earlier chunk or more than max_span
// back; the pairs of a deferred j have its entries in pair order, the others go to a ring
// that spans them.
void expect_plan(const ContactStore& c, size_t n, int parts, uint32_t max_span) {
  ASSERT_EQ(c.plan_parts, parts);
  auto chunk = [&](size_t s) {
    int b = 0;
    while (n * (b + 1) / parts <= s) ++b;
    return b;
  };
  std::vector<char> must(n, 0);
  for (size_t k = 0; k < c.size(); ++k)
    if (chunk(c.i[k]) != chunk(c.j[k]) || c.j[k] - c.i[k] > max_span) must[c.j[k]] = 1;
  std::vector<uint32_t> deferred;
  for (size_t s = 0; s < n; ++s)
    if (must[s]) deferred.push_back(static_cast<uint32_t>(s));
  EXPECT_EQ(c.deferred, deferred);
  ASSERT_EQ(c.side_start.size(), deferred.size() + 1);
  ASSERT_EQ(c.side.size(), c.side_start.back());
  ASSERT_EQ(c.side_row.size(), deferred.size());
  std::vector<uint32_t> next(n, 0);
  for (size_t d = 0; d < deferred.size(); ++d) next[deferred[d]] = c.side_start[d];
  uint32_t span = 0;
  for (size_t k = 0; k < c.size(); ++k) {
    const uint32_t j = c.j[k];
    if (must[j]) {
      EXPECT_EQ(c.at_j[k], next[j]++) << k;
    } else {
      EXPECT_EQ(c.at_j[k], kInRing) << k;
      span = std::max(span, j - c.i[k]);
    }
  }
  for (size_t d = 0; d < deferred.size(); ++d) EXPECT_EQ(next[deferred[d]], c.side_start[d + 1]);
  EXPECT_EQ(c.ring_span, span);
  // Who integrates them: the previous chunk's thread when all their i are in its chunk or
  // their own (then it waits for this chunk's thread to pass them), after the pass
  // otherwise.
  std::vector<int> owner(deferred.size(), -1);  // chunk whose thread takes it, or parts
  ASSERT_EQ(c.handoff_start.size(), size_t(parts) + 1);
  for (int b = 0; b < parts; ++b)
    for (uint32_t h = c.handoff_start[b]; h < c.handoff_start[b + 1]; ++h) {
      ASSERT_LT(c.handoff[h], deferred.size());
      EXPECT_EQ(chunk(deferred[c.handoff[h]]), b);
      owner[c.handoff[h]] = b - 1;
    }
  for (uint32_t d : c.late) owner[d] = parts;
  std::vector<int> lowest(n, parts);  // chunk of each slot's first i as j
  for (size_t k = 0; k < c.size(); ++k) lowest[c.j[k]] = std::min(lowest[c.j[k]], chunk(c.i[k]));
  for (size_t d = 0; d < deferred.size(); ++d) {
    const uint32_t s = deferred[d];
    const int b = chunk(s);
    const bool to_previous = b > 0 && lowest[s] == b - 1;
    EXPECT_EQ(owner[d], to_previous ? b - 1 : parts) << "slot " << s;
  }
}

TEST(Rebuild, EachParticleFindsItsRowAndThePlanOfThePass) {
  const World w = squeezed(3);
  const ContactStore& c = w.contacts();
  const size_t n = w.particle_count();
  ASSERT_GT(c.size(), 2 * n);
  ASSERT_EQ(c.row.size(), n + 1);
  // Serial reference: the row of s starts at its first pair with i >= s.
  std::vector<uint32_t> row(n + 1, static_cast<uint32_t>(c.size()));
  for (size_t k = c.size(); k-- > 0;) {
    ASSERT_LT(c.i[k], c.j[k]);
    if (k) {
      ASSERT_TRUE(c.i[k - 1] < c.i[k] || (c.i[k - 1] == c.i[k] && c.j[k - 1] < c.j[k]));
    }
    for (size_t s = k ? c.i[k - 1] + 1 : 0; s <= c.i[k]; ++s) row[s] = static_cast<uint32_t>(k);
  }
  EXPECT_EQ(c.row, row);
  // The world's plan: three chunks (grain 1), the default span.
  expect_plan(c, n, 3, 1u << 30);
  EXPECT_GT(c.deferred.size(), 0u);
  // Plans for other splits and spans, made on 1 and 2 threads.
  for (int threads : {1, 2})
    for (const auto& [parts, span] :
         {std::pair{1, 1u << 30}, std::pair{1, 40u}, std::pair{2, 3u}, std::pair{5, 100u}}) {
      ContactStore p = c;
      ThreadPool pool(threads);
      p.plan(n, parts, span, pool, 1);
      expect_plan(p, n, parts, span);
      if (parts == 1 && span > n) {
        EXPECT_TRUE(p.deferred.empty());
      }
    }
}
