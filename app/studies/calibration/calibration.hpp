// `triax calibrate`: finds the micro parameters that make the numerical sand match a
// laboratory table (paper §6), then checks the result with an independent series.
//
// The folder, by concept (each file says more):
//   options.hpp          what the CLI and the studio panel ask for (one struct)
//   target_table, target_curves   the laboratory targets
//   parameter_space      the free keys, their bounds and unit coordinates
//   objective            parameters' test results -> normalised error terms, tolerances
//   levels               the fidelity levels and their samples (screen_elastic, screen,
//                        full_elastic, full; a sample per value of a free sample.* key)
//   evaluation, journal  candidates evaluated as batches on the evaluator (farm_evaluator,
//                        or any Evaluator), every DEM test journaled and replayed on resume
//   search/              staged Gauss-Newton, output space mapping, NLopt refinement
//   report/              calibration.csv / candidates.csv, verification series,
//                        sensitivity, calibrated.toml and report.json
//   run.cpp              the procedure of the paper's §6, from these parts
//   law_comparison       the same calibration once per contact law
// Details of the algorithm: README "Calibration".
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "app/studies/calibration/evaluator.hpp"
#include "app/studies/calibration/events.hpp"
#include "app/studies/calibration/objective.hpp"
#include "app/studies/calibration/options.hpp"
#include "app/studies/calibration/target_curves.hpp"
#include "app/studies/calibration/target_table.hpp"
#include "engine/triaxial_config.hpp"

namespace triax::studies {

struct CalibrationOutcome {
  int exit_code = 0;               // 0 done, 3 stopped early (outputs written), 1 failure
  std::vector<double> calibrated;  // values of the free keys
  int64_t runs = 0, replayed = 0;
  bool verified = false;
  bool within_tolerance = false;
};

// A calibration's targets as the user names them (the CLI's --target / --target-curves, the
// studio panel's two files): a table and/or measured curves.
struct CalibrationTargets {
  TargetTable table;    // the table's rows, then the curves' pressures it lacks
  TargetCurves curves;  // empty without curves
  std::string table_path, curves_path;
  // What the report and the journal name as the target: the table's file, else the curves'.
  std::string origin() const { return table_path.empty() ? curves_path : table_path; }
  bool has_curves() const { return !curves_path.empty(); }
};
// Either path may be empty, not both. Throws TargetError (the file, line and column).
CalibrationTargets load_calibration_targets(const std::string& table_path,
                                            const std::string& curves_path);

// Throws ConfigError (bad --free / --bounds) and std::runtime_error (output directory).
// opt.target_path / curves_path are not read: `targets` holds what they name.
CalibrationOutcome run_calibration(const TriaxConfig& base, const CalibrationTargets& targets,
                                   const CalibrationOptions& opt, Evaluator& evaluator);
// A table already in memory (its origin names it), no curves.
CalibrationOutcome run_calibration(const TriaxConfig& base, const TargetTable& target,
                                   const CalibrationOptions& opt, Evaluator& evaluator);

}  // namespace triax::studies
