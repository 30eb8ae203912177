// One job on this worker: the test (from a shared prepared sample where possible, or
// continued from the checkpoint a killed run left), its outputs as `triax run` writes them
// (checkpoints too, when asked), and the completion record last.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/formats/checkpoint_file.hpp"
#include "app/formats/config_file.hpp"
#include "app/formats/results_file.hpp"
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
constexpr int64_t kChunk = 200;  // steps between stop checks, as `triax run`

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

void run_test(const FarmJob& job, SampleCache* cache, const std::atomic<bool>* stop,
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
  const fs::path out(job.out_dir);
  std::unique_ptr<ResultsWriter> writer;
  std::optional<Checkpointer> checkpointer;
  if (files) {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw std::runtime_error("cannot create '" + job.out_dir + "': " + ec.message());
    fs::remove(out / "row.json", ec);  // a rerun: the old record goes first
    // Resumed: results.h5 rebuilt as it was at the checkpoint (as `triax resume` does).
    const std::string old_results = resumed.test ? set_aside_results(job.out_dir) : "";
    writer = std::make_unique<ResultsWriter>((out / "results.h5").string(), cfg);
    if (resumed.test) restore_results(*writer, old_results, *resumed.test, resumed.snapshots, true);
    checkpointer.emplace(job.checkpoint, job.out_dir, cfg, !resumed.test);
  }
  if (resumed.test) r.resumed_from_step = resumed.test->world().step_count();
  auto test = resumed.test ? std::move(resumed.test)
              : prepared   ? std::make_unique<TriaxialTest>(cfg, *prepared)
                           : std::make_unique<TriaxialTest>(cfg);
  TestEvents ev;
  ev.on_record = [&](const CurvePoint& p) {
    if (writer) writer->append_curve(p);
    if (on_point) on_point(p);
  };
  if (writer) {
    ev.on_snapshot_due = [&]() { writer->write_snapshot(test->snapshot()); };
    ev.on_stage = [&](Stage from, Stage to) {
      if (from == Stage::Isotropic && to == Stage::Shear)
        writer->write_fabric("isotropic", test->fabric());
    };
  }
  test->set_events(ev);
  std::string sim_error;
  try {
    while (test->advance(kChunk)) {
      if (checkpointer) checkpointer->after_chunk(*test, *writer);
      if (stop && stop->load()) {
        if (checkpointer) checkpointer->save(*test, *writer);  // a rerun continues here
        test->request_stop("interrupted by signal");
      }
    }
  } catch (const SimulationError& e) {
    sim_error = e.what();
  }
  if (checkpointer) r.checkpoints = checkpointer->written();
  r.summary = test->summary();
  if (job.keep_curve) r.curve = test->curve();
  if (test->stage() == Stage::Done) {
    r.status = JobStatus::Done;
  } else if (!sim_error.empty()) {
    r.status = JobStatus::Failed;
    r.error = sim_error;
  } else if (stop && stop->load()) {
    r.status = JobStatus::Stopped;
    r.error = test->progress().message;
  } else {
    r.status = JobStatus::Failed;
    r.error = test->progress().message;
  }
  if (writer) {
    // Whatever happened, write what was recorded (as `triax run`).
    writer->write_fabric("final", test->fabric());
    writer->write_summary(r.summary);
    writer->flush();
    writer.reset();
    write_curve_csv((out / "curve.csv").string(), test->curve());
    write_text_file((out / "summary.json").string(), summary_json(r.summary));
  }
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
    run_test(job, cache, stop, on_point, r);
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
