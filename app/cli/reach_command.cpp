// `triax reach`: what a laboratory table can be with these free parameters and bounds,
// before any calibration (app/studies/calibration/reach/): a space-filling design on the
// screening sample, a verdict per target, DIR/reach.json, DIR/reach.csv and
// DIR/figures/reach.svg. Resumable from DIR/journal.jsonl; the DEM tests go to the MPI
// ranks under mpirun, as calibrate's do.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/cli/calibration_farm.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/config_options.hpp"
#include "app/formats/config_file.hpp"
#include "app/plots/figures_reach.hpp"
#include "app/studies/calibration/calibration.hpp"
#include "app/studies/calibration/farm_evaluator.hpp"
#include "app/studies/calibration/reach/study.hpp"
#include "app/studies/farm.hpp"
#include "engine/packing_io.hpp"

namespace triax {

namespace {
struct ReachArgs {
  ConfigOptions config;
  studies::CalibrationOptions cal;
};
}  // namespace

void add_reach_command(CLI::App& app) {
  auto args = std::make_shared<ReachArgs>();
  studies::CalibrationOptions* opt = &args->cal;
  CLI::App* cmd = app.add_subcommand(
      "reach",
      "What the targets of a laboratory table can be with these free parameters and bounds: "
      "a maximin Latin hypercube of --samples parameter sets on the screening sample (the "
      "elastic shear only when only E and nu are targeted), then for every target (a measure "
      "at a sigma3) the range attained, the nearest attained value and a verdict: reachable, "
      "conflicting (reachable alone but not together with the named targets) or outside (no "
      "set gave it, within the tolerances 10 % E, 10 % nu, 1 deg phi, psi). The verdict "
      "rests on the DEM tests, or on a response surface per target evaluated densely inside "
      "the bounds where its leave-one-out error is within one tolerance; reach.json says "
      "which. Writes DIR/reach.json, DIR/reach.csv (one row per DEM test), "
      "DIR/figures/reach.svg and DIR/journal.jsonl (a rerun with the same arguments runs no "
      "finished test again; `triax calibrate --out DIR` with the same arguments reads "
      "reach.json). Under `mpirun -n N` the DEM tests go to the MPI ranks.\nExit codes: 0 "
      "done, 2 bad input, 3 interrupted (rerun to continue), 1 other failure.");
  add_config_options(*cmd, args->config);
  cmd->add_option("-t,--target", opt->target_path, "Laboratory target table (CSV)")
      ->check(CLI::ExistingFile)
      ->required();
  cmd->add_option("-o,--out", opt->out_dir, "Output directory")->required();
  cmd->add_option("--free", opt->free,
                  "Free parameters, as calibrate's: kn, alpha, mu, beta, eta (young, poisson "
                  "under hertz_mindlin), porosity, or config keys")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--bounds", opt->bounds,
                  "KEY=LO:HI bounds, as calibrate's (defaults: kn base/20..base*20, alpha "
                  "0.005..1, mu 5..60, beta 0..1, eta 0..3, porosity 0.36..0.46)")
      ->delimiter(',');
  cmd->add_option("--samples", opt->reach_samples,
                  "Parameter sets of the design (0: 4 per free parameter + 4, at least 8)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--jobs", opt->jobs, "DEM tests run at once (each with its own threads)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--screen-count", opt->screen_count,
                  "Spheres of the screening sample (0: the full sample; default count/5 when "
                  "that is >= 1000)")
      ->check(CLI::Range(int64_t(0), int64_t(100000000)));
  cmd->add_option("--elastic-strain", opt->elastic_strain,
                  "Axial strain of the elastic tests (when only E and nu are targeted)")
      ->check(CLI::Range(0.001, 0.1))
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress on stderr");
  cmd->footer(
      "Examples:\n"
      "  triax reach --config assets/configs/labenne.toml --target "
      "assets/reference/labenne_sand_experiment.csv --out out/reach --free kn,alpha,mu,beta,eta "
      "--jobs 2\n"
      "  triax reach --config assets/configs/quick.toml --target lab.csv --out out/reach_nu "
      "--free alpha --bounds alpha=0.05:0.5 --samples 12");
  cmd->callback([args]() {
    studies::CalibrationOptions& co = args->cal;
    const TriaxConfig base = load_config_or_exit(args->config);
    studies::CalibrationTargets targets;
    try {
      targets = studies::load_calibration_targets(co.target_path, "");
    } catch (const studies::TargetError& e) {
      std::fprintf(stderr, "triax: target error: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
    co.config_origin = args->config.file;
    const std::unique_ptr<studies::Farm> farm = calibration_farm(co, args->config);
    if (!farm) return;  // an MPI worker rank, done
    auto evaluator = studies::make_farm_evaluator(*farm);
    studies::ReachOutcome r;
    try {
      r = studies::run_reach(base, targets, co, *evaluator);
    } catch (const ConfigError& e) {
      std::fprintf(stderr, "triax: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const PackingError& e) {
      std::fprintf(stderr, "triax: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "triax: reach failed: %s\n", e.what());
      throw CLI::RuntimeError(1);
    }
    std::string figure;
    try {
      figure = plots::write_reach_figure(co.out_dir);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "triax: warning: no reach figure: %s\n", e.what());
    }
    const studies::calibration::ReachResult& res = r.result;
    std::printf(
        "reach: %d reachable, %d conflicting, %d outside of %zu targets (%d-point design, "
        "%lld DEM tests run, %lld replayed); %s/reach.json%s%s\n",
        res.reachable(), res.conflicting(), res.outside(), res.targets.size(), res.design_size,
        static_cast<long long>(res.runs), static_cast<long long>(res.replayed), co.out_dir.c_str(),
        figure.empty() ? "" : ", ", figure.c_str());
    if (r.exit_code != 0) throw CLI::RuntimeError(r.exit_code);
  });
}

}  // namespace triax
