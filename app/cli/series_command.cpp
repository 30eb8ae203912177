// `triax series`: one test per confining pressure on one shared generated sample, then the
// Coulomb envelope through the origin of the peak Mohr circles.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/checkpoint_options.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/config_options.hpp"
#include "app/cli/interrupt_flag.hpp"
#include "app/cli/run_session.hpp"
#include "app/formats/checkpoint_file.hpp"
#include "app/formats/results_file.hpp"
#include "app/formats/summary_fields.hpp"
#include "app/session/run_directory.hpp"
#include "engine/error.hpp"
#include "engine/macro.hpp"
#include "engine/packing_io.hpp"
#include "engine/world.hpp"

namespace triax {

namespace {
struct SeriesOptions {
  ConfigOptions config;
  std::vector<double> pressures_kpa{100, 200, 300};
  std::string out;
  bool quiet = false;
  std::string checkpoint_every;
  bool resume = false;
};

}  // namespace

void add_series_command(CLI::App& app) {
  auto opt = std::make_shared<SeriesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "series",
      "Run one test per confining pressure on one shared sample (generated once, as is usual), "
      "each in DIR/sigma3_<P>kPa/, then fit the Mohr-Coulomb envelope through the origin: "
      "DIR/envelope.json.");
  add_config_options(*cmd, opt->config);
  cmd->add_option("-p,--pressures", opt->pressures_kpa, "Confining pressures in kPa")
      ->delimiter(',')
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("-o,--out", opt->out, "Output directory")->required();
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress on stderr");
  add_checkpoint_option(*cmd, opt->checkpoint_every);
  cmd->add_flag("--resume", opt->resume,
                "Continue an interrupted series in DIR: pressures whose run finished are kept, "
                "those with a checkpoint.h5 resume from it (bitwise), the others run");
  cmd->callback([opt]() {
    TriaxConfig cfg = load_config_or_exit(opt->config);
    const auto& interrupted = install_interrupt_flag();
    namespace fs = std::filesystem;
    try {
      ensure_output_dir(opt->out);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "triax: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
    const auto t0 = std::chrono::steady_clock::now();
    // The shared sample: generated (or read) once.
    std::unique_ptr<TriaxialTest> prep;
    try {
      if (!opt->quiet) std::fprintf(stderr, "series: preparing the sample\n");
      prep = std::make_unique<TriaxialTest>(cfg);
      while (prep->stage() == Stage::Generation && !interrupted.load()) prep->advance(1000);
    } catch (const PackingError& e) {
      std::fprintf(stderr, "triax: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const SimulationError& e) {
      std::fprintf(stderr, "triax: sample preparation failed: %s\n", e.what());
      throw CLI::RuntimeError(1);
    }
    std::vector<TestSummary> summaries;
    std::vector<MohrCircle> circles;
    bool all_done = true;
    for (double p : opt->pressures_kpa) {
      if (interrupted.load()) break;
      TriaxConfig c = cfg;
      c.test.sigma3 = p * 1e3;
      char name[64];
      std::snprintf(name, sizeof name, "sigma3_%gkPa", p);
      SessionOptions so;
      so.out_dir = (fs::path(opt->out) / name).string();
      so.label = std::string(name);
      so.quiet = opt->quiet;
      so.interrupted = &interrupted;
      so.checkpoint = checkpoint_policy_or_exit(opt->checkpoint_every);
      SessionResult r;
      try {
        if (opt->resume && series_resume_point(c, so, r)) {
          // finished before: its summary is kept
        } else {
          // On a packing every test starts from the file, as `triax run` and the
          // calibration's tests do (the same numbers); a generated sample is shared.
          r = run_session(c, so, cfg.sample.packing_file.empty() ? &prep->world() : nullptr);
        }
      } catch (const CheckpointError& e) {
        std::fprintf(stderr, "triax: %s: %s\n", name, e.what());
        throw CLI::RuntimeError(2);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "triax: %s: %s\n", name, e.what());
        throw CLI::RuntimeError(1);
      }
      all_done = all_done && r.completed;
      summaries.push_back(r.summary);
      const MacroParameters& m = r.summary.macro;
      if (std::isfinite(m.peak_friction_deg)) {
        const double s = std::sin(m.peak_friction_deg * M_PI / 180);
        // sigma1 / sigma3 at the stress-ratio peak
        circles.push_back({p * 1e3 * (1 + s) / (1 - s), p * 1e3});
      }
    }
    const CoulombEnvelope env = fit_envelope(circles);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_text_file((fs::path(opt->out) / "envelope.json").string(),
                    envelope_json(env, wall, summaries));
    std::printf("%10s %10s %8s %10s %10s %12s\n", "sigma3_kPa", "E_MPa", "nu", "phi_deg", "psi_deg",
                "q_peak_kPa");
    for (const TestSummary& s : summaries)
      std::printf("%10.0f %10.2f %8.3f %10.2f %10.2f %12.1f\n", s.sigma3 / 1e3,
                  s.macro.young_modulus / 1e6, s.macro.poisson_ratio, s.macro.peak_friction_deg,
                  s.macro.dilatancy_deg, s.macro.peak_deviator / 1e3);
    for (const TestSummary& s : summaries)
      std::printf("%10.0f kPa: %s\n", s.sigma3 / 1e3, modulus_window_text(s.macro.modulus).c_str());
    std::printf("envelope through the origin: phi = %.2f deg; series wall time %.1f s\n",
                env.friction_angle_deg, wall);
    if (!all_done) throw CLI::RuntimeError(3);
  });
}

}  // namespace triax
