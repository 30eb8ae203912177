#include "app/studio/calibrate_curves.hpp"

#include <algorithm>
#include <cmath>

#include "app/studio/reference_data.hpp"

namespace triax::studio {

using studies::Measure;

std::vector<ShownCurve> best_curves(const CalibrationProgress& v, std::string* what) {
  std::vector<ShownCurve> out;
  if (!v.verification.empty()) {
    *what = "verification series of the calibrated set";
    for (const CalibrationVerifyRow& r : v.verification)
      out.push_back({r.sigma3, r.curve, r.macro});
  } else {
    // The calibration's choice; before there is one (only the elastic phase has run while
    // phi/psi are targeted), the lowest error at any level.
    int64_t id = v.best_candidate;
    *what = "best candidate " + std::to_string(id);
    if (id < 0) {
      double best = CalibrationProgress::inf;
      for (const CalibrationCandidatePoint& c : v.candidates)
        if (c.ok && c.objective < best) best = c.objective, id = c.id;
      *what = "no candidate yet";
      for (const CalibrationCandidatePoint& c : v.candidates)
        if (c.id == id)
          *what = "lowest error so far: candidate " + std::to_string(id) + " (" + c.level + ")";
    }
    for (const CalibrationTestRow& r : v.tests)
      if (id >= 0 && r.candidate == id) {
        bool dup = false;
        for (const ShownCurve& c : out) dup = dup || c.sigma3 == r.sigma3;
        if (!dup) out.push_back({r.sigma3, r.curve, r.macro});
      }
  }
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.sigma3 < b.sigma3; });
  return out;
}

double curves_end(const std::vector<ShownCurve>& shown) {
  double x_end = 0.005;
  for (const ShownCurve& c : shown)
    if (c.curve)
      for (const CurvePoint& p : *c.curve) x_end = std::max(x_end, p.eps1);
  return x_end;
}

LabLines lab_lines(const studies::TargetRow& r, const std::vector<ShownCurve>& shown,
                   double x_end) {
  LabLines l;
  l.peak_q = r.has(Measure::Phi) ? peak_deviator_from_phi(r.get(Measure::Phi), r.sigma3) : NAN;
  if (r.has(Measure::E)) {
    const double E = r.get(Measure::E);
    const double e_lin =
        std::isfinite(l.peak_q) ? std::min(0.6 * l.peak_q / E, x_end) : std::min(0.005, x_end);
    l.modulus_x = {0.0, e_lin};
    l.modulus_q = {0.0, E * e_lin};
  }
  if (r.has(Measure::Nu)) {
    const double e1 = std::min(0.01, x_end);
    l.nu_x = {0.0, e1};
    l.nu_epsv = {0.0, (1 - 2 * r.get(Measure::Nu)) * e1};
  }
  if (r.has(Measure::Psi))
    for (const ShownCurve& s : shown)
      if (s.sigma3 == r.sigma3 && std::isfinite(s.macro.characteristic_strain) &&
          x_end > s.macro.characteristic_strain) {
        const double d = dilatant_slope_from_psi(r.get(Measure::Psi));
        const double x0 = s.macro.characteristic_strain, y0 = s.macro.characteristic_epsv;
        // One line per shown curve at that pressure (best_curves gives one).
        l.psi_x = {x0, x_end};
        l.psi_epsv = {y0, y0 + d * (x_end - x0)};
      }
  return l;
}

}  // namespace triax::studio
