// The reference-curve CSV reader (studio and triax plot) (assets/reference/*.csv).
#include "app/plots/reference_data.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

TRIAX_FUZZ_TEXT(text) {
  (void)triax::plots::parse_reference_csv(text, "fuzz", "fuzz.csv");
}
