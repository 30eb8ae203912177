// Everything that defines one drained triaxial test. A run is a plain function of this
// config (and the seed in it). SI units inside; kPa conversions happen at the edges.
#pragma once
#include <cstdint>
#include <string>

#include "engine/material.hpp"
#include "engine/modulus_window.hpp"
#include "engine/vec.hpp"

namespace triax {

struct SampleConfig {
  int64_t count = 10648;
  double porosity = 0.40;  // target porosity after radius expansion
  double r_min = 0.043;    // m
  double r_max = 0.175;    // m
  // Truncated Weibull radius distribution; the defaults fit (maximum likelihood) the radii of
  // the shared 10,648-sphere packing (many small grains, a tail up to r_max).
  double weibull_shape = 1.0;    // k
  double weibull_scale = 0.014;  // lambda (m)
  uint64_t seed = 1;
  Vec3 size = Vec3(2.0, 4.0, 2.0);  // prism (m), axial direction along y
  std::string packing_file;         // if set, start from this packing instead
};

struct TestConfig {
  double sigma3 = 100e3;           // confining pressure (Pa)
  double axial_strain_max = 0.15;  // stop of the shear stage
  // End the shear earlier, once the peak and the steepest dilatancy are behind
  // (strength_window_closed in macro.hpp): phi and psi as to axial_strain_max, in ~2/3 of
  // the steps. Calibration searches use it; a user's test runs the whole shear by default.
  // Not kept in a checkpoint: the config it is resumed with says it.
  bool stop_past_peak = false;
  double inertial_number = 1e-3;    // sets the axial strain rate
  double strain_rate = 0;           // 1/s; if > 0 it overrides the inertial number
  double record_interval = 1e-3;    // axial strain between curve points
  double snapshot_interval = 0.01;  // axial strain between stored full snapshots (0: none)
  double small_strain = 0.005;      // E and nu fit range of the small_strain rule
  // The points E and nu are fitted over (modulus_window.hpp). A reading of the curve, not of
  // the run: a checkpoint does not keep it, the config it is resumed with says it.
  ModulusRule modulus_rule = ModulusRule::SmallStrain;
  double modulus_q_from = 0.15;    // rule elastic: from this fraction of q_ref ...
  double modulus_q_to = 0.3;       // ... up to this one
  double stress_tolerance = 0.01;  // isotropic stage: |sigma - sigma3| / sigma3
  // Friction during isotropic compression (deg), the test's mu restored for shear; < 0: the
  // material's mu throughout. Lower friction packs denser with more contacts (YADE's
  // compFricDegree): the state at the start of shear, not the shear law, changes.
  double compaction_mu_deg = -1;
  double unbalanced_tolerance = 0.01;
  double dt_safety = 0.8;   // dt = dt_safety * critical time step
  double dt = 0;            // s; if > 0 a fixed time step instead (benchmarks)
  double servo_gain = 0.5;  // fraction of the stress error corrected per step
  int64_t max_isotropic_steps = 400000;
  int threads = 0;  // engine threads, 0: all cores
};

inline ModulusWindow modulus_window(const TestConfig& t) {
  return {t.modulus_rule, t.small_strain, t.modulus_q_from, t.modulus_q_to};
}

struct TriaxConfig {
  Material material;
  WallMaterial wall;
  SampleConfig sample;
  TestConfig test;
};

}  // namespace triax
