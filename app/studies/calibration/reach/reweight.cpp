#include "app/studies/calibration/reach/reweight.hpp"

#include <cmath>

#include "app/studies/calibration/reach/reach_files.hpp"

namespace triax::studies::calibration {

std::vector<WeightChange> weight_changes(const ReachResult& r, bool lower_conflicting) {
  std::vector<WeightChange> out;
  for (size_t k = 0; k < r.targets.size(); ++k) {
    const TargetReach& t = r.targets[k];
    if (t.verdict == Verdict::Reachable) continue;
    if (t.verdict == Verdict::Conflicting && !lower_conflicting) continue;
    WeightChange c;
    c.target = int(k);
    if (t.verdict == Verdict::Outside) {
      // The nearer of the DEM tests' and the trusted surrogate's nearest values.
      c.distance = t.nearest_dem_distance;
      c.reason = "nearest attained value (dem)";
      if (t.surrogate_trusted && t.nearest_sur_distance < c.distance) {
        c.distance = t.nearest_sur_distance;
        c.reason = "nearest attained value (surrogate)";
      }
    } else {
      c.distance = t.compromise_distance;
      c.reason = "its value where the targets come closest to holding together (" +
                 r.compromise_source + ")";
    }
    if (!std::isfinite(c.distance) || c.distance <= 1) continue;
    c.before = t.target.weight;
    c.after = t.target.weight / (c.distance * c.distance);
    out.push_back(c);
  }
  return out;
}

TargetTable with_weights(const TargetTable& table, const ReachResult& r,
                         const std::vector<WeightChange>& changes) {
  TargetTable t = table;
  for (const WeightChange& c : changes) {
    const ReachTarget& rt = r.targets[size_t(c.target)].target;
    t.rows[size_t(rt.row)].weight[static_cast<int>(rt.m)] = c.after;
  }
  return t;
}

nlohmann::json reach_report_section(const ReachResult& r, const std::vector<WeightChange>& changes,
                                    bool weights_kept, bool read_from_file) {
  using json = nlohmann::json;
  json v = json::array();
  for (const TargetReach& t : r.targets) {
    json with = json::array();
    for (int c : t.conflicts) with.push_back(r.targets[size_t(c)].target.label());
    v.push_back({{"target", t.target.label()},
                 {"verdict", verdict_name(t.verdict)},
                 {"basis", t.basis},
                 {"conflicts_with", with}});
  }
  json w = json::array();
  for (const WeightChange& c : changes)
    w.push_back({{"target", r.targets[size_t(c.target)].target.label()},
                 {"verdict", verdict_name(r.targets[size_t(c.target)].verdict)},
                 {"distance_tolerances", c.distance},
                 {"weight_before", c.before},
                 {"weight_after", weights_kept ? c.before : c.after},
                 {"lowered_to", c.after},
                 {"by", c.reason}});
  return {{"file", "reach.json"},
          {"read_from_file", read_from_file},
          {"level", r.level},
          {"design_size", r.design_size},
          {"verdicts", v},
          {"weights", weights_kept ? "kept (--keep-weights)" : "lowered for unreachable targets"},
          {"weight_changes", w}};
}

}  // namespace triax::studies::calibration
