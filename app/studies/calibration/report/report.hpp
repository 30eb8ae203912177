// The calibration's result files: DIR/calibrated.toml (the base config with the calibrated
// values, runnable by `triax series` as is) and DIR/report.json (targets, tolerances, free
// parameters, runs by level, the best candidate on the calibration's own sample and the
// verification), and the verification table printed on stdout.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "app/studies/calibration/evaluation.hpp"

namespace triax::studies::calibration {

// What the report names beside the evaluation's records.
struct ReportContext {
  std::filesystem::path dir;
  const TriaxConfig* base = nullptr;
  std::string config_origin, target_origin, curves_origin;  // curves: "" when none
  bool screening = false;
  int64_t screen_count = 0;
  std::string evaluator;       // its describe()
  double search_elapsed = -1;  // the calibration clock when the search ended (-1: now)
  // The sample the verification and calibrated.toml use: the search's full-level packing
  // (sample.packing_file, written relative to dir when it lies under it), or "" to grow it
  // from the [sample] keys.
  std::string packing;
  // report.json's "identifiability" (identifiability_json), or null.
  nlohmann::json identifiability;
};

void write_calibrated_toml(const ReportContext& ctx, const ParameterSpace& space,
                           const Candidate& best);
// from/calibrated.toml copied to to/calibrated.toml, its relative sample.packing_file
// rewritten to lead to the same packing (--laws: the better law's set in the parent folder).
void copy_calibrated_toml(const std::filesystem::path& from, const std::filesystem::path& to);
// Why the search ended: "interrupted", "budget", "converged" (every term of the best within
// its tolerance) or "stalled" (the phases ended with budget left and a term outside its
// tolerance: the search found no better point, which is not a converged calibration).
std::string stop_reason(bool interrupted, bool over_budget, const Candidate& best);
// `verification`: verify()'s report (empty: not run); `verified`: it completed.
void write_report_json(const ReportContext& ctx, const Evaluation& ev, const Candidate& best,
                       const nlohmann::json& verification, bool verified,
                       const std::string& stopped_by);
// The verification series against the targets, one line per pressure (stdout).
void print_verification(const nlohmann::json& verification, bool curves);

}  // namespace triax::studies::calibration
