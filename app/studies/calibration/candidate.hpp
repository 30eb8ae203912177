// What the calibration keeps of each evaluation: a DEM test (a row of calibration.csv) and
// a candidate, one parameter set at one level with all the target pressures (a row of
// candidates.csv). Shared by the evaluation, the search strategies and the report.
#pragma once
#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "app/studies/calibration/evaluator.hpp"
#include "app/studies/calibration/target_curves.hpp"
#include "app/studies/calibration/target_table.hpp"

namespace triax::studies::calibration {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// One DEM test of the calibration.
struct TestRecord {
  int64_t candidate = 0;
  std::string phase, level;
  std::vector<double> params;
  double sigma3 = 0;
  EvalResult result;           // without its curve (the curve terms are kept instead)
  std::string source = "run";  // run (this session), journal (an earlier one), reused
  bool counted = false;        // a finished DEM test (run or replayed), not one cut short
  double elapsed = 0;
  std::array<double, kMeasures> error{kNan, kNan, kNan, kNan};  // raw: rel, rel, deg, deg
  // Against the target curves (curve_misfit: a fraction of the measured scale), q and epsv.
  std::array<double, kCurveQuantities> curve_error{kNan, kNan};
};

// A candidate parameter set evaluated at one level (all target pressures).
struct Candidate {
  int64_t id = -1;  // -1: not evaluated (only u is meaningful)
  std::string phase, level;
  bool full = false, elastic = false;
  std::vector<double> u, x;  // unit coordinates, config values
  Eigen::VectorXd r;         // normalised, weighted residual per term (NaN: not measured)
  double objective = kInf;
  double max_term = kNan;  // largest |normalised term| (1 = at the tolerance)
  bool ok = false;
  double elapsed = 0;
};

}  // namespace triax::studies::calibration
