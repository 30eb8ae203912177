// Macro parameters of a drained triaxial test from its recorded curve (paper §5, Fig. 6).
#pragma once
#include <limits>
#include <vector>

#include "engine/curve.hpp"
#include "engine/modulus_window.hpp"

namespace triax {

struct MacroParameters {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double young_modulus = nan;        // Pa, least-squares slope of q-eps1 over `modulus`
  double secant_modulus_1pct = nan;  // Pa, q(1 %) / 1 %
  double poisson_ratio = nan;        // from d(epsv)/d(eps1) = 1 - 2 nu over the same points
  double peak_friction_deg = nan;    // sin(phi) = (s1 - s3) / (s1 + s3) at peak
  double dilatancy_deg = nan;        // sin(psi) = -d / (2 - d), d the steepest dilatant slope
  double peak_deviator = nan;        // Pa
  double axial_strain_at_peak = nan;
  double characteristic_strain = nan;  // eps1 at minimum volume (largest epsv)
  double characteristic_epsv = nan;
  ModulusFit modulus;  // the points E and nu were fitted over
};

// E and nu over the window `w` picks (modulus_window.hpp); the rest does not depend on it.
MacroParameters extract_macro(const std::vector<CurvePoint>& curve, const ModulusWindow& w = {});

// Whether a shear curve, read so far, is past what extract_macro takes of its strength:
// the largest q and the largest stress ratio (phi) lie at least past_strain behind its last
// point, q has fallen q_drop below its peak, the steepest dilatancy window (psi) ended at
// least past_strain behind, and the latest window dilates at most `slowdown` times as fast.
// A test can end there (test.stop_past_peak): phi and psi are then those of the longer
// shear unless the curve peaked or dilated faster again later, which dense samples past
// their peak do not (Labenne at 100-300 kPa: ends near eps1 = 9-10 % of 15 %).
struct StrengthWindowRule {
  double past_strain = 0.03;
  double q_drop = 0.05;
  double slowdown = 0.8;
};
bool strength_window_closed(const std::vector<CurvePoint>& curve,
                            const StrengthWindowRule& rule = {});

struct MohrCircle {
  double sigma1 = 0, sigma3 = 0;  // Pa at peak
};

struct CoulombEnvelope {
  double friction_angle_deg = MacroParameters::nan;  // tau = sigma tan(phi), through the origin
  double rms_misfit = MacroParameters::nan;          // Pa, of circle radius vs tangent distance
};

// Least-squares line through the origin tangent to the circles.
CoulombEnvelope fit_envelope(const std::vector<MohrCircle>& circles);

}  // namespace triax
