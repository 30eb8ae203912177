// One job on this worker: the test (from a shared prepared sample where possible, or
// continued from the checkpoint a killed run left), run in its folder through app/session
// as `triax run` runs (checkpoints too, when asked), and the completion record last.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/formats/checkpoint_file.hpp"
#include "app/session/run_directory.hpp"
#include "app/session/run_loop.hpp"
#include "app/studies/farm.hpp"
#include "app/studies/job_record.hpp"
#include "app/studies/sample_cache.hpp"
#include "engine/error.hpp"
#include "engine/macro.hpp"
#include "engine/packing_io.hpp"
#include "engine/world.hpp"

namespace triax::studies {

namespace fs = std::filesystem;

const char* job_status_name(JobStatus s) {
  switch (s) {
    case JobStatus::Pending:
      return "pending";
    case JobStatus::Done:
      return "done";
    case JobStatus::Failed:
      return "failed";
    case JobStatus::Stopped:
      return "stopped";
  }
  return "?";
}

namespace {
// The checkpoint a killed run of this job left in its directory (the last one, else the
// one before), checked whole and against the job's config; none: the row starts again
// (why is said on stderr: a damaged or foreign checkpoint is never continued).
ResumePoint row_resume_point(const FarmJob& job) {
  std::string why;
  std::error_code ec;
  for (const bool previous : {false, true}) {
    const std::string path = checkpoint_path(job.out_dir, previous);
    if (!fs::exists(path, ec)) continue;
    try {
      return load_resume_point(path, job.config);
    } catch (const CheckpointError& e) {
      why += (why.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  if (!why.empty())
    std::fprintf(stderr, "triax: warning: %s: %s; the row starts again\n", job.label.c_str(),
                 why.c_str());
  return {};
}

void run_row(const FarmJob& job, SampleCache* cache, const std::atomic<bool>* stop,
             const std::function<void(const CurvePoint&)>& on_point, FarmResult& r) {
  const TriaxConfig& cfg = job.config;
  const bool files = !job.out_dir.empty();
  ResumePoint resumed = files && job.resume ? row_resume_point(job) : ResumePoint{};
  std::shared_ptr<const World> prepared;
  if (cache && !resumed.test) prepared = cache->get(cfg, stop, &r.prepare_seconds);
  if (stop && stop->load()) {
    r.status = JobStatus::Stopped;
    r.error = "stopped before it started";
    return;
  }
  std::optional<RunDirectory> dir;
  if (files) {
    ensure_output_dir(job.out_dir);
    std::error_code ec;
    fs::remove(fs::path(job.out_dir) / "row.json", ec);  // a rerun: the old record goes first
    // Resumed: results.h5 rebuilt as it was at the checkpoint (as `triax resume` does).
    dir.emplace(resumed.test
                    ? RunDirectory::resume(job.out_dir, cfg, *resumed.test, resumed.snapshots, true)
                    : RunDirectory::create(job.out_dir, cfg));
  }
  if (resumed.test) r.resumed_from_step = resumed.test->world().step_count();
  auto test = resumed.test ? std::move(resumed.test)
              : prepared   ? std::make_unique<TriaxialTest>(cfg, *prepared)
                           : std::make_unique<TriaxialTest>(cfg);
  RunHooks hooks;
  if (on_point) hooks.on_point = [&](const TriaxialTest&, const CurvePoint& p) { on_point(p); };
  // A stopped row leaves a checkpoint (when asked for): a rerun continues it.
  const RunResult run = run_test(*test, dir ? &*dir : nullptr, {job.checkpoint, stop}, hooks);
  r.checkpoints = run.checkpoints;
  r.summary = run.summary;
  if (job.keep_curve) r.curve = test->curve();
  r.status = run.completed ? JobStatus::Done : run.stopped ? JobStatus::Stopped : JobStatus::Failed;
  r.error = run.error;
}
}  // namespace

FarmResult run_job(const FarmJob& job, SampleCache* cache, const std::atomic<bool>* stop,
                   const std::function<void(const CurvePoint&)>& on_point, int worker) {
  const auto t0 = std::chrono::steady_clock::now();
  FarmResult r;
  r.id = job.id;
  r.worker = worker;
  r.summary.sigma3 = job.config.test.sigma3;
  try {
    run_row(job, cache, stop, on_point, r);
  } catch (const SimulationError& e) {  // sample generation
    r.status = JobStatus::Failed;
    r.error = std::string("sample preparation failed: ") + e.what();
  } catch (const std::exception& e) {  // packing, config, results file, directory
    r.status = JobStatus::Failed;
    r.error = e.what();
  } catch (...) {
    r.status = JobStatus::Failed;
    r.error = "unknown error";
  }
  if (r.status == JobStatus::Pending) {
    r.status = JobStatus::Failed;
    r.error = "did not run";
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!job.out_dir.empty() && r.status != JobStatus::Stopped) {
    try {
      std::error_code ec;
      fs::create_directories(job.out_dir, ec);
      write_job_record(job.out_dir, r, job.config);
    } catch (const std::exception& e) {
      r.status = JobStatus::Failed;
      r.error = std::string("cannot write the record: ") + e.what();
    }
  }
  return r;
}

}  // namespace triax::studies
