#include "app/cli/run_session.hpp"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "app/cli/progress_line.hpp"
#include "app/formats/results_file.hpp"
#include "app/formats/xdmf_file.hpp"
#include "engine/error.hpp"
#include "engine/state_hash.hpp"
#include "engine/world.hpp"
#include "render/frame_recorder.hpp"

namespace triax {

namespace fs = std::filesystem;

namespace {
std::atomic<bool> g_interrupted{false};  // written only by the signal handler
extern "C" void on_signal(int) {
  g_interrupted.store(true);
}

// Steps per advance() chunk: short enough to react to Ctrl-C and print progress.
constexpr int64_t kChunk = 200;
}  // namespace

const std::atomic<bool>& install_interrupt_flag() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  return g_interrupted;
}

void ensure_output_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + dir + "': " + ec.message());
  if (access(dir.c_str(), W_OK) != 0)
    throw std::runtime_error("output directory '" + dir + "' is not writable");
}

SessionResult run_session(const TriaxConfig& cfg, const SessionOptions& opt,
                          const World* prepared) {
  ensure_output_dir(opt.out_dir);
  const fs::path out(opt.out_dir);
  SessionResult result;
  // A checkpoint is checked whole before results.h5 is touched (a bad one changes nothing).
  ResumePoint resumed = opt.resume_from.empty()
                            ? ResumePoint{}
                            : load_resume_point(opt.resume_from, cfg, opt.allow_other_engine);
  const std::string old_results = opt.resume_from.empty() ? "" : set_aside_results(opt.out_dir);
  ResultsWriter writer((out / "results.h5").string(), cfg);
  if (resumed.test)
    restore_results(writer, old_results, *resumed.test, resumed.snapshots, opt.quiet);
  Checkpointer checkpointer(opt.checkpoint, opt.out_dir, cfg, !resumed.test);
  std::unique_ptr<render::FrameRecorder> movie;
  if (!opt.movie.empty()) {
    render::RecorderOptions ro;
    ro.view = render::View::Both;
    ro.movie_path = opt.movie;
    movie = std::make_unique<render::FrameRecorder>(ro);
  }
  std::unique_ptr<TriaxialTest> test = resumed.test ? std::move(resumed.test)
                                       : prepared   ? std::make_unique<TriaxialTest>(cfg, *prepared)
                                                    : std::make_unique<TriaxialTest>(cfg);
  ProgressLine progress(opt.label, opt.quiet);
  TestEvents ev;
  // Movie frames at every curve point (0.1 % strain by default), stored snapshots at the
  // coarser snapshot interval.
  ev.on_record = [&](const CurvePoint& p) {
    writer.append_curve(p);
    if (movie) movie->add(test->snapshot());
  };
  XdmfIndex xdmf((out / "results.xdmf").string(), "results.h5");  // ParaView, beside it
  ev.on_snapshot_due = [&]() {
    const Snapshot s = test->snapshot();
    writer.write_snapshot(s);
    xdmf.add(s);
  };
  ev.on_stage = [&](Stage from, Stage to) {
    if (from == Stage::Isotropic && to == Stage::Shear)
      writer.write_fabric("isotropic", test->fabric());
  };
  test->set_events(ev);
  try {
    while (test->advance(kChunk)) {
      progress.update(*test);
      checkpointer.after_chunk(*test, writer);
      if (opt.interrupted && opt.interrupted->load()) checkpointer.save(*test, writer);
      if (opt.interrupted && opt.interrupted->load()) test->request_stop("interrupted by signal");
    }
  } catch (const SimulationError& e) {
    result.error = e.what();
  }
  progress.update(*test, true);
  if (test->stage() == Stage::Done) {
    result.completed = true;
  } else if (result.error.empty()) {
    result.error = test->progress().message;
  }
  // Whatever happened, write what was recorded.
  writer.write_fabric("final", test->fabric());
  result.summary = test->summary();
  result.state_hash = state_hash(test->world());
  result.checkpoints = checkpointer.written();
  writer.write_summary(result.summary);
  writer.flush();
  write_curve_csv((out / "curve.csv").string(), test->curve());
  write_text_file((out / "summary.json").string(), summary_json(result.summary));
  if (movie) movie->finish();
  progress.finish(result.completed ? "done" : "stopped: " + result.error);
  return result;
}

}  // namespace triax
