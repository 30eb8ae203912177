// What a calibration is asked to do: the one set of settings that `triax calibrate`'s flags
// (app/cli/calibrate_command.cpp) and the studio's Calibrate panel both fill in, then how
// this process runs it (threads, quiet, stop flag, observer).
#pragma once
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace triax::studies {

struct CalibrationEvents;

struct CalibrationOptions {
  // -- what to fit, and where (the CLI's flags, the panel's fields)
  std::string out_dir;
  std::string config_origin;  // the base config's file (report; "" when none)
  std::string target_path;    // the laboratory table (--target), or "" with curves only
  std::string curves_path;    // measured curves (--target-curves), or ""
  std::vector<std::string> free{"kn", "alpha", "mu", "beta", "eta"};
  std::vector<std::string> bounds;  // "key=lo:hi"
  int jobs = 1;                     // DEM tests at once
  double budget_minutes = 60;       // search; the verification comes after
  int64_t screen_count = -1;        // -1: automatic (count / 5 when >= 1000), 0: none
  double elastic_strain = 0.01;     // shear strain of the elastic levels
  int refine_evaluations = 60;      // NLopt candidates at most
  // staged: the paper's phases (Gauss-Newton, space mapping, BOBYQA); surrogate: a design and
  // a least-squares trust region on modelled residuals, screen then full (search/surrogate.hpp)
  std::string strategy = "staged";
  bool sensitivity = true;        // after the verification: DIR/figures/sensitivity.csv
  std::vector<std::string> laws;  // --laws: one calibration per contact law, compared
  // The reach first (app/studies/calibration/reach/): its verdicts before the search, and
  // unreachable targets' weights lowered to what the model gives unless keep_weights.
  bool reach = true;
  bool keep_weights = false;
  bool lower_conflicting = false;  // conflicting targets lowered too (outside ones always)
  int reach_samples = 0;           // design size; 0: automatic

  // -- how this process runs it (not part of the journal's identity)
  int threads_per_test = 0;  // engine threads of each test (0: the config's)
  // Engine threads of a sample the calibration grows (its tests wait for it, so the cores
  // they would use are free); 0: threads_per_test. The thread count does not change the bits.
  int growth_threads = 0;
  bool quiet = false;
  const std::atomic<bool>* stop = nullptr;  // SIGINT / Stop: keep the best, write outputs
  // An observer of the progress (the studio), or null; see events.hpp.
  const CalibrationEvents* events = nullptr;
};

}  // namespace triax::studies
