// `triax calibrate --target-curves`: the measured-curve reader. Besides not crashing, a file
// it accepts must hold what curve_misfit relies on: every sigma3 finite, > 0 and unique
// among the curves; eps1 finite, in [0, 1) and rising within a curve; the quantity arrays as
// long as eps1; every quantity present has >= 2 points and a finite scale > 0.
#include <cmath>
#include <set>

#include "app/studies/calibration/target_curves.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

using namespace triax::studies;

TRIAX_FUZZ_TEXT(text) {
  const TargetCurves t = parse_target_curves(text, "fuzz.csv");
  std::set<double> seen;
  for (const TargetCurve& c : t.curves) {
    if (!(std::isfinite(c.sigma3) && c.sigma3 > 0) || !seen.insert(c.sigma3).second)
      __builtin_trap();
    for (size_t i = 0; i < c.eps1.size(); ++i)
      if (!(c.eps1[i] >= 0 && c.eps1[i] < 1) || (i > 0 && !(c.eps1[i] > c.eps1[i - 1])))
        __builtin_trap();
    for (int q = 0; q < kCurveQuantities; ++q) {
      if (c.value[q].size() != c.eps1.size()) __builtin_trap();
      const int n = c.count(CurveQuantity(q));
      if (n == 1) __builtin_trap();
      if (n >= 2 && !(std::isfinite(c.scale(CurveQuantity(q))) && c.scale(CurveQuantity(q)) > 0))
        __builtin_trap();
    }
  }
}
