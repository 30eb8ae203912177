// `triax lesson`: the teaching scenes of rolling resistance, headless. Each lesson runs its
// engine driver to the end, writes DIR/lesson.json (parameters and the checks against its
// closed form) and DIR/curve.csv, and optionally its movie: the lesson page composed while it
// runs (app/cli/lesson_movie.hpp). `--all --movies DIR` makes the five and DIR/index.html.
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
#include "app/cli/lesson_movie.hpp"
#include "app/cli/lesson_set.hpp"
#include "app/formats/config_file.hpp"
#include "app/formats/lesson_files.hpp"
#include "engine/error.hpp"
#include "engine/lessons/lesson.hpp"
#include "render/image.hpp"
#include "render/theme.hpp"

namespace triax {

namespace {

struct LessonOptions {
  std::string name, out, movie, presets;
  std::vector<std::string> sets;
  bool list = false, quiet = false, all = false;
  int frames = 150;
  std::string size = "1280x720", theme = "dark", movies;
  double hold_s = 2.0;
};

// Where one lesson writes, and what the set's index.html learns of it.
struct LessonRun {
  std::string name, out, movie, still;
  std::vector<std::string> sets;  // key=value for this lesson
  LessonSetEntry* entry = nullptr;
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

int run_lesson(const LessonOptions& o, const LessonRun& job) {
  namespace fs = std::filesystem;
  LessonInfo info;
  LessonPreset preset;
  LessonParameters params;
  try {
    info = lesson_info(job.name);
    preset = load_lesson_preset(find_lessons_dir(o.presets), job.name);
    params = lesson_parameters(info, preset, job.sets);
  } catch (const std::exception& e) {  // LessonError, ConfigError
    std::fprintf(stderr, "triax lesson: error: %s\n", e.what());
    return 2;
  }
  std::error_code ec;
  fs::create_directories(job.out, ec);
  if (ec || !fs::is_directory(job.out)) {
    std::fprintf(stderr, "triax lesson: error: cannot create the output directory '%s'\n",
                 job.out.c_str());
    return 2;
  }
  std::unique_ptr<Lesson> lesson;
  try {
    lesson = info.make(params);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax lesson: error: %s\n", e.what());
    return 2;
  }
  std::unique_ptr<LessonMovie> rec;
  if (!job.movie.empty()) {
    try {
      LessonMovieOptions mo;
      mo.path = job.movie;
      mo.still_png = job.still;
      mo.title = preset.title.empty() ? info.title : preset.title;
      mo.color_mode = info.color_mode;
      mo.theme = o.theme;
      const auto size = parse_movie_size(o.size);  // validated by the command
      mo.width = size->first;
      mo.height = size->second;
      mo.hold_s = o.hold_s;
      rec = std::make_unique<LessonMovie>(*lesson, mo);
    } catch (const std::exception& e) {  // RenderError, invalid_argument
      std::fprintf(stderr, "triax lesson: error: the movie: %s\n", e.what());
      return 2;
    }
  }
  const std::atomic<bool>& interrupted = install_interrupt_flag();
  const auto t0 = std::chrono::steady_clock::now();
  // o.frames frames over the lesson: at the start, at each 1/(frames - 1) of its progress,
  // and the end (finish()). Steps per chunk follow the progress so that frames are not
  // repeated (a chunk never changes the physics: the worlds step the same either way).
  int next_frame = 0;
  int64_t chunk = rec ? 16 : 200;
  std::string error;
  bool stopped = false;
  double last_print = -1;
  try {
    if (rec) rec->add(*lesson), ++next_frame;
    while (!lesson->finished()) {
      if (interrupted.load()) {
        stopped = true;
        break;
      }
      const double f0 = lesson->fraction_done();
      lesson->advance(chunk);
      const double f = lesson->fraction_done();
      if (rec) {
        const double per_frame = 1.0 / (o.frames - 1);
        if (f - f0 > 0.5 * per_frame && chunk > 1) chunk /= 2;
        if (f - f0 < 0.1 * per_frame && chunk < 200) chunk *= 2;
      }
      while (rec && next_frame <= o.frames - 2 && f >= double(next_frame) / (o.frames - 1)) {
        rec->add(*lesson);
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
      while (next_frame < o.frames - 1) rec->add(*lesson), ++next_frame;  // stopped early
      rec->finish(*lesson);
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
  if (rec) run.movie = job.movie;
  if (job.entry && rec) job.entry->captions = rec->captions_shown();
  if (job.entry) job.entry->seconds = run.wall_seconds;
  try {
    write_lesson_json((fs::path(job.out) / "lesson.json").string(), *lesson, info, preset, run);
    write_lesson_csv((fs::path(job.out) / "curve.csv").string(), lesson->table());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax lesson: error: %s\n", e.what());
    return 1;
  }
  if (!error.empty()) {
    std::fprintf(stderr, "triax lesson: error: %s (what was recorded is in %s)\n", error.c_str(),
                 job.out.c_str());
    return 1;
  }
  bool all = true;
  std::printf(
      "%s: %lld steps, %.3g s simulated, %.1f s%s\n", info.name.c_str(),
      static_cast<long long>(run.steps), run.simulated_seconds, run.wall_seconds,
      rec ? (", movie of " + std::to_string(rec->frames()) + " frames included").c_str() : "");
  if (!stopped)
    for (const LessonCheck& c : lesson->checks()) {
      std::printf("  %-4s %-62s measured %-14.9g expected %s%-14.9g %s\n", c.pass() ? "ok" : "FAIL",
                  c.name.c_str(), c.measured,
                  c.relation == LessonCheck::Relation::AtLeast ? ">= " : "", c.expected,
                  c.unit.c_str());
      all = all && c.pass();
    }
  std::printf("results in %s (lesson.json, curve.csv)%s%s\n", job.out.c_str(),
              rec ? ", movie " : "", rec ? job.movie.c_str() : "");
  if (stopped) {
    std::fprintf(stderr, "triax lesson: stopped before the end (what was recorded is saved)\n");
    return 3;
  }
  if (!all) {
    std::fprintf(stderr, "triax lesson: %s: a check against the closed form failed (see %s)\n",
                 info.name.c_str(), (fs::path(job.out) / "lesson.json").string().c_str());
    return 4;
  }
  return 0;
}

// The five lessons into DIR/NAME/ (lesson.json, curve.csv), with --movies their movies
// DIR/NAME.mp4 and stills DIR/NAME.png, and DIR/index.html. `--set NAME.key=value` sets a
// parameter of one lesson. The exit code is the first lesson's that failed (0: all passed).
int run_all(const LessonOptions& o) {
  namespace fs = std::filesystem;
  const std::string dir = o.movies.empty() ? o.out : o.movies;
  const std::vector<LessonInfo> catalog = lesson_catalog();
  std::vector<LessonRun> jobs;
  for (const LessonInfo& info : catalog) jobs.push_back({info.name, {}, {}, {}, {}, nullptr});
  for (const std::string& kv : o.sets) {
    const size_t dot = kv.find('.'), eq = kv.find('=');
    LessonRun* job = nullptr;
    if (dot != std::string::npos && dot < eq)
      for (LessonRun& j : jobs)
        if (kv.compare(0, dot, j.name) == 0 && j.name.size() == dot) job = &j;
    if (!job) {
      std::fprintf(stderr,
                   "triax lesson: error: --set '%s': with --all, give LESSON.key=value, LESSON "
                   "one of one-contact, rolling-ball, incline, sandpile, triaxial-rolling\n",
                   kv.c_str());
      return 2;
    }
    job->sets.push_back(kv.substr(dot + 1));
  }
  std::vector<LessonSetEntry> entries(jobs.size());
  int code = 0;
  for (size_t k = 0; k < jobs.size(); ++k) {
    LessonRun& j = jobs[k];
    j.out = (fs::path(dir) / j.name).string();
    entries[k].name = j.name;
    if (!o.movies.empty()) {
      entries[k].movie = j.name + ".mp4";
      entries[k].still = j.name + ".png";
      j.movie = (fs::path(dir) / entries[k].movie).string();
      j.still = (fs::path(dir) / entries[k].still).string();
    }
    j.entry = &entries[k];
    const int c = run_lesson(o, j);
    entries[k].exit_code = c;
    if (c == 2 || c == 3) return c;  // bad input, or stopped: no index of a partial set
    if (code == 0) code = c;
  }
  try {
    write_lesson_index(dir, entries);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triax lesson: error: %s\n", e.what());
    return 1;
  }
  std::printf("lesson set in %s: index.html", dir.c_str());
  for (const LessonSetEntry& e : entries) std::printf(", %s %.1f s", e.name.c_str(), e.seconds);
  std::printf("\n");
  return code;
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
  cmd->add_option("--movie", opt->movie,
                  "also make the lesson's movie (H.264, off-screen, no display): the 3-D view, "
                  "the plot against its closed form, the caption of each phase, the checks");
  cmd->add_option("--frames", opt->frames, "movie frames over the lesson (the end held after)")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();
  cmd->add_option("--size", opt->size, "movie size WIDTHxHEIGHT, e.g. 1920x1080")
      ->capture_default_str();
  cmd->add_option("--theme", opt->theme, "movie look: dark | light (papers and slides)")
      ->capture_default_str();
  cmd->add_option("--hold", opt->hold_s, "seconds the movie's last frame is held (checks)")
      ->check(CLI::Range(0.0, 30.0))
      ->capture_default_str();
  cmd->add_flag("--all", opt->all,
                "every lesson, into DIR/NAME (--out DIR or --movies DIR); --set LESSON.key=value");
  cmd->add_option("--movies", opt->movies,
                  "with --all: the movies DIR/NAME.mp4, stills DIR/NAME.png and DIR/index.html");
  cmd->add_option("--presets", opt->presets, "directory of the presets (default assets/lessons)");
  cmd->add_flag("--quiet", opt->quiet, "no progress line");
  cmd->footer(
      "Exit codes: 0 every check passed, 4 a check failed (lesson.json says which),\n"
      "2 bad input, 3 stopped early (results written), 1 other.\n"
      "Example: triax lesson rolling-ball --out out/ball --set eta=0.2 --movie out/ball.mp4\n"
      "         triax lesson --all --movies out/lessons   (then open out/lessons/index.html)");
  cmd->callback([opt]() {
    int code = 0;
    if (opt->list) {
      try {
        code = list_lessons(*opt);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "triax lesson: error: %s\n", e.what());
        code = 2;
      }
    } else if (!parse_movie_size(opt->size)) {
      std::fprintf(stderr, "triax lesson: error: --size '%s': expected %s\n", opt->size.c_str(),
                   kMovieSizeRange);
      code = 2;
    } else if (!render::find_theme(opt->theme)) {
      std::fprintf(stderr, "triax lesson: error: --theme '%s': expected one of %s\n",
                   opt->theme.c_str(), render::theme_names().c_str());
      code = 2;
    } else if (opt->all) {
      if (!opt->name.empty() || !opt->movie.empty()) {
        std::fprintf(stderr,
                     "triax lesson: error: --all takes no lesson name and no --movie "
                     "(the movies go to --movies DIR)\n");
        code = 2;
      } else if (opt->movies.empty() && opt->out.empty()) {
        std::fprintf(stderr, "triax lesson: error: --all needs --movies DIR (or --out DIR)\n");
        code = 2;
      } else {
        code = run_all(*opt);
      }
    } else if (!opt->movies.empty()) {
      std::fprintf(stderr,
                   "triax lesson: error: --movies DIR needs --all (one lesson: --movie "
                   "FILE)\n");
      code = 2;
    } else if (opt->name.empty() || opt->out.empty()) {
      std::fprintf(stderr, "triax lesson: error: give a lesson name and --out DIR (or --list)\n");
      code = 2;
    } else {
      code = run_lesson(*opt, {opt->name, opt->out, opt->movie, {}, opt->sets, nullptr});
    }
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace triax
