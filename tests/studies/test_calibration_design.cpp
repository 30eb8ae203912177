// The space-filling design (search/design.hpp) that a reach runs: a Latin hypercube (one
// point per 1/n bin in every dimension, inside [0, 1]), the same points for the same seed,
// other points for another seed, and a closest pair farther apart than plain random Latin
// hypercubes of the same size manage on average.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "app/studies/calibration/search/design.hpp"

using namespace triax::studies::calibration;

namespace {

// A plain random Latin hypercube with bin-centred points: the baseline the maximin
// exchange must beat.
std::vector<std::vector<double>> random_lhs(std::size_t n, std::size_t dims, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> pts(n, std::vector<double>(dims));
  for (std::size_t k = 0; k < dims; ++k) {
    std::vector<std::size_t> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    for (std::size_t i = 0; i < n; ++i) pts[i][k] = (perm[i] + 0.5) / static_cast<double>(n);
  }
  return pts;
}

}  // namespace

TEST(SpaceFillingDesign, OnePointPerBinInEveryDimension) {
  for (const auto& [n, dims] :
       std::vector<std::pair<std::size_t, std::size_t>>{{1, 3}, {2, 1}, {7, 2}, {24, 5}, {60, 3}}) {
    const auto pts = space_filling_design(n, dims, 42);
    ASSERT_EQ(pts.size(), n);
    for (std::size_t k = 0; k < dims; ++k) {
      std::vector<int> count(n, 0);
      for (const auto& p : pts) {
        ASSERT_EQ(p.size(), dims);
        ASSERT_GT(p[k], 0.0);
        ASSERT_LT(p[k], 1.0);
        const auto bin = static_cast<std::size_t>(p[k] * static_cast<double>(n));
        ASSERT_LT(bin, n);
        ++count[bin];
      }
      for (std::size_t b = 0; b < n; ++b)
        EXPECT_EQ(count[b], 1) << "n " << n << " dim " << k << " bin " << b;
    }
  }
}

TEST(SpaceFillingDesign, SameSeedSamePointsOtherSeedOtherPoints) {
  const auto a = space_filling_design(30, 4, 7);
  const auto b = space_filling_design(30, 4, 7);
  const auto c = space_filling_design(30, 4, 8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(SpaceFillingDesign, EmptyCases) {
  EXPECT_TRUE(space_filling_design(0, 3, 1).empty());
  const auto no_dims = space_filling_design(4, 0, 1);
  ASSERT_EQ(no_dims.size(), 4u);
  for (const auto& p : no_dims) EXPECT_TRUE(p.empty());
  EXPECT_EQ(min_pairwise_distance({}), 0.0);
}

TEST(SpaceFillingDesign, ClosestPairFartherThanRandomLatinHypercubes) {
  for (const auto& [n, dims] :
       std::vector<std::pair<std::size_t, std::size_t>>{{12, 2}, {20, 3}, {40, 5}}) {
    double random_mean = 0.0, random_best = 0.0;
    const int draws = 50;
    for (int s = 0; s < draws; ++s) {
      const double d = min_pairwise_distance(random_lhs(n, dims, 1000 + s));
      random_mean += d / draws;
      random_best = std::max(random_best, d);
    }
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const double d = min_pairwise_distance(space_filling_design(n, dims, seed));
      // Better than the average random hypercube by a margin, and at least about as good
      // as the best of fifty.
      EXPECT_GT(d, 1.3 * random_mean) << "n " << n << " dims " << dims << " seed " << seed;
      EXPECT_GT(d, 0.9 * random_best) << "n " << n << " dims " << dims << " seed " << seed;
    }
  }
}
