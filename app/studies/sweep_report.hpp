// The sweep's own files in DIR:
//   sweep.json  the manifest, written before any row runs: the table's keys, each row's
//               cells and full config (what --merge and resume compare against)
//   sweep.csv   one line per row: the row's cells, status (done / failed / pending), why,
//               E, nu, phi, psi, q_peak, eps1 at peak, wall seconds, and the series
//               envelope of its group (rows that differ only in sigma3)
//   sweep.h5    the same table, one dataset per column under /rows, and /envelopes
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/studies/farm.hpp"
#include "app/studies/sweep_table.hpp"

namespace triax::studies {

struct SweepManifest {
  std::vector<std::string> keys;
  struct Row {
    int index = 0;
    std::vector<std::string> values;
    std::string config_toml;
  };
  std::vector<Row> rows;
};

SweepManifest make_manifest(const SweepTable& table, const std::vector<SweepRow>& rows);
void write_manifest(const std::string& dir, const SweepManifest& m);  // atomically
// Throws std::runtime_error when absent or malformed.
SweepManifest read_manifest(const std::string& dir);

// Whether a finished row's record is for this config (ignoring test.threads, which does
// not change the result bits).
bool same_config(const std::string& toml_a, const std::string& toml_b);

struct SweepLine {
  int index = 0;
  std::vector<std::string> values;
  JobStatus status = JobStatus::Pending;
  std::string error;
  TestSummary summary;
  double wall_seconds = 0;
  int group = -1;  // index of the first row of its group (rows differing only in sigma3)
  double envelope_phi_deg = MacroParameters::nan;  // of the group's done rows (>= 2)
};

struct SweepReport {
  std::vector<std::string> keys;
  std::vector<SweepLine> lines;
};

// The report from the manifest and each row's record in DIR/row_NNNN/row.json (rows
// without a valid record for their config are pending).
SweepReport collect_report(const std::string& dir, const SweepManifest& m);
// Writes DIR/sweep.csv and DIR/sweep.h5 (both atomically). Throws std::runtime_error.
void write_report(const std::string& dir, const SweepReport& r);
std::string report_csv(const SweepReport& r);

}  // namespace triax::studies
