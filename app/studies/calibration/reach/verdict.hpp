// What the model can reach: for each target (a measure at a confining pressure) the verdict
// from a cloud of attained points (the DEM tests of a design, and a surrogate's predictions
// between them). A point meets a target when its value is within the target's tolerance (the
// objective's normalised term |z| <= 1: 10 % on E and nu, 1 degree on phi and psi).
//   outside      no point meets it
//   conflicting  some point meets it, but not together with the named targets: either no
//                point meets it and one of them (a pair the model cannot make), or no
//                point meets it with all the targets that hold together
//   reachable    a point meets it together with every target that is not in such a pair
// (The reach adds one rule that needs no point within the tolerance: tests on both sides of
// a target show it reachable alone, the measures being continuous in the parameters.)
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "app/studies/calibration/objective.hpp"
#include "app/studies/calibration/target_table.hpp"

namespace triax::studies::calibration {

struct ReachTarget {
  int row = 0;  // in the target table
  Measure m = Measure::E;
  double sigma3 = 0;  // Pa
  double value = 0;   // SI (E in Pa), degrees for the angles
  double weight = 1;
  std::string label() const;  // "E at 100 kPa"
};

// The targets of a table that a level measures (phi and psi not at an elastic level),
// those with a weight > 0, in table order (row, then E, nu, phi, psi).
std::vector<ReachTarget> reach_targets(const TargetTable& table, bool elastic);

// One attained point: the value of every target's measure (NaN: not known there).
struct ReachPoint {
  std::vector<double> u;      // unit coordinates
  std::vector<double> value;  // per target
  int64_t candidate = -1;     // the DEM candidate; -1: a surrogate prediction
};

enum class Verdict { Reachable, Conflicting, Outside };
const char* verdict_name(Verdict v);  // "reachable", "conflicting", "outside"

// The analysis of one cloud of points.
struct ReachAnalysis {
  std::vector<bool> alone;                  // per target: some point meets it
  std::vector<Verdict> verdict;             // per target
  std::vector<std::vector<int>> conflicts;  // per target: the targets it cannot hold with
  // Per target: the point whose value is nearest (smallest |z|), -1 none.
  std::vector<int64_t> nearest;
  // The point that comes closest to meeting every target that some point meets (smallest
  // weighted sum of squared excess over the tolerance); -1 none.
  int64_t compromise = -1;
};

// |z| of value against target t (the objective's normalised term): NaN when not finite.
double reach_distance(const ReachTarget& t, double value, const Tolerances& tol);

ReachAnalysis analyse_reach(const std::vector<ReachTarget>& targets,
                            const std::vector<ReachPoint>& points, const Tolerances& tol);

}  // namespace triax::studies::calibration
