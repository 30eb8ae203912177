// The reach phase: a space-filling design (search/design.hpp) over the free parameters, run
// at the screening level through the calibration's Evaluation (journaled, replayed on
// resume, farmed), then for every target the attained range, the nearest attained value and
// a verdict (verdict.hpp) from the DEM points and from a response surface per target
// (response_surface.hpp) evaluated densely inside the bounds; the verdict says which of the
// two it rests on.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "app/studies/calibration/evaluation.hpp"
#include "app/studies/calibration/levels.hpp"
#include "app/studies/calibration/reach/verdict.hpp"

namespace triax::studies::calibration {

struct ReachSettings {
  int samples = 0;             // design size; 0: automatic (reach_design_size)
  uint64_t seed = 1;           // of the design
  size_t dense_points = 8192;  // surrogate predictions inside the bounds
};

// 4 per free parameter plus 4, at least 8: enough for a linear-plus-squares surface per
// target with room for its leave-one-out check.
int reach_design_size(size_t free_parameters);

// One DEM test of the design (a row of reach.csv).
struct ReachTest {
  int64_t candidate = 0;
  std::vector<double> x;  // the free keys' values
  double sigma3 = 0;
  bool ok = false;
  std::string error, source;
  double e = kNan, nu = kNan, phi = kNan, psi = kNan;  // Pa, -, degrees
};

// One target's result.
struct TargetReach {
  ReachTarget target;
  Verdict verdict = Verdict::Outside;
  std::string basis;                      // "dem", "surrogate", "dem and surrogate", "dem (...)"
  std::vector<int> conflicts;             // target indices
  double dem_min = kNan, dem_max = kNan;  // attained by the DEM tests
  double nearest_dem = kNan, nearest_dem_distance = kNan;  // value, |z| (tolerances)
  int64_t nearest_candidate = -1;
  std::vector<double> nearest_dem_x;
  std::string surrogate = "none";  // the surface's kind
  double surrogate_loo = kNan;     // its leave-one-out error, in tolerances
  bool surrogate_trusted = false;  // loo <= 1 tolerance
  double sur_min = kNan, sur_max = kNan;
  double nearest_sur = kNan, nearest_sur_distance = kNan;
  std::vector<double> nearest_sur_x;
  // At the compromise point (the closest to meeting every target some point meets): the
  // value and its |z|; what a calibration can expect of this target together with the rest.
  double compromise = kNan, compromise_distance = kNan;
};

struct ReachResult {
  std::string level;     // the level the design ran at
  std::string identity;  // reach_identity(): what decides the result
  int design_size = 0;
  uint64_t seed = 1;
  Tolerances tolerances;           // the objective's: what "meets" means
  bool complete = false;           // every design test finished (not stopped)
  int64_t runs = 0, replayed = 0;  // DEM tests run this session / replayed from the journal
  std::vector<std::string> free_keys;
  std::vector<ReachTest> tests;
  std::vector<TargetReach> targets;
  std::vector<double> compromise_x;  // empty: none
  std::string compromise_source;     // "dem" or "surrogate"
  int reachable() const;
  int conflicting() const;
  int outside() const;
};

// What decides a reach: the base config, the free keys and bounds, the level, the design,
// and the targets (values, weights). Two reaches with the same identity give the same result.
std::string reach_identity(const ParameterSpace& space, const Level& level,
                           const std::vector<ReachTarget>& targets, const ReachSettings& s,
                           double elastic_strain);

// Runs the design at `levels.screen()` (the elastic one when only E and nu are targeted),
// phase "reach", and judges every target of `objective`'s table that the level measures.
ReachResult run_reach_phase(Evaluation& ev, Levels& levels, const ParameterSpace& space,
                            const Objective& objective, const ReachSettings& s,
                            double elastic_strain, const Log& log);

// One line per target on the log ("reach: E at 100 kPa  reachable (dem) ...").
void log_reach(const ReachResult& r, const Log& log);

}  // namespace triax::studies::calibration
