// `triax calibrate`: finds the micro parameters that make the numerical sand match a
// laboratory table (paper §6), then checks the result with an independent series.
//
// Algorithm (details in README "Calibration"):
//   fidelity levels  screen_elastic / screen (a smaller sample, --screen-count spheres) and
//                    full_elastic / full (the config's sample); "elastic" levels shear only to
//                    test.axial_strain_max = elastic_strain (1 %): enough for E and nu.
//   common random numbers: each level's sample is generated once (frictionless growth from
//                    the base config) and every candidate starts from it (DIR/samples/).
//   1 elastic    Gauss-Newton on the elastic keys (kn, alpha) against E, nu (screen_elastic)
//   2 strength   Gauss-Newton on mu, beta, eta against phi, psi (screen)
//   3 joint      Gauss-Newton on every free key against every measure (screen)
//   4 full       output space mapping: the screen optimum on the full sample; the offset of
//                every residual (full - screen) there; Gauss-Newton on the screen level with
//                that offset added ("mapped", cheap tests); the new point on the full sample;
//                and so on, until within tolerance or no gain
//   5 refine     NLopt BOBYQA on the full level in normalised coordinates, until
//                --budget-minutes or the evaluation limit
//   verify       `triax series` of the calibrated set on a freshly prepared full sample
//   sensitivity  each free key alone around the result (paper Fig. 11), screen level
// Jacobians are forward differences evaluated as one batch (all candidates x pressures at
// once on the evaluator), every DEM test is journaled (resume).
#pragma once
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "app/studies/calibration_evaluator.hpp"
#include "app/studies/calibration_events.hpp"
#include "app/studies/target_curves.hpp"
#include "app/studies/target_table.hpp"
#include "engine/triaxial_config.hpp"

namespace triax::studies {

struct CalibrationOptions {
  std::string out_dir;
  std::string config_origin;  // the base config's file (report)
  std::string target_origin;  // the target file (report)
  // Measured curves (--target-curves), or null: one more error term per curve and quantity;
  // their pressures join the table's. Owned by the caller.
  const TargetCurves* curves = nullptr;
  std::string curves_origin;
  std::vector<std::string> free{"kn", "alpha", "mu", "beta", "eta"};
  std::vector<std::string> bounds;  // "key=lo:hi"
  double budget_minutes = 60;       // search; the verification comes after
  int64_t screen_count = -1;        // -1: automatic (count / 5 when >= 1000), 0: none
  double elastic_strain = 0.01;     // shear strain of the elastic levels
  int refine_evaluations = 60;      // NLopt candidates at most
  int threads_per_test = 0;         // engine threads of each test (0: the config's)
  bool sensitivity = true;          // after the verification: DIR/figures/sensitivity.csv
  bool quiet = false;
  const std::atomic<bool>* stop = nullptr;  // SIGINT: stop, keep the best, write outputs
  // An observer of the progress (the studio), or null; see calibration_events.hpp.
  const CalibrationEvents* events = nullptr;
};

// Acceptance tolerances the error terms are scaled by (the issue's: 10 % on E and nu,
// 1 degree on phi and psi; a curve's RMS misfit 10 % of its measured scale); a normalised
// term of 1 is exactly at the tolerance.
struct Tolerances {
  double e_rel = 0.10, nu_rel = 0.10, phi_deg = 1.0, psi_deg = 1.0, curve_rel = 0.10;
};

// One normalised error term of the objective (1 = exactly at the tolerance): E as
// ln(sim/lab) / tol (the relative error near 0, linear in ln kn), nu relative, phi and psi
// in degrees. NaN when `sim` is not finite (or E <= 0).
double normalised_term(Measure m, double sim, double target, const Tolerances& tol = {});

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
  // Sets opt.target_origin, opt.curves and opt.curves_origin (which then point into *this).
  void apply_to(CalibrationOptions& opt) const;
};
// Either path may be empty, not both. Throws TargetError (the file, line and column).
CalibrationTargets load_calibration_targets(const std::string& table_path,
                                            const std::string& curves_path);

// Throws ConfigError (bad --free / --bounds) and std::runtime_error (output directory).
CalibrationOutcome run_calibration(const TriaxConfig& base, const TargetTable& target,
                                   const CalibrationOptions& opt, Evaluator& evaluator);

}  // namespace triax::studies
