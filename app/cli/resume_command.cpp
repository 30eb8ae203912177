// `triax resume DIR`: continues the run in DIR from DIR/checkpoint.h5, bitwise (any thread
// count); the --checkpoint-every option of run, series and resume.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/cli/checkpoint_options.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/config_options.hpp"
#include "app/formats/checkpoint_file.hpp"
#include "app/formats/config_file.hpp"
#include "app/formats/results_file.hpp"

namespace triax {

namespace fs = std::filesystem;

void add_checkpoint_option(CLI::App& cmd, std::string& value) {
  cmd.add_option("--checkpoint-every", value,
                 "Write DIR/checkpoint.h5 (the whole state, for `triax resume`) every so much "
                 "wall time (30s, 5min, 1h) or axial strain (0.5%), or off. Default: every 60 s, "
                 "at most 2 % of the run's time (none in runs under a minute); also on Ctrl-C.");
}

CheckpointPolicy checkpoint_policy_or_exit(const std::string& value) {
  if (value.empty()) return CheckpointPolicy{};
  try {
    return parse_checkpoint_every(value);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "triax: %s\n", e.what());
    throw CLI::RuntimeError(2);
  }
}

bool series_resume_point(const TriaxConfig& cfg, SessionOptions& so, SessionResult& r) {
  std::error_code ec;
  const fs::path results = fs::path(so.out_dir) / "results.h5";
  if (fs::exists(results, ec)) {
    try {
      const ResultsReader old(results.string());
      const std::optional<TestSummary> s = old.summary();
      if (s && s->status == "completed") {
        check_same_config(cfg, old.config(), results.string());
        old.verify();
        r.summary = *s;
        r.completed = true;
        return true;
      }
    } catch (const ResultsError&) {
      // unreadable: resumed or run again below
    }
  }
  if (fs::exists(checkpoint_path(so.out_dir), ec)) so.resume_from = checkpoint_path(so.out_dir);
  return false;
}

namespace {
struct ResumeOptions {
  std::string dir;
  ConfigOptions config;  // optional: must then be the checkpoint's config
  bool previous = false;
  bool quiet = false;
  bool allow_other_engine = false;
  std::string checkpoint_every;
};

[[noreturn]] void bad_input(const std::string& what) {
  std::fprintf(stderr, "triax: %s\n", what.c_str());
  throw CLI::RuntimeError(2);
}
}  // namespace

void add_resume_command(CLI::App& app) {
  auto opt = std::make_shared<ResumeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "resume",
      "Continue the run in DIR from DIR/checkpoint.h5 (written by `triax run` every minute, "
      "at --checkpoint-every, and on Ctrl-C). The finished DIR (results.h5, results.xdmf, "
      "curve.csv, summary.json) is bitwise the uninterrupted run's, whatever the thread counts "
      "before "
      "and after. A checkpoint of another format, state layout or physics version (unless "
      "--allow-other-engine), a damaged or truncated one, or one whose config differs from "
      "DIR/results.h5's (or from --config/--set, if given) is refused with exit code 2.\nExit "
      "codes: 0 done, 2 bad input, 3 stopped early "
      "(results so far written), 1 other failure.");
  cmd->add_option("dir", opt->dir, "The run's output directory")->required();
  add_config_options(*cmd, opt->config);
  cmd->add_flag("--previous", opt->previous,
                "Continue from DIR/checkpoint_prev.h5 (the one before the last)");
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress on stderr");
  cmd->add_flag("--allow-other-engine", opt->allow_other_engine,
                "Continue a checkpoint written by a triax of another physics version: the "
                "run goes on, but is no longer bitwise the uninterrupted one (said on stderr "
                "and in the notes of summary.json and results.h5's /summary)");
  add_checkpoint_option(*cmd, opt->checkpoint_every);
  cmd->callback([opt]() {
    const std::string path = checkpoint_path(opt->dir, opt->previous);
    std::error_code ec;
    if (!fs::exists(path, ec))
      bad_input(path +
                ": no checkpoint to resume from (runs write one every minute, or with "
                "--checkpoint-every)");
    TriaxConfig cfg;
    try {
      cfg = checkpoint_config(path);
      // The run's results.h5 must be of the same run (a checkpoint copied from elsewhere
      // would continue another test into this directory).
      for (const char* name : {"results.h5", "results_before_resume.h5"}) {
        const fs::path results = fs::path(opt->dir) / name;
        if (!fs::exists(results, ec)) continue;
        try {
          check_same_config(ResultsReader(results.string()).config(), cfg, results.string());
        } catch (const ResultsError&) {
          // A killed run's results.h5 may not open: the checkpoint has the whole curve.
        }
        break;
      }
      // --set alone applies to the checkpoint's config: any change is refused.
      if (!opt->config.file.empty())
        check_same_config(load_config_or_exit(opt->config), cfg, "--config/--set");
      else if (!opt->config.sets.empty())
        check_same_config(parse_config(to_toml(cfg), path, opt->config.sets), cfg, "--set");
    } catch (const CheckpointError& e) {
      bad_input(e.what());
    } catch (const ConfigError& e) {
      bad_input(path + ": " + e.what());
    }
    if (opt->config.threads >= 0) cfg.test.threads = opt->config.threads;
    SessionOptions so;
    so.out_dir = opt->dir;
    so.quiet = opt->quiet;
    so.interrupted = &install_interrupt_flag();
    so.checkpoint = checkpoint_policy_or_exit(opt->checkpoint_every);
    so.resume_from = path;
    so.allow_other_engine = opt->allow_other_engine;
    const int code = run_one(cfg, so);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace triax
