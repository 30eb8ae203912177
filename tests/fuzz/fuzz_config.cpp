// The TOML config: parse (toml++), --set overrides and validation.
#include "app/formats/config_file.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

TRIAX_FUZZ_TEXT(text) {
  const triax::TriaxConfig c = triax::parse_config(text, "fuzz");
  // What parses must print and parse back (the config travels as TOML in results.h5 and
  // checkpoints).
  const triax::TriaxConfig back = triax::parse_config(triax::to_toml(c), "fuzz-roundtrip");
  if (triax::to_toml(back) != triax::to_toml(c)) std::abort();
}
