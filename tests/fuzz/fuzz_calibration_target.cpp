// `triax calibrate --target`: the laboratory table reader. Besides not crashing, a table it
// accepts must hold what the calibration relies on: every sigma3 finite, > 0 and unique,
// every target finite and in its range (SI units: E in Pa), every weight finite and >= 0.
#include <cmath>
#include <set>

#include "app/studies/calibration/target_table.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

using triax::studies::Measure;

TRIAX_FUZZ_TEXT(text) {
  const triax::studies::TargetTable t = triax::studies::parse_target_table(text, "fuzz.csv");
  std::set<double> seen;
  for (const auto& row : t.rows) {
    if (!(std::isfinite(row.sigma3) && row.sigma3 > 0) || !seen.insert(row.sigma3).second)
      __builtin_trap();
    for (int m = 0; m < triax::studies::kMeasures; ++m) {
      const auto mm = static_cast<Measure>(m);
      if (!(std::isfinite(row.w(mm)) && row.w(mm) >= 0)) __builtin_trap();
      if (!row.has(mm)) continue;
      if (!t.has(mm) || !std::isfinite(row.get(mm))) __builtin_trap();
      const double v = row.get(mm);
      if ((mm == Measure::E && !(v > 0)) || (mm == Measure::Nu && !(v > -1 && v < 0.5)) ||
          (mm == Measure::Phi && !(v > 0 && v < 90)) ||
          (mm == Measure::Psi && !(v > -90 && v < 90)))
        __builtin_trap();
    }
  }
}
