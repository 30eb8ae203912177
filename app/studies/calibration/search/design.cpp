// Maximin Latin hypercube by pairwise coordinate exchange (Morris & Mitchell 1995): start
// from a random Latin hypercube, swap one coordinate between two points, keep the swap when
// the phi_p criterion (a smooth stand-in for the smallest distance that also counts the
// near-smallest pairs) drops. A swap keeps every dimension's one-point-per-bin property.
#include "app/studies/calibration/search/design.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace triax::studies::calibration {

namespace {

// SplitMix64 (Steele, Lea, Flood 2014): fixed arithmetic, so the design is the same with
// every standard library (std::uniform_int_distribution is not).
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n) by rejection (no modulo bias); n > 0.
  std::size_t below(std::size_t n) {
    const std::uint64_t m = n;
    const std::uint64_t limit =
        std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % m;
    std::uint64_t r = next();
    while (r >= limit) r = next();
    return static_cast<std::size_t>(r % m);
  }

 private:
  std::uint64_t state_;
};

// phi_p on squared distances: sum over pairs of d^-p. p = 20 ranks designs by their
// smallest distance first while still rewarding fewer pairs at it.
constexpr double kHalfP = 10.0;

double pair_term(double d2) {
  return std::pow(std::max(d2, 1e-300), -kHalfP);
}

}  // namespace

double min_pairwise_distance(const std::vector<std::vector<double>>& points) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      double d2 = 0.0;
      for (std::size_t k = 0; k < points[i].size(); ++k) {
        const double d = points[i][k] - points[j][k];
        d2 += d * d;
      }
      best = std::min(best, d2);
    }
  return points.size() < 2 ? 0.0 : std::sqrt(best);
}

std::vector<std::vector<double>> space_filling_design(std::size_t n, std::size_t dims,
                                                      std::uint64_t seed) {
  std::vector<std::vector<double>> out(n, std::vector<double>(dims, 0.5));
  if (n < 2 || dims == 0) return out;
  SplitMix rng(seed);

  // bins[k][i]: the bin of point i in dimension k; a random permutation per dimension.
  std::vector<std::vector<std::size_t>> bins(dims, std::vector<std::size_t>(n));
  for (auto& b : bins) {
    for (std::size_t i = 0; i < n; ++i) b[i] = i;
    for (std::size_t i = n - 1; i > 0; --i) std::swap(b[i], b[rng.below(i + 1)]);
  }
  auto coord = [&](std::size_t k, std::size_t i) {
    return (static_cast<double>(bins[k][i]) + 0.5) / static_cast<double>(n);
  };
  auto dist2 = [&](std::size_t i, std::size_t j) {
    double d2 = 0.0;
    for (std::size_t k = 0; k < dims; ++k) {
      const double d = coord(k, i) - coord(k, j);
      d2 += d * d;
    }
    return d2;
  };
  // Squared distances, kept up to date: a swap changes only the rows of its two points.
  std::vector<double> d2(n * n, 0.0), term(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      d2[i * n + j] = d2[j * n + i] = dist2(i, j);
      term[i * n + j] = term[j * n + i] = pair_term(d2[i * n + j]);
    }
  auto total = [&] {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) s += term[i * n + j];
    return s;
  };
  double phi = total();

  // A fixed number of trials per point and dimension (capped): O(n d) work per trial,
  // well under a second for the design sizes a reach runs (tens to a few hundred points).
  const std::size_t trials = std::min<std::size_t>(100 * n * dims, 40000);
  std::vector<double> row_i(n), row_j(n), term_i(n), term_j(n);
  for (std::size_t t = 0; t < trials; ++t) {
    const std::size_t k = rng.below(dims);
    const std::size_t i = rng.below(n);
    std::size_t j = rng.below(n - 1);
    if (j >= i) ++j;
    std::swap(bins[k][i], bins[k][j]);
    double delta = 0.0;
    for (std::size_t m = 0; m < n; ++m) {
      row_i[m] = m == i ? 0.0 : (m == j ? d2[i * n + j] : dist2(i, m));
      row_j[m] = m == j ? 0.0 : (m == i ? d2[i * n + j] : dist2(j, m));
      if (m != i && m != j) {
        term_i[m] = pair_term(row_i[m]);
        term_j[m] = pair_term(row_j[m]);
        delta += term_i[m] - term[i * n + m] + term_j[m] - term[j * n + m];
      }
    }
    // The i-j distance itself is unchanged by swapping one coordinate between them.
    if (delta < -1e-12 * phi) {
      for (std::size_t m = 0; m < n; ++m) {
        if (m == i || m == j) continue;
        d2[i * n + m] = d2[m * n + i] = row_i[m];
        d2[j * n + m] = d2[m * n + j] = row_j[m];
        term[i * n + m] = term[m * n + i] = term_i[m];
        term[j * n + m] = term[m * n + j] = term_j[m];
      }
      phi = total();  // recomputed, not accumulated: the terms span hundreds of decades
    } else {
      std::swap(bins[k][i], bins[k][j]);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < dims; ++k) out[i][k] = coord(k, i);
  return out;
}

}  // namespace triax::studies::calibration
