// The calibration's tables, rewritten after every batch: DIR/calibration.csv and
// DIR/calibration.h5 (/evaluations), one row per DEM test with its parameters, measures and
// raw errors; DIR/candidates.csv, one row per candidate with its objective and the best so
// far (the first figure: error against candidate).
#pragma once
#include <filesystem>
#include <string>

#include "app/formats/table_file.hpp"
#include "app/studies/calibration/evaluation.hpp"

namespace triax::studies::calibration {

Table evaluations_table(const Evaluation& ev);
Table candidates_table(const Evaluation& ev);
// Throws std::runtime_error (the file).
void write_tables(const std::filesystem::path& dir, const Evaluation& ev, const TriaxConfig& base,
                  const std::string& target_origin);

}  // namespace triax::studies::calibration
