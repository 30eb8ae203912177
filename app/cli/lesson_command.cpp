// `triax lesson`: the teaching scenes of rolling resistance, headless. Each lesson runs its
// engine driver to the end, writes DIR/lesson.json (parameters and the checks against its
// closed form) and DIR/curve.csv, and optionally a movie coloured by its quantity.
// Exit codes: 0 every check passed, 4 a check failed (lesson.json says which), 2 bad input,
// 3 stopped early (Ctrl-C; what was recorded is written), 1 other.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

#include "app/cli/interrupt_flag.hpp"
#include "app/formats/config_file.hpp"
#include "app/formats/lesson_files.hpp"
#include "engine/error.hpp"
#include "engine/lessons/lesson.hpp"
#include "render/frame_recorder.hpp"

namespace triax {

namespace {

struct LessonOptions {
  std::string name, out, movie, presets;
  std::vector<std::string> sets;
  bool list = false, quiet = false;
  int frames = 150;
};

std::string wrap(const std::string& text, size_t width, const std::string& indent) {
  std::string out, line;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += indent + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) out += indent + line + "\n";
  return out;
}

int list_lessons(const LessonOptions& o) {
  const std::string dir = find_lessons_dir(o.presets);
  std::printf("Lessons (presets and captions in %s):\n\n",
              dir.empty() ? "(no assets/lessons found: built-in defaults)" : dir.c_str());
  for (const LessonInfo& info : lesson_catalog()) {
    const LessonPreset pre = load_lesson_preset(dir, info.name);
    const LessonParameters p = lesson_parameters(info, pre, {});
    std::printf("%s\n  %s\n", info.name.c_str(),
                (pre.title.empty() ? info.title : pre.title).c_str());
    std::printf("%s", wrap(info.summary, 88, "  ").c_str());
    if (!pre.caption.empty()) std::printf("  Caption:\n%s", wrap(pre.caption, 86, "    ").c_str());
    std::printf("  Parameters (--set key=value):\n");
    for (const LessonParameter& q : p.all())
      std::printf("    %-22s %-10g [%g, %g]%s %s\n", q.key.c_str(), q.value, q.min, q.max,
                  q.live ? " live" : "", q.help.c_str());
    std::printf("\n");
  }
  return 0;
}

int run_lesson(const LessonOptions& o) {
  namespace fs = std::filesystem;
  LessonInfo info;
  LessonPreset preset;
  LessonParameters params;
  try {
    info = lesson_info(o.name);
    preset = load_lesson_preset(find_lessons_dir(o.presets), o.name);
    params = lesson_parameters(info, preset, o.sets);
  } catch (const std::exception& e) {  // LessonError, ConfigError
    std::fprintf(stderr, "triax lesson: error: %s\n", e.what());
    return 2;
  }
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec || !fs::is_directory(o.out)) {
    std::fprintf(stderr, "triax lesson: error: cannot create the output directory '%s'\n",
                 o.out.c_str());
    return 2;
  }
  std::unique_ptr<Lesson> lesson;
  try {
    lesson = info.make(params);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax lesson: error: %s\n", e.what());
    return 2;
  }
  std::unique_ptr<render::FrameRecorder> rec;
  if (!o.movie.empty()) {
    try {
      render::RecorderOptions ro;
      ro.movie_path = o.movie;
      ro.color = render::parse_color_mode(info.color_mode).value_or(render::ColorMode::Radius);
      ro.backend = render::BackendKind::OsMesa;
      // The standard HUD is the triaxial test's (strains, stresses): the lesson's own
      // numbers are in lesson.json and on the progress line.
      ro.scene.hud = false;
      ro.scene.walls = render::WallStyle::Wire;
      rec = std::make_unique<render::FrameRecorder>(ro);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "triax lesson: error: the movie: %s\n", e.what());
      return 2;
    }
  }
  const std::atomic<bool>& interrupted = install_interrupt_flag();
  const auto t0 = std::chrono::steady_clock::now();
  auto add_frame = [&]() {
    Snapshot s = lesson->snapshot();
    rec->add(s);
  };
  int next_frame = 0;
  std::string error;
  bool stopped = false;
  double last_print = -1;
  try {
    if (rec) add_frame(), ++next_frame;
    while (!lesson->finished()) {
      if (interrupted.load()) {
        stopped = true;
        break;
      }
      lesson->advance(200);
      const double f = lesson->fraction_done();
      while (rec && next_frame <= o.frames && f >= double(next_frame) / o.frames) {
        add_frame();
        ++next_frame;
      }
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!o.quiet && el - last_print > 1.0) {
        last_print = el;
        const auto lines = lesson->status_lines();
        std::fprintf(stderr, "\r%s %3.0f %%  %s\033[K", info.name.c_str(), 100 * f,
                     lines.empty() ? "" : lines.front().c_str());
      }
    }
    if (rec) {
      add_frame();
      rec->finish();
    }
  } catch (const std::exception& e) {  // SimulationError, LessonError, RenderError
    error = e.what();
  }
  if (!o.quiet) std::fprintf(stderr, "\r\033[K");
  LessonRunInfo run;
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.steps = lesson->steps();
  run.simulated_seconds = lesson->simulated_time();
  run.completed = lesson->finished();
  if (rec) run.movie = o.movie;
  try {
    write_lesson_json((fs::path(o.out) / "lesson.json").string(), *lesson, info, preset, run);
    write_lesson_csv((fs::path(o.out) / "curve.csv").string(), lesson->table());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax lesson: error: %s\n", e.what());
    return 1;
  }
  if (!error.empty()) {
    std::fprintf(stderr, "triax lesson: error: %s (what was recorded is in %s)\n", error.c_str(),
                 o.out.c_str());
    return 1;
  }
  bool all = true;
  std::printf("%s: %lld steps, %.3g s simulated, %.1f s\n", info.name.c_str(),
              static_cast<long long>(run.steps), run.simulated_seconds, run.wall_seconds);
  if (!stopped)
    for (const LessonCheck& c : lesson->checks()) {
      std::printf("  %-4s %-62s measured %-14.9g expected %s%-14.9g %s\n", c.pass() ? "ok" : "FAIL",
                  c.name.c_str(), c.measured,
                  c.relation == LessonCheck::Relation::AtLeast ? ">= " : "", c.expected,
                  c.unit.c_str());
      all = all && c.pass();
    }
  std::printf("results in %s (lesson.json, curve.csv)%s%s\n", o.out.c_str(), rec ? ", movie " : "",
              rec ? o.movie.c_str() : "");
  if (stopped) {
    std::fprintf(stderr, "triax lesson: stopped before the end (what was recorded is saved)\n");
    return 3;
  }
  if (!all) {
    std::fprintf(stderr, "triax lesson: %s: a check against the closed form failed (see %s)\n",
                 info.name.c_str(), (fs::path(o.out) / "lesson.json").string().c_str());
    return 4;
  }
  return 0;
}

}  // namespace

void add_lesson_command(CLI::App& app) {
  auto opt = std::make_shared<LessonOptions>();
  CLI::App* cmd = app.add_subcommand(
      "lesson",
      "Teaching scenes of rolling resistance, each checked against its closed form:\n"
      "one-contact, rolling-ball, incline, sandpile, triaxial-rolling (--list describes them)");
  cmd->add_option("name", opt->name, "lesson name");
  cmd->add_flag("--list", opt->list, "describe the lessons, their captions and parameters");
  cmd->add_option("--out", opt->out, "output directory (lesson.json, curve.csv)");
  cmd->add_option("--set", opt->sets, "override a parameter: key=value (repeatable)");
  cmd->add_option("--movie", opt->movie, "also render an H.264 movie (off-screen, no display)");
  cmd->add_option("--frames", opt->frames, "movie frames over the lesson")
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--presets", opt->presets, "directory of the presets (default assets/lessons)");
  cmd->add_flag("--quiet", opt->quiet, "no progress line");
  cmd->footer(
      "Exit codes: 0 every check passed, 4 a check failed (lesson.json says which),\n"
      "2 bad input, 3 stopped early (results written), 1 other.\n"
      "Example: triax lesson rolling-ball --out out/ball --set eta=0.2 --movie out/ball.mp4");
  cmd->callback([opt]() {
    int code = 0;
    if (opt->list) {
      try {
        code = list_lessons(*opt);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "triax lesson: error: %s\n", e.what());
        code = 2;
      }
    } else if (opt->name.empty() || opt->out.empty()) {
      std::fprintf(stderr, "triax lesson: error: give a lesson name and --out DIR (or --list)\n");
      code = 2;
    } else {
      code = run_lesson(*opt);
    }
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace triax
