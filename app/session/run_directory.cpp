#include "app/session/run_directory.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "app/formats/checkpoint_file.hpp"
#include "app/formats/results_file.hpp"
#include "app/session/checkpointing.hpp"
#include "engine/world.hpp"

namespace triax {

namespace fs = std::filesystem;

namespace {
std::string results_path(const std::string& dir) {
  return (fs::path(dir) / "results.h5").string();
}
std::string aside_path(const std::string& dir) {
  return (fs::path(dir) / "results_before_resume.h5").string();
}

// Moves DIR/results.h5 aside (DIR/results_before_resume.h5, unless a resume already did)
// and returns that path: the resumed run writes a new results.h5.
std::string set_aside_results(const std::string& dir) {
  const fs::path results = results_path(dir);
  const fs::path aside = aside_path(dir);
  std::error_code ec;
  // A resume that was itself stopped left the original aside: keep that one.
  if (!fs::exists(aside, ec) && fs::exists(results, ec)) fs::rename(results, aside, ec);
  if (ec) throw std::runtime_error(results.string() + ": cannot move aside: " + ec.message());
  return aside.string();
}
}  // namespace

void ensure_output_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + dir + "': " + ec.message());
  if (access(dir.c_str(), W_OK) != 0)
    throw std::runtime_error("output directory '" + dir + "' is not writable");
}

RunDirectory::RunDirectory(std::string dir, const TriaxConfig& cfg)
    : dir_(std::move(dir)),
      results_(std::make_unique<ResultsWriter>(results_path(dir_), cfg)),
      xdmf_((fs::path(dir_) / "results.xdmf").string(), "results.h5") {
  // An index with no snapshot yet: the file is there from the start, as results.h5 is
  // (and an older run's index in this directory is gone).
  write_text_file((fs::path(dir_) / "results.xdmf").string(), xdmf_.document());
}

RunDirectory::RunDirectory(RunDirectory&&) noexcept = default;
RunDirectory& RunDirectory::operator=(RunDirectory&&) noexcept = default;
RunDirectory::~RunDirectory() = default;

RunDirectory RunDirectory::create(const std::string& dir, const TriaxConfig& cfg) {
  ensure_output_dir(dir);
  // Another run's checkpoints would continue that run into this folder, and the results.h5
  // a stopped resume of it set aside would be taken for this run's.
  std::error_code ec;
  fs::remove(checkpoint_path(dir), ec);
  fs::remove(checkpoint_path(dir, true), ec);
  fs::remove(aside_path(dir), ec);
  return RunDirectory(dir, cfg);
}

RunDirectory RunDirectory::resume(const std::string& dir, const TriaxConfig& cfg,
                                  const TriaxialTest& test, size_t snapshots, bool quiet) {
  ensure_output_dir(dir);
  const std::string old_results = set_aside_results(dir);
  RunDirectory d(dir, cfg);
  d.restore(old_results, test, snapshots, quiet);
  return d;
}

ResultsAtCheckpoint read_results_at_checkpoint(const std::string& path, size_t snapshots,
                                               const TriaxConfig* same_config) {
  ResultsAtCheckpoint r;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    r.problem = "no results.h5 from before the checkpoint";
    return r;
  }
  try {
    const ResultsReader old(path);
    if (same_config) check_same_config(old.config(), *same_config, path);
    const size_t have = old.snapshot_count();
    for (size_t k = 0; k < snapshots && k < have; ++k) r.snapshots.push_back(old.snapshot(k));
    if (r.snapshots.size() < snapshots)
      r.problem = path + " held " + std::to_string(have) + " of the " + std::to_string(snapshots) +
                  " snapshots written before the checkpoint";
    r.isotropic = old.fabric("isotropic");
  } catch (const std::exception& e) {  // ResultsError; CheckpointError: another run's
    r.problem = e.what();
  }
  return r;
}

std::string results_before_checkpoint(const std::string& dir) {
  std::error_code ec;
  const std::string aside = aside_path(dir);
  return fs::exists(aside, ec) ? aside : results_path(dir);
}

void RunDirectory::restore(const std::string& old_results, const TriaxialTest& test,
                           size_t snapshots, bool quiet) {
  for (const CurvePoint& p : test.curve()) append_curve(p);
  ResultsAtCheckpoint old;
  if (snapshots > 0 || !test.curve().empty()) {
    old = read_results_at_checkpoint(old_results, snapshots);
    for (const Snapshot& s : old.snapshots) write_snapshot(s);
    if (!test.curve().empty() && old.isotropic) write_fabric("isotropic", *old.isotropic);
  }
  if (!old.problem.empty())
    std::fprintf(stderr,
                 "triax: warning: %s; results.h5 has the whole curve but only %zu of the %zu "
                 "snapshots before the checkpoint\n",
                 old.problem.c_str(), old.snapshots.size(), snapshots);
  else if (!quiet)
    std::fprintf(stderr, "resume: step %lld, %zu curve rows and %zu snapshots carried over\n",
                 static_cast<long long>(test.world().step_count()), test.curve().size(),
                 old.snapshots.size());
  results_->flush();
  std::error_code ec;
  if (old.problem.empty()) fs::remove(old_results, ec);
}

void RunDirectory::append_curve(const CurvePoint& p) {
  results_->append_curve(p);
}

void RunDirectory::write_snapshot(const Snapshot& s) {
  results_->write_snapshot(s);
  xdmf_.add(s);
}

void RunDirectory::write_fabric(const std::string& when, const Fabric& f) {
  results_->write_fabric(when, f);
}

void RunDirectory::finish(const TestSummary& summary, const std::vector<CurvePoint>& curve,
                          const Fabric* final_fabric) {
  if (!results_) throw std::logic_error(dir_ + ": the run folder is already finished");
  if (final_fabric) results_->write_fabric("final", *final_fabric);
  results_->write_summary(summary);
  results_->flush();
  results_.reset();
  write_curve_csv((fs::path(dir_) / "curve.csv").string(), curve);
  write_text_file((fs::path(dir_) / "summary.json").string(), summary_json(summary));
}

size_t RunDirectory::snapshot_count() const {
  return results_ ? results_->snapshot_count() : xdmf_.entries().size();
}

void write_run_directory(const std::string& dir, const RecordedRun& run,
                         const std::function<void(StateWriter&)>& state) {
  RunDirectory d = RunDirectory::create(dir, run.config);
  for (const CurvePoint& p : run.curve) d.append_curve(p);
  for (const auto& s : run.snapshots) d.write_snapshot(*s);
  if (run.fabric_isotropic) d.write_fabric("isotropic", *run.fabric_isotropic);
  d.finish(run.summary, run.curve, run.fabric_final);
  if (state)
    write_session_checkpoint(checkpoint_path(dir), run.config, state, run.snapshots.size());
}

}  // namespace triax
