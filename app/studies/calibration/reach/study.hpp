// `triax reach` on its own: the reach phase (reach.hpp) with a calibration's parts around
// it (parameter space, levels and their samples, the journal in DIR/journal.jsonl, the
// evaluator), and its files (reach_files.hpp). A rerun with the same arguments replays
// every finished test from the journal; `triax calibrate --out DIR` with the same config,
// free keys, bounds and targets reads DIR/reach.json instead of running the design again.
#pragma once
#include "app/studies/calibration/calibration.hpp"
#include "app/studies/calibration/reach/reach.hpp"

namespace triax::studies {

struct ReachOutcome {
  int exit_code = 0;  // 0 done, 3 stopped before the design was complete
  calibration::ReachResult result;
};

// Throws ConfigError (bad --free / --bounds, or nothing the level measures is targeted),
// std::runtime_error (the output directory).
ReachOutcome run_reach(const TriaxConfig& base, const CalibrationTargets& targets,
                       const CalibrationOptions& opt, Evaluator& evaluator);

}  // namespace triax::studies
