// A sweep run from the studio: the rows go through the evaluation farm (app/studies) on a
// background thread; the GUI thread polls a copy of each row's state (curve points as they
// arrive, status, macro results). No ImGui here. Outputs as `triax sweep` writes them:
// DIR/row_NNNN/ (replayable results.h5), DIR/sweep.csv and sweep.h5 at the end.
#pragma once
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/studies/farm.hpp"
#include "app/studies/sweep_report.hpp"
#include "app/studies/sweep_table.hpp"

namespace triax::studio {

struct SweepRowView {
  int index = 0;
  std::string label;  // "material.beta=0.06"
  std::string cells;  // "0.06" (the row's values)
  double x = 0;       // the swept value (one numeric key), else the row index
  std::string dir;    // DIR/row_NNNN
  studies::JobStatus status = studies::JobStatus::Pending;
  bool running = false;
  std::string error;
  std::vector<CurvePoint> curve;
  TestSummary summary;  // when done (or failed)
  double wall_seconds = 0;
  TriaxConfig config;
};

class SweepSession {
 public:
  // Starts at once. `jobs` rows at once; rows whose test.threads is 0 get a share of the
  // cores each.
  SweepSession(const studies::SweepTable& table, std::vector<studies::SweepRow> rows,
               std::string out_dir, int jobs);
  ~SweepSession();  // stops and joins
  SweepSession(const SweepSession&) = delete;
  SweepSession& operator=(const SweepSession&) = delete;

  void stop() { stop_.store(true); }
  bool finished() const { return finished_.load(); }
  const std::string& out_dir() const { return out_dir_; }
  const std::string& x_label() const { return x_label_; }
  std::string message() const;  // the end: "12 done, 0 failed in 95 s" or the error

  // Brings `rows` (the GUI's copy) up to date; returns whether anything changed.
  bool poll(std::vector<SweepRowView>& rows);

 private:
  void run(std::vector<studies::FarmJob> jobs, int n_jobs);

  studies::SweepManifest manifest_;
  std::string out_dir_;
  std::string x_label_;
  std::atomic<bool> stop_{false}, finished_{false};
  mutable std::mutex mu_;
  std::vector<SweepRowView> rows_;  // under mu_
  uint64_t serial_ = 0;             // bumped on every change, under mu_
  uint64_t seen_ = ~uint64_t{0};    // the GUI's last copy (GUI thread only)
  std::string message_;             // under mu_
  std::thread thread_;
};

// "KEY=v1,v2,v3" (the studio's scripted mode and its key/values fields) as a one-column
// table. Throws studies::TableError.
studies::SweepTable one_key_table(const std::string& key, const std::string& values);

}  // namespace triax::studio
