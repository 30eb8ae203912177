// What a calibration does with the reach's verdicts: an unreachable target keeps pulling
// the search towards a value no parameter set gives, at the cost of the targets it could
// meet. By default its weight is lowered to what the model can give: scaled by 1/d^2, d
// the distance in tolerances of the value the model comes nearest with (an outside target:
// the nearest attained value alone; a conflicting one: its value at the compromise point),
// so that value counts as one tolerance would. Reachable targets keep their weights, and by
// default so do conflicting ones: a conflict found on a design of a few points per
// parameter is a warning, not evidence enough to change the objective (on the Labenne
// table a 14-point design in six parameters lowered E's weights 130 times);
// `--lower-conflicting` lowers them too.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "app/studies/calibration/reach/reach.hpp"
#include "app/studies/calibration/target_table.hpp"

namespace triax::studies::calibration {

struct WeightChange {
  int target = 0;       // in ReachResult::targets
  double distance = 0;  // tolerances, > 1
  double before = 1, after = 1;
  std::string reason;  // what the distance is of
};

// The changes the reach calls for (none for a reachable target or a distance <= 1).
std::vector<WeightChange> weight_changes(const ReachResult& r, bool lower_conflicting = false);
// The table with those changes made.
TargetTable with_weights(const TargetTable& table, const ReachResult& r,
                         const std::vector<WeightChange>& changes);
// The report's "reach" section: the verdicts, and the weights changed (or, kept, the ones
// that would have been).
nlohmann::json reach_report_section(const ReachResult& r, const std::vector<WeightChange>& changes,
                                    bool weights_kept, bool read_from_file);

}  // namespace triax::studies::calibration
