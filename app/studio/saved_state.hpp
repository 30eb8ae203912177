// The studio's run folders: Save results, Save state and Continue from checkpoint. Both
// saves write, off the GUI and simulation threads, the folder `triax run` leaves, through
// the same writer (app/session/run_directory.hpp): DIR/results.h5, results.xdmf, curve.csv
// and summary.json of the run so far. Save state copies the running test's whole state at
// the next step boundary (SimulationThread::save_state) and adds DIR/checkpoint.h5 (app/
// session/checkpointing.hpp), so that `triax resume DIR` continues it bitwise. Continue
// loads a checkpoint.h5 (every dataset checked, its config and engine version too), puts
// its config into the parameters panel and hands the restored test to the simulation
// thread, which runs it on from there.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "app/studio/simulation_thread.hpp"

namespace triax::studio {

class StudioApp;

// The GUI's side of saving and continuing (StudioApp::saved_states).
struct SavedStateUi {
  std::string dir;            // Save state's DIR (empty: runs/<date>-<time>, one per run)
  std::string continue_path;  // DIR, or a checkpoint.h5 file
  bool waiting = false;       // a SaveState was sent; its answer is not handled yet
  uint64_t answered = 0;      // serial of the last SavedState handled
  std::string writing_dir;    // where the state being written goes
  std::string last_dir;       // where the last state was written
  int saves = 0;              // states handed to the writer
  // The default DIR chosen for run `auto_dir_run`: another run gets a new one.
  std::string auto_dir;
  uint64_t auto_dir_run = 0;
};

// Save results: writes app.results_dir from the current run's record in the background
// (StudioApp::saving).
void request_save_results(StudioApp& app);
// Asks the simulation thread for its state (written to app.saved_states.dir when it comes):
// at the next step boundary, or (at_strain > 0, scripted mode) at the first one of the
// shear past eps1 = at_strain.
void request_save_state(StudioApp& app, double at_strain = 0);
// Every frame: hands an arrived state to the background writer (StudioApp::saving).
void poll_saved_state(StudioApp& app);
// Loads DIR/checkpoint.h5 (or the file) and continues it in the simulation thread. A
// damaged, truncated or foreign checkpoint is refused with the reader's message (in the
// status bar); the studio and its current run stay as they were. Returns success.
bool continue_from_checkpoint(StudioApp& app, const std::string& where);

// --- the files (no GUI) -------------------------------------------------------------------
// Writes the run folder of `rec` (a run still going is summarised as it is); returns the
// message ("saved ..." or "save failed: ...").
std::string write_saved_results(const std::string& dir, const RunRecord& rec,
                                const SimulationStatus& st);
// Writes the run folder and DIR/checkpoint.h5; returns the message ("saved state ..." or
// "save state failed: ...").
std::string write_saved_state(const std::string& dir, const SavedState& s);
// The test of a checkpoint (DIR or its checkpoint.h5) restored with `threads` threads,
// and what DIR/results.h5 kept before it (snapshots, isotropic fabric). Throws
// std::runtime_error (CheckpointError: the reader's message) when it cannot be continued.
std::shared_ptr<ContinuedRun> load_checkpoint(const std::string& where, int threads,
                                              std::string* note);
// "runs/20261216-181502": a fresh directory name under the working directory.
std::string default_state_dir();

}  // namespace triax::studio
