#include "app/studies/calibration/reach/verdict.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace triax::studies::calibration {

std::string ReachTarget::label() const {
  char b[64];
  std::snprintf(b, sizeof b, "%s at %g kPa", measure_name(m), sigma3 / 1e3);
  return b;
}

std::vector<ReachTarget> reach_targets(const TargetTable& table, bool elastic) {
  std::vector<ReachTarget> out;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const TargetRow& row = table.rows[r];
    for (int k = 0; k < kMeasures; ++k) {
      const Measure m = Measure(k);
      if (!row.has(m) || row.w(m) <= 0) continue;
      if (elastic && (m == Measure::Phi || m == Measure::Psi)) continue;
      out.push_back({int(r), m, row.sigma3, row.get(m), row.w(m)});
    }
  }
  return out;
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Reachable:
      return "reachable";
    case Verdict::Conflicting:
      return "conflicting";
    case Verdict::Outside:
      return "outside";
  }
  return "?";
}

double reach_distance(const ReachTarget& t, double value, const Tolerances& tol) {
  const double z = normalised_term(t.m, value, t.value, tol);
  return std::isfinite(z) ? std::abs(z) : std::numeric_limits<double>::quiet_NaN();
}

ReachAnalysis analyse_reach(const std::vector<ReachTarget>& targets,
                            const std::vector<ReachPoint>& points, const Tolerances& tol) {
  const size_t T = targets.size(), P = points.size();
  ReachAnalysis a;
  a.alone.assign(T, false);
  a.verdict.assign(T, Verdict::Outside);
  a.conflicts.assign(T, {});
  a.nearest.assign(T, -1);
  // |z| per point and target (NaN unknown), and which targets each point meets.
  std::vector<double> z(P * T);
  std::vector<char> met(P * T, 0);
  std::vector<double> nearest_z(T, std::numeric_limits<double>::infinity());
  for (size_t p = 0; p < P; ++p)
    for (size_t t = 0; t < T; ++t) {
      const double v = t < points[p].value.size() ? points[p].value[t] : NAN;
      const double d = reach_distance(targets[t], v, tol);
      z[p * T + t] = d;
      met[p * T + t] = d <= 1.0;
      if (met[p * T + t]) a.alone[t] = true;
      if (d < nearest_z[t]) nearest_z[t] = d, a.nearest[t] = int64_t(p);
    }
  // Pairs that some point meets together.
  std::vector<char> pair(T * T, 0);
  for (size_t p = 0; p < P; ++p)
    for (size_t t = 0; t < T; ++t) {
      if (!met[p * T + t]) continue;
      for (size_t s = 0; s < T; ++s)
        if (met[p * T + s]) pair[t * T + s] = 1;
    }
  std::vector<char> consistent(T, 0);  // reachable alone and in no impossible pair
  for (size_t t = 0; t < T; ++t) {
    if (!a.alone[t]) continue;
    for (size_t s = 0; s < T; ++s)
      if (s != t && a.alone[s] && !pair[t * T + s]) a.conflicts[t].push_back(int(s));
    consistent[t] = a.conflicts[t].empty();
    if (!consistent[t]) a.verdict[t] = Verdict::Conflicting;
  }
  // Squared excess over the tolerance, summed over a set of targets (inf if one is unknown).
  auto excess = [&](size_t p, const std::vector<char>& in) {
    double e = 0;
    for (size_t s = 0; s < T; ++s) {
      if (!in[s]) continue;
      const double d = z[p * T + s];
      if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
      if (d > 1) e += targets[s].weight * (d - 1) * (d - 1);
    }
    return e;
  };
  // A consistent target is reachable when a point meets it with every consistent one; else
  // it conflicts with those its best point (the most of them met, then the least excess)
  // leaves unmet.
  for (size_t t = 0; t < T; ++t) {
    if (!consistent[t]) continue;
    int64_t best = -1;
    int best_count = -1;
    double best_excess = std::numeric_limits<double>::infinity();
    for (size_t p = 0; p < P; ++p) {
      if (!met[p * T + t]) continue;
      int count = 0;
      for (size_t s = 0; s < T; ++s) count += consistent[s] && met[p * T + s];
      const double e = excess(p, consistent);
      if (count > best_count || (count == best_count && e < best_excess))
        best = int64_t(p), best_count = count, best_excess = e;
    }
    for (size_t s = 0; s < T; ++s)
      if (consistent[s] && !met[size_t(best) * T + s]) a.conflicts[t].push_back(int(s));
    a.verdict[t] = a.conflicts[t].empty() ? Verdict::Reachable : Verdict::Conflicting;
  }
  std::vector<char> reached(a.alone.begin(), a.alone.end());
  double best_e = std::numeric_limits<double>::infinity();
  for (size_t p = 0; p < P; ++p) {
    const double e = excess(p, reached);
    if (e < best_e) best_e = e, a.compromise = int64_t(p);
  }
  return a;
}

}  // namespace triax::studies::calibration
