#include "app/studio/saved_state.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <future>

#include "app/formats/checkpoint_file.hpp"
#include "app/formats/config_file.hpp"
#include "app/formats/results_file.hpp"
#include "app/session/checkpointing.hpp"
#include "app/session/run_directory.hpp"
#include "app/studio/probe_process.hpp"
#include "app/studio/studio_app.hpp"
#include "engine/macro.hpp"

namespace triax::studio {

namespace fs = std::filesystem;

namespace {
std::string strain_text(double eps) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f %%", 100 * eps);
  return b;
}
}  // namespace

std::string default_state_dir() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y%m%d-%H%M%S", &tm);
  return (fs::path("runs") / b).string();
}

namespace {
RecordedRun recorded(const RunRecord& rec, const TestSummary& summary) {
  return {.config = rec.config,
          .curve = rec.curve,
          .snapshots = rec.snapshots,
          .fabric_isotropic = rec.fabric_isotropic.get(),
          .fabric_final = rec.fabric_final.get(),
          .summary = summary};
}
}  // namespace

std::string write_saved_results(const std::string& dir, const RunRecord& rec,
                                const SimulationStatus& st) {
  try {
    TestSummary summary;
    if (rec.summary) {
      summary = *rec.summary;
    } else {
      // Still running: summarise what has been recorded so far.
      summary.sigma3 = rec.config.test.sigma3;
      summary.macro = extract_macro(rec.curve, modulus_window(rec.config.test));
      summary.particles = rec.config.sample.count;
      summary.steps = st.progress.step;
      summary.status = "in progress (saved from the studio)";
    }
    write_run_directory(dir, recorded(rec, summary));
    return "saved " + dir + "/results.h5, results.xdmf, curve.csv, summary.json (" +
           std::to_string(rec.curve.size()) + " points, " + std::to_string(rec.snapshots.size()) +
           " snapshots)";
  } catch (const std::exception& e) {
    return std::string("save failed: ") + e.what();
  }
}

std::string write_saved_state(const std::string& dir, const SavedState& s) {
  try {
    if (!s.state) throw std::runtime_error(s.error);
    // The folder as `triax run` has it when its checkpoint is written: the curve, the
    // snapshots due so far and the isotropic fabric (and, for a reader of the stopped run,
    // the fabric and summary now), then the checkpoint, which records how many snapshots
    // results.h5 holds.
    TestSummary summary = s.summary;
    summary.status =
        "in progress (state saved from the studio at step " + std::to_string(s.progress.step) + ")";
    const MemoryArchive& state = *s.state;
    write_run_directory(dir, recorded(s.record, summary), [&](StateWriter& w) {
      for (const auto& [name, a] : state.arrays())
        w.put(name, a.type, a.bytes.empty() ? nullptr : a.bytes.data(), a.count);
    });
    return "saved state at step " + std::to_string(s.progress.step) + " (" +
           stage_name(s.progress.stage) + ", eps1 " + strain_text(s.progress.axial_strain) +
           ") in " + dir +
           ": checkpoint.h5, results.h5, results.xdmf, curve.csv, summary.json; `triax resume " +
           dir + "` or Continue from checkpoint goes on from there";
  } catch (const std::exception& e) {
    return std::string("save state failed: ") + e.what();
  }
}

std::shared_ptr<ContinuedRun> load_checkpoint(const std::string& where, int threads,
                                              std::string* note) {
  if (where.empty())
    throw std::runtime_error("no checkpoint given: type a run directory or its checkpoint.h5");
  fs::path path(where);
  std::error_code ec;
  if (fs::is_directory(path, ec)) path /= "checkpoint.h5";
  if (!fs::exists(path, ec))
    throw std::runtime_error(path.string() +
                             ": no checkpoint here (Save state, or `triax run "
                             "--checkpoint-every`, writes DIR/checkpoint.h5)");
  auto run = std::make_shared<ContinuedRun>();
  ResumePoint rp;
  try {
    run->config = checkpoint_config(path.string());
    run->config.test.threads = threads;
    rp = load_resume_point(path.string(), run->config);
  } catch (const ConfigError& e) {
    throw CheckpointError(path.string() + ": " + e.what());
  }
  run->test = std::move(rp.test);
  // The snapshots and fabric the run had written before the checkpoint, from results.h5
  // beside it (the original one if a `triax resume` had set it aside), if it is the same
  // run's: saving the continued run again then gives a complete results.h5.
  std::string missing;
  if (rp.snapshots > 0 || !run->test->curve().empty()) {
    ResultsAtCheckpoint old = read_results_at_checkpoint(
        results_before_checkpoint(path.parent_path().string()), rp.snapshots, &run->config);
    missing = old.problem;
    for (Snapshot& s : old.snapshots)
      run->snapshots.push_back(std::make_shared<const Snapshot>(std::move(s)));
    if (old.isotropic) run->fabric_isotropic = std::make_shared<const Fabric>(*old.isotropic);
  }
  if (note) {
    const Progress p = run->test->progress();
    *note = "continuing " + path.string() + " from step " + std::to_string(p.step) + " (" +
            stage_name(p.stage) + ", eps1 " + strain_text(p.axial_strain) + ", " +
            std::to_string(run->test->curve().size()) + " curve points)";
    if (!missing.empty()) *note += "; earlier snapshots not carried over: " + missing;
  }
  return run;
}

void request_save_results(StudioApp& app) {
  app.saving = std::async(std::launch::async, write_saved_results, app.results_dir,
                          app.sim.record(), app.live.status);
  app.say("saving the results to " + app.results_dir + " ...");
}

void request_save_state(StudioApp& app, double at_strain) {
  SavedStateUi& ui = app.saved_states;
  // A default directory per run: saving another run never overwrites this one's state.
  if (ui.dir.empty() || (ui.dir == ui.auto_dir && ui.auto_dir_run != app.live.run_id)) {
    ui.dir = ui.auto_dir = default_state_dir();
    ui.auto_dir_run = app.live.run_id;
  }
  ui.waiting = true;
  app.sim.save_state(at_strain);
  app.say(at_strain > 0
              ? "the state will be saved when the shear reaches eps1 = " + strain_text(at_strain)
              : "saving the state at the next step boundary ...");
}

void poll_saved_state(StudioApp& app) {
  SavedStateUi& ui = app.saved_states;
  if (!ui.waiting) return;
  const std::shared_ptr<const SavedState> s = app.sim.saved_state();
  if (!s || s->serial <= ui.answered) return;
  if (app.saving.valid()) return;  // another save is being written: this one next
  ui.answered = s->serial;
  ui.waiting = false;
  if (!s->state) {
    app.say("cannot save the state: " + s->error, true);
    return;
  }
  ui.writing_dir = ui.dir;
  ui.last_dir = ui.dir;
  ++ui.saves;
  app.say("writing the state at step " + std::to_string(s->progress.step) + " to " + ui.dir +
          " ...");
  app.saving = std::async(std::launch::async, write_saved_state, ui.dir, *s);
}

bool continue_from_checkpoint(StudioApp& app, const std::string& where) {
  if (app.saving.valid()) {
    app.say("a save is being written: continue when it is done", true);
    return false;
  }
  // The checkpoint is read first by a helper process (probe_process.hpp): a file that
  // crashes the HDF5 library ends the helper, and the session goes on.
  const ProbeResult probe = run_probe_process({kProbeCheckpointFlag, where}, 120);
  if (!probe.ok) {
    app.say("cannot continue from the checkpoint: " + probe.message, true);
    return false;
  }
  try {
    std::string note;
    std::shared_ptr<ContinuedRun> run = load_checkpoint(where, app.edit.test.threads, &note);
    app.close_replay();
    app.edit = run->config;  // the parameters panel shows the continued run's config
    app.live.config = run->config;
    app.view3d.set_reference(nullptr);
    app.sim.continue_run(std::move(run));
    app.say(note);
    return true;
  } catch (const std::exception& e) {
    app.say(std::string("cannot continue from the checkpoint: ") + e.what(), true);
    return false;
  }
}

}  // namespace triax::studio
