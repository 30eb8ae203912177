// Fabric histograms on snapshots with known contact-normal, radius and force distributions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "engine/fabric.hpp"

using triax::compute_fabric;
using triax::Histogram;
using triax::Snapshot;
using triax::SnapshotContact;
using triax::Vec3;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Portable deterministic uniforms from raw mt19937 output (distributions are not portable).
struct Uniform {
  std::mt19937 rng;
  explicit Uniform(uint32_t seed) : rng(seed) {}
  double operator()() { return (double(rng()) + 0.5) / 4294967296.0; }
};

double total(const Histogram& h) {
  return std::accumulate(h.counts.begin(), h.counts.end(), 0.0);
}

SnapshotContact contact(const Vec3& n, double fn = 1.0) {
  SnapshotContact c;
  c.normal = n;
  c.fn = fn;
  return c;
}

// Isotropic unit normals by rejection from the cube (independent of the angles tested).
Snapshot isotropic(int n, uint32_t seed) {
  Snapshot s;
  Uniform u(seed);
  while (int(s.contacts.size()) < n) {
    const Vec3 v(2 * u() - 1, 2 * u() - 1, 2 * u() - 1);
    const double r = v.norm();
    if (r > 1 || r < 1e-3) continue;
    s.contacts.push_back(contact(v / r));
  }
  return s;
}

TEST(Fabric, IsotropicNormalsFollowCosineInElevationAndAreFlatInAzimuth) {
  const int n = 1000000, bins = 18;
  const auto f = compute_fabric(isotropic(n, 7), bins);
  EXPECT_EQ(f.elevation.quantity, "elevation_deg");
  EXPECT_EQ(f.azimuth.quantity, "azimuth_deg");
  EXPECT_DOUBLE_EQ(f.elevation.lo, 0);
  EXPECT_DOUBLE_EQ(f.elevation.hi, 90);
  EXPECT_DOUBLE_EQ(f.azimuth.lo, 0);
  EXPECT_DOUBLE_EQ(f.azimuth.hi, 180);
  ASSERT_EQ(f.elevation.counts.size(), std::size_t(bins));
  ASSERT_EQ(f.azimuth.counts.size(), std::size_t(bins));
  EXPECT_DOUBLE_EQ(total(f.elevation), n);
  EXPECT_DOUBLE_EQ(total(f.azimuth), n);
  for (int k = 0; k < bins; ++k) {
    // Elevation density cos(theta): bin probability sin(theta_k+1) - sin(theta_k).
    const double w = 90.0 / bins;
    const double p = std::sin((k + 1) * w / kDeg) - std::sin(k * w / kDeg);
    EXPECT_NEAR(f.elevation.counts[k] / n, p, 0.05 * p) << "elevation bin " << k;
    EXPECT_NEAR(f.azimuth.counts[k] / n, 1.0 / bins, 0.02 / bins) << "azimuth bin " << k;
  }
  // The cosine shape is real: bottom bin holds ~20x the top bin.
  EXPECT_GT(f.elevation.counts.front(), 15 * f.elevation.counts.back());
}

TEST(Fabric, AxialContactsFallInTheTopElevationBin) {
  Snapshot s;
  for (int i = 0; i < 10; ++i) s.contacts.push_back(contact(Vec3(0, i % 2 ? 1 : -1, 0)));
  const auto f = compute_fabric(s, 9);
  EXPECT_DOUBLE_EQ(f.elevation.counts.back(), 10);
  EXPECT_DOUBLE_EQ(total(f.elevation), 10);
  EXPECT_DOUBLE_EQ(total(f.azimuth), 0);  // no x-z component: azimuth undefined
}

TEST(Fabric, LateralNormalsAzimuthFoldedAndUnnormalisedInput) {
  Snapshot s;
  const auto at = [](double elev_deg, double az_deg, double len) {
    const double e = elev_deg / kDeg, a = az_deg / kDeg;
    return Vec3(len * std::cos(e) * std::cos(a), len * std::sin(e),
                len * std::cos(e) * std::sin(a));
  };
  s.contacts.push_back(contact(at(12.5, 55, 1)));    // elev bin 2, az bin 5
  s.contacts.push_back(contact(-at(12.5, 55, 1)));   // same contact reversed: same bins
  s.contacts.push_back(contact(at(32.5, 125, 3)));   // not unit length: elev bin 6, az bin 12
  s.contacts.push_back(contact(at(2.5, -35, 0.5)));  // az -35 folds to 145: bin 14
  s.contacts.push_back(contact(Vec3::Zero()));       // degenerate: skipped
  const auto f = compute_fabric(s, 18);
  std::vector<double> elev(18, 0), az(18, 0);
  elev[2] = 2, elev[6] = 1, elev[0] = 1;
  az[5] = 2, az[12] = 1, az[14] = 1;
  EXPECT_EQ(f.elevation.counts, elev);
  EXPECT_EQ(f.azimuth.counts, az);
}

TEST(Fabric, RadiusHistogramSpansTheRadiiAndCountsAll) {
  Snapshot s;
  Uniform u(99);
  const int n = 5000;
  for (int i = 0; i < n; ++i) s.radii.push_back(0.043 + (0.175 - 0.043) * u());
  const auto f = compute_fabric(s, 12);
  EXPECT_EQ(f.radius.quantity, "radius_m");
  EXPECT_DOUBLE_EQ(f.radius.lo, *std::min_element(s.radii.begin(), s.radii.end()));
  EXPECT_DOUBLE_EQ(f.radius.hi, *std::max_element(s.radii.begin(), s.radii.end()));
  EXPECT_DOUBLE_EQ(total(f.radius), n);
  for (double c : f.radius.counts) EXPECT_NEAR(c, n / 12.0, 0.2 * n / 12.0);  // uniform

  // Known bins: radii 1, 2, 2, 3, 4 over [1, 4] in 3 bins -> [1,2) [2,3) [3,4].
  Snapshot t;
  t.radii = {1, 2, 2, 3, 4};
  EXPECT_EQ(compute_fabric(t, 3).radius.counts, (std::vector<double>{1, 2, 2}));

  // All equal: the range is widened so every radius lands in one real bin.
  Snapshot e;
  e.radii.assign(7, 0.1);
  const auto fe = compute_fabric(e, 4);
  EXPECT_LT(fe.radius.lo, 0.1);
  EXPECT_GT(fe.radius.hi, 0.1);
  EXPECT_DOUBLE_EQ(total(fe.radius), 7);
}

TEST(Fabric, NormalForceRatioHasMeanOne) {
  // Known bins: fn = 1, 1, 2, 4 (mean 2) -> ratios 0.5, 0.5, 1, 2 over [0, 2] in 4 bins.
  Snapshot t;
  for (double fn : {1.0, 1.0, 2.0, 4.0}) t.contacts.push_back(contact(Vec3(1, 0, 0), fn));
  const auto ft = compute_fabric(t, 4);
  EXPECT_EQ(ft.normal_force.quantity, "normal_force_ratio");
  EXPECT_DOUBLE_EQ(ft.normal_force.lo, 0);
  EXPECT_DOUBLE_EQ(ft.normal_force.hi, 2);
  EXPECT_EQ(ft.normal_force.counts, (std::vector<double>{0, 2, 1, 1}));

  // Exponential-like force network (typical of granular packings), in newtons.
  Snapshot s = isotropic(20000, 3);
  Uniform u(5);
  for (auto& c : s.contacts) c.fn = -1e4 * std::log(u());
  const int bins = 40;
  const auto f = compute_fabric(s, bins);
  const auto& h = f.normal_force;
  EXPECT_DOUBLE_EQ(total(h), double(s.contacts.size()));
  double mean = 0, mx = 0;
  for (const auto& c : s.contacts) mean += c.fn, mx = std::max(mx, c.fn);
  mean /= double(s.contacts.size());
  EXPECT_NEAR(h.hi, mx / mean, 1e-12 * mx / mean);
  // Mean of the ratio from bin centres: each sample sits within half a bin of its centre.
  const double w = (h.hi - h.lo) / bins;
  double m = 0;
  for (int k = 0; k < bins; ++k) m += h.counts[k] * (h.lo + (k + 0.5) * w);
  m /= total(h);
  EXPECT_NEAR(m, 1.0, 0.5 * w);
  // Exponential shape: the first bin is the most populated.
  EXPECT_EQ(std::max_element(h.counts.begin(), h.counts.end()) - h.counts.begin(), 0);
}

TEST(Fabric, EmptySnapshotGivesZeroCounts) {
  const auto f = compute_fabric(Snapshot{}, 18);
  for (const Histogram* h : {&f.elevation, &f.azimuth, &f.radius, &f.normal_force}) {
    EXPECT_EQ(h->counts.size(), 18u);
    EXPECT_DOUBLE_EQ(total(*h), 0);
    EXPECT_FALSE(h->quantity.empty());
  }
  // Contacts carrying no force: no ratio to form, still no crash.
  Snapshot z;
  z.contacts.push_back(contact(Vec3(0, 1, 0), 0.0));
  EXPECT_DOUBLE_EQ(total(compute_fabric(z).normal_force), 0);
  EXPECT_DOUBLE_EQ(total(compute_fabric(z).elevation), 1);
}

TEST(Fabric, RejectsNonPositiveBinCount) {
  EXPECT_THROW(compute_fabric(Snapshot{}, 0), std::invalid_argument);
}

}  // namespace
