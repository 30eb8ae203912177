// A space-filling design in the unit cube: the points a reach (or a surrogate's training
// set) is run at before anything is known about the response. A maximin Latin hypercube:
// every dimension has exactly one point in each of its n bins (so each parameter is seen
// over its whole range), and among such designs one whose closest pair is far apart (so no
// two runs nearly repeat each other).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace triax::studies::calibration {

// n points of `dims` coordinates in [0, 1]: point i's coordinate k is (b + 0.5) / n for a
// bin b, each bin used once per dimension. The same (n, dims, seed) give the same points on
// every platform (own generator arithmetic, no std distributions). n = 0 or dims = 0 give
// n empty points (none for n = 0).
std::vector<std::vector<double>> space_filling_design(std::size_t n, std::size_t dims,
                                                      std::uint64_t seed);

// The smallest Euclidean distance between two points of `points` (0 for fewer than two):
// the maximin criterion, exposed for tests and reports.
double min_pairwise_distance(const std::vector<std::vector<double>>& points);

}  // namespace triax::studies::calibration
