#include "app/studio/script_runner.hpp"

#include <dirent.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "app/formats/config_file.hpp"
#include "app/studio/calibrate_state.hpp"
#include "app/studio/studio_app.hpp"

namespace triax::studio {

namespace {

constexpr double kActionTimeoutS = 120;  // replay / keep-file / scrub / wait-state default

std::vector<std::string> split(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

// The rest of the line after the command word (paths may hold spaces).
std::string rest_of(const std::string& line, const std::string& op) {
  const size_t at = line.find(op);
  std::string r = line.substr(at + op.size());
  const size_t b = r.find_first_not_of(" \t");
  const size_t e = r.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : r.substr(b, e - b + 1);
}

int64_t to_int(const std::string& s, const std::string& where) {
  size_t used = 0;
  int64_t v = 0;
  try {
    v = std::stoll(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || v < 0) throw std::runtime_error(where + ": not a count: '" + s + "'");
  return v;
}

double to_seconds(const std::string& s, const std::string& where) {
  size_t used = 0;
  double v = -1;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !(v >= 0)) throw std::runtime_error(where + ": not seconds: '" + s + "'");
  return v;
}

bool is_state_name(const std::string& s) {
  for (auto st : {RunState::Idle, RunState::Preparing, RunState::Running, RunState::Paused,
                  RunState::Finished, RunState::Failed})
    if (s == run_state_name(st)) return true;
  return false;
}

std::string replay_state(const StudioApp& app) {
  if (app.replay) return "open";
  if (app.replay_opening) return "opening";
  if (!app.replay_error.empty()) return "failed";
  return "none";
}

}  // namespace

ProcessUsage process_usage() {
  ProcessUsage u;
  if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f)) {
      long v = 0;
      if (std::sscanf(line, "VmRSS: %ld", &v) == 1) u.rss_kb = v;
      if (std::sscanf(line, "Threads: %ld", &v) == 1) u.threads = static_cast<int>(v);
    }
    std::fclose(f);
  }
  if (DIR* d = opendir("/proc/self/fd")) {
    while (const dirent* e = readdir(d))
      if (e->d_name[0] != '.') ++u.fds;
    closedir(d);
    --u.fds;  // the directory's own descriptor
  }
  const std::string self = std::to_string(getpid());
  if (DIR* d = opendir("/proc")) {
    while (const dirent* e = readdir(d)) {
      if (e->d_name[0] < '1' || e->d_name[0] > '9') continue;
      std::ifstream f(std::string("/proc/") + e->d_name + "/stat");
      std::string stat;
      std::getline(f, stat);
      // "pid (comm) state ppid ...": comm may hold spaces, so read after the last ')'.
      const size_t close = stat.rfind(')');
      if (close == std::string::npos) continue;
      std::istringstream rest(stat.substr(close + 1));
      std::string state, ppid;
      rest >> state >> ppid;
      if (ppid == self) ++u.children;
    }
    closedir(d);
  }
  return u;
}

ScriptRunner ScriptRunner::load(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot read the script");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse(ss.str(), path);
}

ScriptRunner ScriptRunner::parse(const std::string& text, const std::string& origin) {
  ScriptRunner r;
  r.origin_ = origin;
  r.program_ = std::make_shared<std::vector<ScriptCommand>>();
  std::vector<std::vector<ScriptCommand>*> open{r.program_.get()};
  std::vector<int> open_lines;
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (const size_t h = line.find('#'); h != std::string::npos) line.resize(h);
    const auto w = split(line);
    if (w.empty()) continue;
    const std::string where = origin + ":" + std::to_string(n);
    ScriptCommand c;
    c.op = w[0];
    c.line = n;
    const size_t nargs = w.size() - 1;
    auto need = [&](size_t lo, size_t hi) {
      if (nargs < lo || nargs > hi)
        throw std::runtime_error(where + ": '" + c.op + "' takes " + std::to_string(lo) +
                                 (hi != lo ? "-" + std::to_string(hi) : "") + " argument(s)");
    };
    const std::string& op = c.op;
    if (op == "start" || op == "pause" || op == "resume" || op == "stop" || op == "reset" ||
        op == "keep-run" || op == "close-replay" || op == "close-dialog" || op == "quit" ||
        op == "wait-saved") {
      need(0, 0);
    } else if (op == "preset") {
      need(1, 1);
      if (w[1] != "labenne" && w[1] != "quick" && w[1] != "no-rolling" &&
          w[1] != "labenne-calibrated" && w[1] != "labenne-hertz-calibrated")
        throw std::runtime_error(where +
                                 ": preset: labenne, quick, no-rolling, labenne-calibrated or "
                                 "labenne-hertz-calibrated, not '" +
                                 w[1] + "'");
      c.args = {w[1]};
    } else if (op == "set") {
      need(1, 1);
      if (w[1].find('=') == std::string::npos)
        throw std::runtime_error(where + ": set KEY=VALUE, not '" + w[1] + "'");
      c.args = {w[1]};
    } else if (op == "replay" || op == "keep-file" || op == "screenshot" || op == "echo" ||
               op == "save-results" || op == "save-state") {
      if (op != "echo") need(1, 1000);
      c.args = {rest_of(line, op)};
    } else if (op == "scrub" || op == "wait-frames" || op == "expect-kept") {
      need(1, 1);
      c.count = to_int(w[1], where);
    } else if (op == "wait-seconds") {
      need(1, 1);
      c.args = {w[1]};
      to_seconds(w[1], where);
    } else if (op == "wait-state") {
      need(1, 2);
      if (!is_state_name(w[1])) throw std::runtime_error(where + ": no run state '" + w[1] + "'");
      c.args = {w[1], nargs == 2 ? w[2] : std::to_string(kActionTimeoutS)};
      to_seconds(c.args[1], where);
    } else if (op == "expect-replay") {
      need(1, 1);
      if (w[1] != "none" && w[1] != "opening" && w[1] != "open" && w[1] != "failed")
        throw std::runtime_error(where + ": expect-replay none|opening|open|failed");
      c.args = {w[1]};
    } else if (op == "open-dialog") {
      need(1, 1);
      if (w[1] != "runs" && w[1] != "files" && w[1] != "sweep" && w[1] != "lessons" &&
          w[1] != "kept")
        throw std::runtime_error(where + ": open-dialog runs|files|sweep|lessons|kept");
      c.args = {w[1]};
    } else if (op == "rss") {
      c.args = {nargs ? rest_of(line, op) : std::string()};
    } else if (op == "repeat") {
      need(1, 1);
      c.count = to_int(w[1], where);
      open.back()->push_back(std::move(c));
      open.push_back(&open.back()->back().body);
      open_lines.push_back(n);
      continue;
    } else if (op == "end") {
      need(0, 0);
      if (open.size() == 1) throw std::runtime_error(where + ": 'end' without 'repeat'");
      open.pop_back();
      open_lines.pop_back();
      continue;
    } else {
      throw std::runtime_error(where + ": unknown command '" + op + "'");
    }
    open.back()->push_back(std::move(c));
  }
  if (open.size() > 1)
    throw std::runtime_error(origin + ":" + std::to_string(open_lines.back()) +
                             ": 'repeat' without 'end'");
  r.stack_.push_back({r.program_.get(), 0, 1});
  return r;
}

void ScriptRunner::fail(const ScriptCommand& c, const std::string& why) {
  failure_ = origin_ + ":" + std::to_string(c.line) + ": " + c.op + ": " + why;
  std::printf("triax-studio: script failed: %s\n", failure_.c_str());
  std::fflush(stdout);
  ended_ = true;
}

bool ScriptRunner::waiting(StudioApp& app) {
  const auto now = std::chrono::steady_clock::now();
  const bool late = now >= deadline_;
  const ScriptCommand& c = *waiting_on_;
  switch (wait_) {
    case Wait::None:
      return false;
    case Wait::Frames:
      if (--frames_left_ > 0) return true;
      break;
    case Wait::Until:
      if (!late) return true;
      break;
    case Wait::State:
      if (run_state_name(app.live.status.state) != wait_state_) {
        if (!late) return true;
        fail(c, "still " + std::string(run_state_name(app.live.status.state)) + ", not " +
                    wait_state_ + ", after " + c.args[1] + " s");
      }
      break;
    case Wait::Replay:
      if (app.replay_opening) {
        if (!late) return true;
        fail(c, "the replay did not open in time");
      }
      break;
    case Wait::Kept:
      if (!app.kept_loading.empty()) {
        if (!late) return true;
        fail(c, "the file was not read in time");
      }
      break;
    case Wait::Snapshot:
      if (app.replay && app.replay->loaded != app.replay->cursor) {
        if (!late) return true;
        fail(c, "the snapshot did not arrive in time");
      }
      break;
    case Wait::Saved:  // the state asked for, then its writer (StudioApp::frame says how)
      if (app.saved_states.waiting || app.saving.valid()) {
        if (!late) return true;
        fail(c, "the save was not written in time");
      } else if (app.message_is_error &&
                 (app.message.rfind("save", 0) == 0 || app.message.rfind("cannot save", 0) == 0)) {
        fail(c, app.message);  // "save failed: ...", "save state failed: ...", ...
      }
      break;
  }
  wait_ = Wait::None;
  return false;
}

bool ScriptRunner::step(StudioApp& app) {
  if (ended_) return false;
  if (waiting(app)) return true;
  if (ended_) return false;
  while (!stack_.empty()) {
    Frame& f = stack_.back();
    if (f.next == f.list->size()) {
      if (--f.left > 0) {
        f.next = 0;
        continue;
      }
      stack_.pop_back();
      continue;
    }
    const ScriptCommand& c = (*f.list)[f.next++];
    if (c.op == "repeat") {
      if (c.count > 0 && !c.body.empty()) stack_.push_back({&c.body, 0, c.count});
      continue;
    }
    if (!run(app, c)) return !ended_;
    if (ended_) return false;
  }
  ended_ = true;
  return false;
}

bool ScriptRunner::run(StudioApp& app, const ScriptCommand& c) {
  const std::string& op = c.op;
  const RunState s = app.live.status.state;
  auto until = [&](Wait w, double seconds) {
    wait_ = w;
    waiting_on_ = &c;
    deadline_ = std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(seconds));
    return false;
  };
  // The Run panel's buttons, enabled as there.
  auto refuse = [&](bool enabled) {
    if (!enabled) fail(c, std::string("the button is disabled (state ") + run_state_name(s) + ")");
    return !enabled;
  };
  if (op == "start") {
    app.start_run();
  } else if (op == "pause") {
    if (!refuse(s == RunState::Running)) app.sim.pause();
  } else if (op == "resume") {
    if (!refuse(s == RunState::Paused)) app.sim.resume();
  } else if (op == "stop") {
    if (!refuse(s == RunState::Running || s == RunState::Paused)) app.sim.stop();
  } else if (op == "reset") {
    if (!refuse(s != RunState::Idle)) app.sim.reset();
  } else if (op == "keep-run") {
    if (!refuse(!app.live.curve.empty() && !app.replay)) app.keep_current_run("");
  } else if (op == "preset") {
    apply_preset(app, c.args[0]);
  } else if (op == "set") {
    try {
      app.edit = parse_config(to_toml(app.edit), "script", {c.args[0]});
    } catch (const std::exception& e) {
      fail(c, e.what());
    }
  } else if (op == "replay") {
    if (refuse(!app.saving.valid())) return true;
    app.replay_path = c.args[0];
    app.open_replay(app.replay_path);
    return until(Wait::Replay, kActionTimeoutS);
  } else if (op == "close-replay") {
    app.close_replay();
  } else if (op == "scrub") {
    if (!app.replay) {
      fail(c, "no replay is open");
      return true;
    }
    app.load_replay_snapshot(static_cast<int>(c.count));
    return until(Wait::Snapshot, kActionTimeoutS);
  } else if (op == "keep-file") {
    if (refuse(!app.saving.valid())) return true;
    app.keep_results_file(c.args[0]);
    return until(Wait::Kept, kActionTimeoutS);
  } else if (op == "wait-saved") {
    return until(Wait::Saved, kActionTimeoutS);
  } else if (op == "save-results") {
    if (refuse(!app.saving.valid() && !app.live.curve.empty() && !app.replay)) return true;
    app.results_dir = c.args[0];
    request_save_results(app);
    return until(Wait::Saved, kActionTimeoutS);
  } else if (op == "save-state") {
    if (refuse(!app.saving.valid() && !app.saved_states.waiting &&
               (s == RunState::Running || s == RunState::Paused)))
      return true;
    app.saved_states.dir = c.args[0];
    request_save_state(app);
    return until(Wait::Saved, kActionTimeoutS);
  } else if (op == "open-dialog") {
    if (c.args[0] == "kept") {
      if (app.kept.empty()) {
        fail(c, "no kept run (keep one first)");
        return true;
      }
      app.select_tab = "runs";
      app.open_kept_menu = true;
      app.close_menus = false;
    } else {
      app.select_tab = c.args[0];
    }
    frames_left_ = 1;  // drawn (opened in this frame) before the next command
    return until(Wait::Frames, 0);
  } else if (op == "close-dialog") {
    app.close_menus = true;
    app.select_tab = "runs";
    frames_left_ = 1;
    return until(Wait::Frames, 0);
  } else if (op == "wait-frames") {
    if (c.count == 0) return true;
    frames_left_ = c.count;
    return until(Wait::Frames, 0);
  } else if (op == "wait-seconds") {
    return until(Wait::Until, std::stod(c.args[0]));
  } else if (op == "wait-state") {
    wait_state_ = c.args[0];
    return until(Wait::State, std::stod(c.args[1]));
  } else if (op == "expect-replay") {
    const std::string now = replay_state(app);
    if (now != c.args[0])
      fail(c, "the replay is " + now +
                  (app.replay_error.empty() ? "" : " (" + app.replay_error + ")"));
  } else if (op == "expect-kept") {
    if (static_cast<int64_t>(app.kept.size()) != c.count)
      fail(c, std::to_string(app.kept.size()) + " runs are kept");
  } else if (op == "rss") {
    const ProcessUsage u = process_usage();
    std::printf(
        "triax-studio: rss %s rss_kb=%ld fds=%d threads=%d children=%d frames=%lld kept=%zu\n",
        c.args[0].empty() ? "-" : c.args[0].c_str(), u.rss_kb, u.fds, u.threads, u.children,
        static_cast<long long>(app.stats.frames), app.kept.size());
    std::fflush(stdout);
  } else if (op == "screenshot") {
    screenshot = c.args[0];
    frames_left_ = 1;
    return until(Wait::Frames, 0);
  } else if (op == "echo") {
    std::printf("triax-studio: %s\n", c.args[0].c_str());
    std::fflush(stdout);
  } else if (op == "quit") {
    ended_ = true;
  }
  return true;
}

// -- The scripted calibration --------------------------------------------------------------

void add_calibrate_options(CLI::App& cli, CalibrateRequest& r) {
  studies::CalibrationOptions& o = r.options;
  cli.add_option("--calibrate", o.target_path,
                 "Start a calibration of the config against this lab table (Calibrate panel; "
                 "with --quit-when-done: until it has ended)")
      ->check(CLI::ExistingFile);
  cli.add_option("--calibrate-curves", o.curves_path,
                 "Measured curves as targets (as triax calibrate --target-curves); with or "
                 "without --calibrate")
      ->check(CLI::ExistingFile);
  cli.add_option("--calibrate-free", o.free, "Free parameters (kn,alpha,mu,beta,eta or keys)")
      ->delimiter(',');
  cli.add_option("--calibrate-bounds", o.bounds, "KEY=LO:HI bounds (as triax calibrate --bounds)")
      ->delimiter(',');
  cli.add_option("--calibrate-out", o.out_dir, "Output directory of the calibration");
  cli.add_option("--calibrate-jobs", o.jobs, "DEM tests at once")->check(CLI::Range(1, 256));
  cli.add_option("--calibrate-budget-minutes", o.budget_minutes, "Search wall time")
      ->check(CLI::PositiveNumber);
  cli.add_option("--calibrate-screen-count", o.screen_count, "Screening sample (0: none)")
      ->check(CLI::Range(int64_t(0), int64_t(100000000)));
  cli.add_option("--calibrate-refine-evaluations", o.refine_evaluations, "NLopt candidates at most")
      ->check(CLI::Range(0, 100000));
  cli.add_option("--calibrate-elastic-strain", o.elastic_strain, "Strain of the elastic tests")
      ->check(CLI::Range(0.001, 0.1));
  cli.add_option("--calibrate-strategy", o.strategy, "Search: staged, surrogate or fast")
      ->check(CLI::IsMember({"staged", "surrogate", "fast"}));
  cli.add_flag("--calibrate-no-sensitivity", r.no_sensitivity, "Skip the sensitivity runs");
  cli.add_flag("--calibrate-apply", r.apply,
               "Apply the calibrated set to the parameters when the calibration has ended");
  cli.add_option("--calibrate-stop-after", r.stop_after,
                 "Press Stop this many seconds after the start (as Ctrl-C in the CLI)")
      ->check(CLI::NonNegativeNumber);
}

bool start_calibration(StudioApp& app, const CalibrateRequest& r) {
  CalibratePanelState& s = calibrate_state(app);
  // The panel's fields show what was asked.
  s.options = r.options;
  s.options.sensitivity = !r.no_sensitivity;
  load_target(s);
  load_curves(s);
  set_free_fields(s, app.edit, r.options.free, r.options.bounds);
  CalibrationSetup c;
  static_cast<studies::CalibrationOptions&>(c) = s.options;
  c.base = app.edit;
  c.config_origin = app.config_path;
  app.select_calibrate_tab = true;
  if (!launch_calibration(app, c)) return false;
  s.on_poll = [apply = r.apply, stop_after = r.stop_after](StudioApp& a, bool ended) {
    CalibratePanelState& st = *a.calibrate;
    if (!st.session->finished() && stop_after >= 0 && !st.session->stop_requested() &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - st.started).count() >=
            stop_after) {
      st.session->stop();
      a.say("calibration: stop requested");
    }
    if (ended && apply && st.view && apply_values(*st.view)) apply_calibration(a);
  };
  return true;
}

}  // namespace triax::studio
