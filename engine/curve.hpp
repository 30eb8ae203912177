// One recorded point of a triaxial test (compression positive, SI units).
#pragma once
#include <cstdint>

namespace triax {

struct CurvePoint {
  int64_t step = 0;
  double time = 0;    // s
  double eps1 = 0;    // axial strain
  double epsv = 0;    // volumetric strain
  double eps3 = 0;    // mean lateral strain
  double sigma1 = 0;  // Pa
  double sigma3 = 0;  // Pa (mean of the four lateral walls)
  double q = 0;       // deviator sigma1 - sigma3 (Pa)
  double p = 0;       // mean stress (sigma1 + 2 sigma3) / 3 (Pa)
  double porosity = 0;
  double coordination = 0;
  double unbalanced = 0;
  double sliding_fraction = 0;  // sliding contacts / contacts
  double rolling_fraction = 0;  // rolling-plastic contacts / contacts
};

}  // namespace triax
