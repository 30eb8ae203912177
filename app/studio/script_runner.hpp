// The studio's scripted mode (`triax-studio --script FILE`): a list of user actions applied
// between frames through the same calls the buttons make (the simulation thread's command
// queue, open/close replay, presets, tabs and menus), for soak tests and demos.
//
// One command a line; `#` starts a comment. Commands:
//   start | pause | resume | stop | reset     the Run panel's buttons (refused when the
//                                             button is disabled, e.g. pause while preparing)
//   keep-run                                  "Keep run as overlay"
//   preset labenne|quick|no-rolling           the Parameters panel's preset buttons
//   set KEY=VALUE                             edit one parameter (as `--set`), e.g.
//   sample.count=300 replay PATH | close-replay                "Open replay" / "Back to live";
//   replay waits until
//                                             the helper has opened the file or failed
//   scrub K                                   the replay's snapshot slider; waits for the snapshot
//   keep-file PATH                            "Overlay" (a results.h5 as a kept run); waits
//   open-dialog runs|files|sweep|lessons|kept a bottom-right tab, or the first kept run's menu
//   close-dialog                              closes menus, back to the first tab
//   wait-frames N | wait-seconds S            let the GUI and the engine run
//   wait-state idle|preparing|running|paused|finished|failed [TIMEOUT_S]
//   expect-replay none|opening|open|failed    fail the script unless the replay is so
//   expect-kept N                             fail the script unless N runs are kept
//   rss [LABEL]                               print "triax-studio: rss ..." (VmRSS, fds, threads)
//   screenshot PATH                           save the window as PNG after this frame
//   save-results DIR | save-state DIR         the Files tab's Save results / the Run panel's
//                                             Save state into DIR; waits until it is written
//                                             (fails the script if the save failed)
//   wait-saved                                until no save is asked for or being written
//                                             (e.g. --save-state-at-strain's)
//   echo TEXT | quit
//   repeat N ... end                          (nested repeats allowed)
#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/studies/calibration/options.hpp"

namespace CLI {
class App;
}

namespace triax::studio {

class StudioApp;

struct ScriptCommand {
  std::string op;
  std::vector<std::string> args;
  int line = 0;
  int64_t count = 0;                // repeat
  std::vector<ScriptCommand> body;  // repeat
};

// This process's memory and handles, from /proc/self (the soak's figures).
struct ProcessUsage {
  long rss_kb = 0;
  int fds = 0;
  int threads = 0;
  int children = 0;  // processes whose parent is this one (a helper not reaped shows here)
};
ProcessUsage process_usage();

class ScriptRunner {
 public:
  // Parses the whole file first: a bad line is an error "FILE:LINE: ..." (throws).
  static ScriptRunner load(const std::string& path);
  static ScriptRunner parse(const std::string& text, const std::string& origin);

  // Once a frame, before StudioApp::frame(): runs commands until one waits for frames,
  // time or a state. False once the script has ended (finished, quit or failed).
  bool step(StudioApp& app);
  bool failed() const { return !failure_.empty(); }
  const std::string& failure() const { return failure_; }
  // Set by `screenshot PATH` for main() to take after this frame is drawn (then cleared).
  std::string screenshot;

 private:
  struct Frame {
    const std::vector<ScriptCommand>* list;
    size_t next = 0;
    int64_t left = 1;  // passes still to run through `list`
  };
  enum class Wait { None, Frames, Until, State, Replay, Kept, Snapshot, Saved };

  // Runs one command; false when it made the script wait.
  bool run(StudioApp& app, const ScriptCommand& c);
  bool waiting(StudioApp& app);
  void fail(const ScriptCommand& c, const std::string& why);

  std::string origin_;
  std::shared_ptr<std::vector<ScriptCommand>> program_;
  std::vector<Frame> stack_;
  bool ended_ = false;
  std::string failure_;

  Wait wait_ = Wait::None;
  const ScriptCommand* waiting_on_ = nullptr;
  int64_t frames_left_ = 0;
  std::string wait_state_;
  std::chrono::steady_clock::time_point deadline_{};
};

// -- The scripted calibration: `--calibrate TARGET.csv` and its --calibrate-* flags start
// the Calibrate panel's calibration at launch (with --quit-when-done: until it has ended).
struct CalibrateRequest {
  CalibrateRequest() { options.jobs = 2; }  // the panel's default
  // As `triax calibrate`: target_path (--calibrate), curves_path (--calibrate-curves; either,
  // or both), free, bounds, out_dir (empty: studio-out/calibration-<time>), jobs, ...
  studies::CalibrationOptions options;
  bool no_sensitivity = false;
  bool apply = false;      // Apply when it has ended (done or stopped with a result)
  double stop_after = -1;  // press Stop this many seconds after the start
  bool requested() const { return !options.target_path.empty() || !options.curves_path.empty(); }
};
void add_calibrate_options(CLI::App& cli, CalibrateRequest& r);
// Shows the request in the panel's fields and starts it; false + app.message on bad input
// (target file line/column, free key, bound).
bool start_calibration(StudioApp& app, const CalibrateRequest& r);

}  // namespace triax::studio
