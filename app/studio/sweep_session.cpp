#include "app/studio/sweep_session.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "app/studies/sweep_report.hpp"

namespace triax::studio {

namespace fs = std::filesystem;
using namespace triax::studies;

SweepTable one_key_table(const std::string& key, const std::string& values) {
  // The values as a CSV of one column: one per line.
  std::string csv = key + "\n";
  std::string cur;
  int depth = 0;
  for (char c : values + ",") {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth == 0) {
      const auto b = cur.find_first_not_of(" \t");
      if (b != std::string::npos) csv += cur.substr(b) + "\n";
      cur.clear();
      continue;
    }
    cur += c;
  }
  return parse_sweep_csv(csv, "sweep " + key);
}

SweepSession::SweepSession(const SweepTable& table, std::vector<SweepRow> rows, std::string out_dir,
                           int jobs)
    : manifest_(make_manifest(table, rows)), out_dir_(std::move(out_dir)) {
  // One numeric key: plot against its values; otherwise against the row number.
  bool numeric = table.keys.size() == 1;
  for (const auto& v : table.values) {
    char* end = nullptr;
    std::strtod(v[0].c_str(), &end);
    numeric = numeric && end && *end == '\0';
  }
  x_label_ = numeric ? table.keys[0] : "row";
  const int n_jobs = std::max(1, jobs);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  std::vector<FarmJob> farm_jobs;
  for (SweepRow& r : rows) {
    if (r.config.test.threads == 0)
      r.config.test.threads = static_cast<int>(std::max(1u, cores / static_cast<unsigned>(n_jobs)));
    SweepRowView v;
    v.index = r.index;
    for (const std::string& s : r.sets) v.label += (v.label.empty() ? "" : " ") + s;
    const auto& cell = table.values[static_cast<size_t>(r.index)];
    for (const std::string& c : cell) v.cells += (v.cells.empty() ? "" : ", ") + c;
    v.x = numeric ? std::strtod(cell[0].c_str(), nullptr) : r.index;
    v.dir = (fs::path(out_dir_) / row_dir_name(r.index)).string();
    v.config = r.config;
    v.summary.sigma3 = r.config.test.sigma3;
    rows_.push_back(v);
    FarmJob j;
    j.id = r.index;
    j.config = r.config;
    j.out_dir = v.dir;
    j.label = "row " + std::to_string(r.index);
    j.keep_curve = false;  // the curve arrives point by point
    farm_jobs.push_back(std::move(j));
  }
  thread_ = std::thread([this, farm_jobs = std::move(farm_jobs), n_jobs]() mutable {
    run(std::move(farm_jobs), n_jobs);
  });
}

SweepSession::~SweepSession() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

std::string SweepSession::message() const {
  std::lock_guard lock(mu_);
  return message_;
}

void SweepSession::run(std::vector<FarmJob> jobs, int n_jobs) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string msg;
  try {
    fs::create_directories(out_dir_);
    write_manifest(out_dir_, manifest_);
    FarmOptions fo;
    fo.jobs = n_jobs;
    fo.stop = &stop_;
    auto farm = make_local_farm(fo);
    auto row = [&](int64_t id) -> SweepRowView& { return rows_[static_cast<size_t>(id)]; };
    FarmEvents ev;
    ev.on_started = [&](int64_t id, int) {
      std::lock_guard lock(mu_);
      row(id).running = true;
      ++serial_;
    };
    ev.on_point = [&](int64_t id, const CurvePoint& p) {
      std::lock_guard lock(mu_);
      row(id).curve.push_back(p);
      ++serial_;
    };
    ev.on_finished = [&](const FarmResult& r) {
      std::lock_guard lock(mu_);
      SweepRowView& v = row(r.id);
      v.running = false;
      v.status = r.status;
      v.error = r.error;
      v.summary = r.summary;
      v.wall_seconds = r.wall_seconds;
      ++serial_;
    };
    const auto results = farm->run(jobs, ev);
    write_report(out_dir_, collect_report(out_dir_, manifest_));
    int done = 0, failed = 0;
    for (const auto& r : results) {
      done += r.status == JobStatus::Done;
      failed += r.status == JobStatus::Failed;
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream m;
    m << "sweep: " << done << " done, " << failed << " failed";
    if (done + failed < static_cast<int>(results.size()))
      m << ", " << results.size() - done - failed << " stopped";
    m.precision(3);
    m << " in " << s << " s; " << out_dir_ << "/sweep.csv";
    msg = m.str();
  } catch (const std::exception& e) {
    msg = std::string("sweep failed: ") + e.what();
  }
  {
    std::lock_guard lock(mu_);
    message_ = msg;
    ++serial_;
  }
  finished_.store(true);
}

bool SweepSession::poll(std::vector<SweepRowView>& rows) {
  std::lock_guard lock(mu_);
  if (serial_ == seen_) return false;
  seen_ = serial_;
  rows = rows_;
  return true;
}

}  // namespace triax::studio
