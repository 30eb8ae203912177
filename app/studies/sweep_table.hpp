// Sweep tables: which configs a sweep runs. Two forms, both validated before anything runs:
//   CSV   a header of config keys (material.beta,test.sigma3_kpa), one row per test, values
//         as for --set (a value with commas in [ ] or in "quotes"); '#' lines are comments.
//   TOML  a grid (file name ending .toml): each key a list -> the Cartesian product, the
//         first key varying slowest; a key with a single value is fixed for every row.
//           material.beta = [0, 0.05, 0.1, 0.15]
//           test.sigma3_kpa = [100, 200, 300]
// Each row's config is the base config with the row's cells applied as --set overrides
// (parse_config / load_config_file), so a row is exactly `triax run --config BASE --set ...`.
// Rows are numbered from 0 (DIR/row_0000, --task-index 0).
#pragma once
#include <string>
#include <vector>

#include "app/formats/config_file.hpp"
#include "engine/triaxial_config.hpp"

namespace triax::studies {

// A bad table: the message names the file, the row (and its line) and the column. The CLI
// maps it to exit code 2, as a ConfigError.
class TableError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

struct SweepTable {
  std::string origin;                            // file name, for messages
  std::vector<std::string> keys;                 // columns
  std::vector<std::vector<std::string>> values;  // [row][column], as for --set
  std::vector<int> lines;                        // source line of each row (CSV), 0 for a grid
};

// Throws TableError (syntax, ragged rows, empty cells, duplicate or unknown keys).
SweepTable parse_sweep_csv(const std::string& text, const std::string& origin);
SweepTable parse_sweep_grid(const std::string& toml_text, const std::string& origin);
// By extension: .toml is a grid, anything else CSV. Throws TableError.
SweepTable load_sweep_table(const std::string& path);

struct SweepRow {
  int index = 0;
  std::vector<std::string> sets;  // "key=value" per column
  TriaxConfig config;
};

// The base config (file, or the defaults when `base_path` is empty, plus `base_sets`) with
// each row's cells. Every cell is checked on its own first, so that an error names its row
// and column; then the whole row (cross-key ranges). Throws TableError / ConfigError.
std::vector<SweepRow> build_sweep_rows(const std::string& base_path,
                                       const std::vector<std::string>& base_sets,
                                       const SweepTable& table);

// The same over a config in memory (the studio's edited config).
std::vector<SweepRow> build_sweep_rows(const TriaxConfig& base, const SweepTable& table);

// "row_0007": the directory of row k under the sweep's output directory.
std::string row_dir_name(int index);

}  // namespace triax::studies
