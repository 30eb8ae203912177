// The studio's reference-curve CSV reader (assets/reference/*.csv).
#include "app/studio/reference_data.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

TRIAX_FUZZ_TEXT(text) {
  (void)triax::studio::parse_reference_csv(text, "fuzz", "fuzz.csv");
}
