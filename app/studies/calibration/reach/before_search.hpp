// The reach as a calibration's first phase: run on the calibration's own Evaluation (the
// same journal, levels and farm), or read from DIR/reach.json when that file has the same
// identity (design, config, bounds, targets); the verdicts are logged before the search,
// and the weights the search should use are returned (lowered for unreachable targets
// unless --keep-weights).
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/studies/calibration/reach/reach.hpp"
#include "app/studies/calibration/reach/reweight.hpp"

namespace triax::studies::calibration {

struct ReachBeforeSearch {
  bool done = false;  // a reach was run or read (false: --no-reach, or stopped during it)
  bool read = false;  // read from DIR/reach.json
  ReachResult result;
  std::vector<WeightChange> changes;
  std::optional<TargetTable> lowered;     // the table to search with; nullopt: unchanged
  nlohmann::json report_section() const;  // null when not done
};

ReachBeforeSearch reach_before_search(Evaluation& ev, Levels& levels, const ParameterSpace& space,
                                      const Objective& objective, const CalibrationOptions& opt,
                                      const std::filesystem::path& dir, const Log& log);

// Adds the "reach" section to DIR/report.json (written by the report) when a reach was done.
void add_reach_to_report(const std::filesystem::path& dir, const ReachBeforeSearch& reach);

}  // namespace triax::studies::calibration
