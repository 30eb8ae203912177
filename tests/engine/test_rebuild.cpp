// The neighbour-list rebuild (grid sort, permutation, pairs, history, adjacency) runs on
// static blocks of the thread pool: its arrays must not depend on the thread count, and
// must match the serial definitions.
#include <gtest/gtest.h>

#include <vector>

#include "engine/sample_generation.hpp"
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
    EXPECT_EQ(ca.j_start, cb.j_start) << threads;
    EXPECT_EQ(ca.at_j, cb.at_j) << threads;
    EXPECT_EQ(ca.flags, cb.flags) << threads;
    ASSERT_EQ(ca.ft.size(), cb.ft.size());
    for (size_t k = 0; k < ca.ft.size(); ++k) {
      EXPECT_EQ(ca.ft[k], cb.ft[k]) << k;
      EXPECT_EQ(ca.theta[k], cb.theta[k]) << k;
    }
  }
}

TEST(Rebuild, EachParticleFindsItsRowAndItsPairsAsJInPairOrder) {
  const World w = squeezed(3);
  const ContactStore& c = w.contacts();
  const size_t n = w.particle_count();
  ASSERT_GT(c.size(), 2 * n);
  ASSERT_EQ(c.row.size(), n + 1);
  ASSERT_EQ(c.j_start.size(), n + 1);
  ASSERT_EQ(c.contrib.size(), c.size());
  ASSERT_EQ(c.row_sum.size(), n);
  // Serial reference: visit the pairs in order, append each to its j's list; the row of s
  // starts at its first pair with i >= s.
  std::vector<uint32_t> start(n + 1, 0), row(n + 1, static_cast<uint32_t>(c.size()));
  for (size_t k = c.size(); k-- > 0;) {
    ASSERT_LT(c.i[k], c.j[k]);
    if (k) {
      ASSERT_TRUE(c.i[k - 1] < c.i[k] || (c.i[k - 1] == c.i[k] && c.j[k - 1] < c.j[k]));
    }
    for (size_t s = k ? c.i[k - 1] + 1 : 0; s <= c.i[k]; ++s) row[s] = static_cast<uint32_t>(k);
    ++start[c.j[k] + 1];
  }
  for (size_t s = 0; s < n; ++s) start[s + 1] += start[s];
  EXPECT_EQ(c.row, row);
  EXPECT_EQ(c.j_start, start);
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (size_t k = 0; k < c.size(); ++k) EXPECT_EQ(c.at_j[k], fill[c.j[k]]++) << k;
}
