#include "engine/sample_generation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "engine/error.hpp"

namespace triax {

namespace {
uint64_t splitmix(uint64_t& x) {
  uint64_t z = (x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
uint64_t rotl(uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}
}  // namespace

Rng::Rng(uint64_t seed) {
  for (auto& s : s_) s = splitmix(seed);
}

uint64_t Rng::next() {
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

std::vector<double> weibull_radii(const SampleConfig& c, Rng& rng) {
  const double k = c.weibull_shape, lam = c.weibull_scale;
  auto cdf = [&](double r) { return 1.0 - std::exp(-std::pow(r / lam, k)); };
  const double f0 = cdf(c.r_min), f1 = cdf(c.r_max);
  std::vector<double> r(static_cast<size_t>(c.count));
  for (double& x : r) {
    const double u = f0 + (f1 - f0) * rng.uniform();
    x = std::clamp(lam * std::pow(-std::log1p(-u), 1.0 / k), c.r_min, c.r_max);
  }
  return r;
}

Packing place_without_overlap(const std::vector<double>& radii, const Vec3& lo, const Vec3& hi,
                              Rng& rng) {
  const size_t n = radii.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return radii[a] > radii[b]; });
  const double rmax = radii.empty() ? 1.0 : radii[order.front()];
  const double cell = 2 * rmax;
  const Vec3 ext = hi - lo;
  const int nx = std::max(1, static_cast<int>(ext.x() / cell)),
            ny = std::max(1, static_cast<int>(ext.y() / cell)),
            nz = std::max(1, static_cast<int>(ext.z() / cell));
  const Vec3 cs(ext.x() / nx, ext.y() / ny, ext.z() / nz);
  std::vector<std::vector<uint32_t>> cells(static_cast<size_t>(nx) * ny * nz);
  auto cell_of = [&](const Vec3& x, int& cx, int& cy, int& cz) {
    cx = std::clamp(static_cast<int>((x.x() - lo.x()) / cs.x()), 0, nx - 1);
    cy = std::clamp(static_cast<int>((x.y() - lo.y()) / cs.y()), 0, ny - 1);
    cz = std::clamp(static_cast<int>((x.z() - lo.z()) / cs.z()), 0, nz - 1);
  };
  Packing p;
  p.box_lo = lo;
  p.box_hi = hi;
  p.centers.resize(n);
  p.radii = radii;
  for (size_t idx : order) {
    const double r = radii[idx];
    bool placed = false;
    for (int attempt = 0; attempt < 5000 && !placed; ++attempt) {
      Vec3 x;
      for (int a = 0; a < 3; ++a) x[a] = lo[a] + r + (ext[a] - 2 * r) * rng.uniform();
      int cx, cy, cz;
      cell_of(x, cx, cy, cz);
      bool free = true;
      for (int z = std::max(0, cz - 1); z <= std::min(nz - 1, cz + 1) && free; ++z)
        for (int y = std::max(0, cy - 1); y <= std::min(ny - 1, cy + 1) && free; ++y)
          for (int xx = std::max(0, cx - 1); xx <= std::min(nx - 1, cx + 1) && free; ++xx)
            for (uint32_t o : cells[(static_cast<size_t>(z) * ny + y) * nx + xx]) {
              const double d = r + radii[o];
              if ((p.centers[o] - x).squaredNorm() < d * d) {
                free = false;
                break;
              }
            }
      if (free) {
        p.centers[idx] = x;
        cells[(static_cast<size_t>(cz) * ny + cy) * nx + cx].push_back(static_cast<uint32_t>(idx));
        placed = true;
      }
    }
    if (!placed)
      throw SimulationError("sample generation: could not place sphere " + std::to_string(idx) +
                                " (radius " + std::to_string(r) +
                                " m) without overlap; the box is too small for the count",
                            0, static_cast<int64_t>(idx));
  }
  return p;
}

}  // namespace triax
