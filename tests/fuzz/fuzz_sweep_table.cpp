// `triax sweep --table`: the CSV and TOML-grid readers, then every row built over the
// default config (each cell validated as a --set override, then the row's cross-key ranges).
// The first byte picks the form so that one corpus covers both.
#include "app/studies/sweep_table.hpp"
#include "engine/triaxial_config.hpp"
#include "tests/fuzz/fuzz_harness.hpp"

TRIAX_FUZZ_TEXT(input) {
  if (input.empty()) return;
  const bool grid = (static_cast<unsigned char>(input[0]) & 1) != 0;
  const std::string text = input.substr(1);
  const triax::studies::SweepTable table = grid
                                               ? triax::studies::parse_sweep_grid(text, "fuzz.toml")
                                               : triax::studies::parse_sweep_csv(text, "fuzz.csv");
  // A grid's product can be large by design (its size is the user's choice); building
  // rows costs a config validation each, so keep the check to tables a fuzz input can
  // reach quickly.
  if (table.values.size() > 256) return;
  (void)triax::studies::build_sweep_rows(triax::TriaxConfig{}, table);
}
