// The reach's files: DIR/reach.json (design, verdicts, ranges, nearest values, conflicts,
// surrogate checks, the compromise point) and DIR/reach.csv (one row per design test: the
// free keys, sigma3, E, nu, phi, psi). reach.json reads back into a ReachResult (without
// its tests), so a calibration can take a reach that was already made.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/studies/calibration/reach/reach.hpp"

namespace triax::studies::calibration {

nlohmann::json reach_json(const ReachResult& r);
// Throws std::runtime_error (the file cannot be written).
void write_reach_files(const std::filesystem::path& dir, const ReachResult& r);
// DIR/reach.json when it exists, parses, and has this identity; nullopt otherwise.
std::optional<ReachResult> read_reach_json(const std::filesystem::path& dir,
                                           const std::string& identity);

}  // namespace triax::studies::calibration
