// `triax run`: one drained triaxial test, all stages, outputs in DIR.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/checkpoint_options.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/config_options.hpp"
#include "app/cli/interrupt_flag.hpp"
#include "app/cli/render_command.hpp"
#include "app/cli/run_session.hpp"
#include "app/formats/results_file.hpp"
#include "app/formats/summary_fields.hpp"
#include "engine/packing_io.hpp"
#include "render/movie_writer.hpp"
#include "render/theme.hpp"

namespace triax {

namespace {
struct RunOptions {
  ConfigOptions config;
  std::string out;
  std::string movie;
  std::string theme = "dark";
  bool quiet = false;
  std::string checkpoint_every;
};

void print_summary(const TestSummary& s) {
  const MacroParameters& m = s.macro;
  // A nu >= 0.5 is not a Poisson ratio: the line says so where the number stands.
  const char* nu_flag = !(m.poisson_ratio >= 0.5) ? ""
                        : m.poisson_ratio > 0.5
                            ? " (>= 0.5, not a Poisson ratio: the window dilates)"
                            : " (= 0.5: no volume change over the window)";
  std::printf(
      "sigma3 %.0f kPa: E = %.1f MPa, nu = %.3f%s, phi_peak = %.2f deg, psi = %.2f deg, "
      "q_peak = %.1f kPa at eps1 = %.2f %%, n0 = %.3f, %lld steps in %.1f s\n",
      s.sigma3 / 1e3, m.young_modulus / 1e6, m.poisson_ratio, nu_flag, m.peak_friction_deg,
      m.dilatancy_deg, m.peak_deviator / 1e3, 100 * m.axial_strain_at_peak, s.initial_porosity,
      static_cast<long long>(s.steps), s.wall_seconds);
  std::printf("  %s\n", modulus_window_text(m.modulus).c_str());
}
}  // namespace

// A replayed movie (`triax render`) shows one stored snapshot per frame, none invented in
// between, so a smooth one needs about as many snapshots as frames: 120 (4 s at 30 fps)
// over the shear. A --movie run stores at least that many (at most one per curve point).
static void apply_movie_snapshot_interval(TriaxConfig& cfg) {
  constexpr double kMovieSnapshots = 120;
  const double want =
      std::max(cfg.test.record_interval, cfg.test.axial_strain_max / kMovieSnapshots);
  if (cfg.test.snapshot_interval <= 0 || cfg.test.snapshot_interval > want)
    cfg.test.snapshot_interval = want;
}

// The movie of `triax run --movie`: once the run has stored its snapshots, the composed
// view of `triax render --with-plots --chains` (render_panels.cpp): the 3-D view beside
// q-eps1 and epsv-eps1 with a marker at each frame's state and the lab's references.
int write_run_movie(const std::string& out_dir, const std::string& movie, const std::string& theme,
                    bool quiet) {
  RenderCommandOptions ro;
  ro.results = (std::filesystem::path(out_dir) / "results.h5").string();
  ro.movie = movie;
  ro.with_plots = true;
  ro.chains = true;
  ro.no_png = true;
  ro.theme = theme;
  ro.quiet = quiet;
  return run_render_panels(ro);
}

int run_one(const TriaxConfig& cfg, const SessionOptions& so) {
  SessionResult r;
  try {
    r = run_session(cfg, so);
  } catch (const ResultsError& e) {
    std::fprintf(stderr, "triax: %s\n", e.what());
    return 1;
  } catch (const PackingError& e) {
    std::fprintf(stderr, "triax: %s\n", e.what());
    return 2;
  } catch (const std::runtime_error& e) {  // output directory, movie (ffmpeg) ...
    std::fprintf(stderr, "triax: %s\n", e.what());
    return 2;
  }
  print_summary(r.summary);
  std::printf("state hash %016llx\n", static_cast<unsigned long long>(r.state_hash));
  std::printf("results in %s (results.h5, results.xdmf, curve.csv, summary.json)\n",
              so.out_dir.c_str());
  if (!r.completed) {
    std::fprintf(stderr, "triax: the test did not complete: %s (what was recorded is saved)\n",
                 r.error.c_str());
    return 3;
  }
  return 0;
}

void add_run_command(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run one drained triaxial test: radius expansion to the target porosity (or a packing "
      "file), isotropic compression to sigma3 between six servo walls, then axial compression at "
      "constant strain rate with the lateral walls at sigma3. Writes DIR/results.h5, "
      "DIR/results.xdmf (ParaView), DIR/curve.csv and DIR/summary.json.\nExit codes: 0 done, 2 bad "
      "input, 3 stopped early "
      "(results so far written), 1 other failure.");
  add_config_options(*cmd, opt->config);
  cmd->add_option("-o,--out", opt->out, "Output directory")->required();
  cmd->add_option("--movie", opt->movie,
                  "Also render an H.264 movie of the run (off-screen): the 3-D view with the "
                  "force chains beside the q-eps1 and epsv-eps1 curves, a marker moving along "
                  "them");
  cmd->add_option("--theme", opt->theme, "the movie's look: light | dark")->capture_default_str();
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress on stderr");
  add_checkpoint_option(*cmd, opt->checkpoint_every);
  cmd->callback([opt]() {
    TriaxConfig cfg = load_config_or_exit(opt->config);
    if (!render::find_theme(opt->theme)) {
      std::fprintf(stderr, "triax run: error: unknown --theme '%s' (%s)\n", opt->theme.c_str(),
                   render::theme_names().c_str());
      throw CLI::RuntimeError(2);
    }
    if (!opt->movie.empty()) {
      // Refused before the run, not after it: the movie is made from its snapshots.
      if (!render::find_executable("ffmpeg")) {
        std::fprintf(stderr,
                     "triax run: error: --movie: 'ffmpeg' was not found on PATH; install ffmpeg "
                     "(apt-get install ffmpeg)\n");
        throw CLI::RuntimeError(2);
      }
      apply_movie_snapshot_interval(cfg);
    }
    SessionOptions so;
    so.checkpoint = checkpoint_policy_or_exit(opt->checkpoint_every);
    so.out_dir = opt->out;
    so.quiet = opt->quiet;
    so.interrupted = &install_interrupt_flag();
    int code = run_one(cfg, so);
    // A run stopped early (3) still gets the movie of what it recorded.
    if (!opt->movie.empty() && (code == 0 || code == 3)) {
      std::fflush(stdout);  // the summary before the movie's lines
      const int m = write_run_movie(opt->out, opt->movie, opt->theme, opt->quiet);
      if (m != 0 && code == 0) code = m;
    }
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace triax
