// DIR/row.json: a job's completion record, written last and atomically (temporary file,
// then rename) so that a killed sweep never leaves a record for a row it did not finish.
// A sweep resumes by skipping rows whose record says done for the same config; `triax
// sweep --merge` builds the sweep table from these records.
#pragma once
#include <optional>
#include <string>

#include "app/studies/farm.hpp"

namespace triax::studies {

struct JobRecord {
  FarmResult result;        // no curve
  std::string config_toml;  // the config the job ran (to_toml)
};

std::string job_record_json(const FarmResult& r, const TriaxConfig& cfg);
// Writes dir/row.json atomically. Throws std::runtime_error.
void write_job_record(const std::string& dir, const FarmResult& r, const TriaxConfig& cfg);
// Reads dir/row.json; nullopt when absent or unreadable (a row not finished).
std::optional<JobRecord> read_job_record(const std::string& dir);
// Writes `text` to `path` through a temporary file in the same directory and rename().
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace triax::studies
