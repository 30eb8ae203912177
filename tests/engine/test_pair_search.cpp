// The two-grid pair search against brute force, on polydisperse clouds like the paper's.
#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

#include "engine/pair_search.hpp"
#include "engine/thread_pool.hpp"

using namespace triax;

namespace {

// n spheres in a box, radii from r_min with an exponential tail (a truncated Weibull of
// shape 1, as the shared packing), at about the packing's number density.
Particles cloud(int n, double r_min, double r_max, double scale, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::exponential_distribution<double> tail(1.0 / scale);
  Particles p;
  p.resize(n);
  double vol = 0;
  for (int s = 0; s < n; ++s) {
    double r = r_min;
    if (r_max > r_min) do
        r = r_min + tail(rng);
      while (r > r_max);
    p.r[s] = r;
    vol += 4.19 * r * r * r;
  }
  const double side = std::cbrt(vol / 0.6);
  std::uniform_real_distribution<double> u(0, side);
  for (int s = 0; s < n; ++s) p.x[s] = Vec3(u(rng), u(rng), u(rng));
  return p;
}

std::vector<std::pair<uint32_t, uint32_t>> brute(const Particles& p, double skin) {
  std::vector<std::pair<uint32_t, uint32_t>> out;
  for (uint32_t i = 0; i < p.size(); ++i)
    for (uint32_t j = i + 1; j < p.size(); ++j) {
      const double cut = p.r[i] + p.r[j] + skin;
      if ((p.x[j] - p.x[i]).squaredNorm() < cut * cut) out.emplace_back(i, j);
    }
  return out;
}

}  // namespace

TEST(PairSearch, FindsExactlyTheBruteForcePairsInOrderForAnyThreadCount) {
  for (auto [scale, seed] : {std::pair{0.014, 1}, std::pair{0.05, 2}, std::pair{1.0, 3}}) {
    const double skin = 0.0043;
    for (int threads : {1, 2, 3}) {
      Particles p = cloud(3000, 0.043, 0.175, scale, seed);
      ThreadPool pool(threads);
      PairSearch search;
      p.permute_for_rebuild(search.sort_order(p, skin), pool, 1);
      const auto want = brute(p, skin);
      std::vector<uint32_t> pi, pj;
      search.find(p, skin, pool, pi, pj);
      ASSERT_EQ(pi.size(), want.size()) << "scale " << scale << " threads " << threads;
      for (size_t k = 0; k < want.size(); ++k) {
        ASSERT_EQ(pi[k], want[k].first) << k;
        ASSERT_EQ(pj[k], want[k].second) << k;
      }
      EXPECT_GT(search.split_radius(), 0.0);
    }
  }
}

TEST(PairSearch, MonodisperseAndTinySamples) {
  Particles p = cloud(500, 0.05, 0.05, 1.0, 9);  // one radius: a single fine grid
  std::vector<uint32_t> pi, pj;
  ThreadPool pool(2);
  PairSearch search;
  p.permute_for_rebuild(search.sort_order(p, 0.001), pool, 1);
  search.find(p, 0.001, pool, pi, pj);
  EXPECT_EQ(pi.size(), brute(p, 0.001).size());
  Particles one = cloud(1, 0.05, 0.05, 1.0, 9);
  one.permute_for_rebuild(search.sort_order(one, 0.001), pool, 1);
  search.find(one, 0.001, pool, pi, pj);
  EXPECT_TRUE(pi.empty());
  Particles none;
  EXPECT_TRUE(search.sort_order(none, 0.001).empty());
  search.find(none, 0.001, pool, pi, pj);
  EXPECT_TRUE(pi.empty());
}
