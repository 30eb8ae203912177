// The curves the Calibrate workspace shows, shaped from a progress snapshot (no ImGui):
// the verification series when there is one, else the best candidate's tests, one curve
// per pressure; and the lines that draw a target row's lab values over them.
#pragma once
#include <string>
#include <vector>

#include "app/studies/calibration/target_table.hpp"
#include "app/studio/calibrate_session.hpp"

namespace triax::studio {

struct ShownCurve {
  double sigma3 = 0;
  SharedCurve curve;
  MacroParameters macro;
};

// By rising sigma3; `what` says whose curves they are.
std::vector<ShownCurve> best_curves(const CalibrationProgress& v, std::string* what);

// The strain the curves reach (at least 0.5 %).
double curves_end(const std::vector<ShownCurve>& shown);

// A target row's lab values as lines up to eps1 = x_end: the initial modulus (to 60 % of
// the peak, or 0.5 %) and the peak deviator on q; 1 - 2 nu to 1 % and the dilatancy slope
// through the shown curve's minimum volume on epsv. Empty where the row has no such value.
struct LabLines {
  std::vector<double> modulus_x, modulus_q;  // E
  double peak_q = NAN;                       // from phi
  std::vector<double> nu_x, nu_epsv;         // nu
  std::vector<double> psi_x, psi_epsv;       // psi
};
LabLines lab_lines(const studies::TargetRow& r, const std::vector<ShownCurve>& shown, double x_end);

}  // namespace triax::studio
