// `triax calibrate`: fit the free micro parameters to a laboratory table, then verify the
// calibrated set with an independent series (app/studies/calibration/calibration.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "app/cli/calibration_farm.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/config_options.hpp"
#include "app/formats/config_file.hpp"
#include "app/plots/figures_reach.hpp"
#include "app/studies/calibration/calibration.hpp"
#include "app/studies/calibration/farm_evaluator.hpp"
#include "app/studies/calibration/law_comparison.hpp"
#include "app/studies/farm.hpp"
#include "engine/packing_io.hpp"

namespace triax {

namespace {
// The command's flags: the base config's, then the calibration's own (one struct with the
// studio's Calibrate panel).
struct CalibrateArgs {
  ConfigOptions config;
  studies::CalibrationOptions cal;
  bool no_sensitivity = false;
  bool no_reach = false;
};

// Where a calibration's reach.json may be: DIR, or DIR/<law>/ for each law of --laws.
std::vector<std::string> reach_dirs(const studies::CalibrationOptions& co) {
  std::vector<std::string> out;
  if (!co.reach) return out;
  if (co.laws.empty()) out.push_back(co.out_dir);
  for (const std::string& l : co.laws) out.push_back(co.out_dir + "/" + l);
  std::erase_if(out, [](const std::string& d) {
    return !std::filesystem::exists(std::filesystem::path(d) / "reach.json");
  });
  return out;
}
}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  studies::CalibrationOptions* opt = &args->cal;
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Find the micro parameters (kn, alpha, mu, beta, eta, or any numeric config key) that "
      "make the numerical sand match a laboratory table (sigma3_kPa, young_modulus_MPa, "
      "poisson_ratio, peak_friction_angle_deg, dilatancy_angle_deg; any subset; optional "
      "weight_* columns) and/or measured curves (--target-curves), then verify the result with a "
      "series on the search's own full-level sample (samples/, named by calibrated.toml). Writes "
      "DIR/calibrated.toml, DIR/calibration.csv + .h5 (every DEM test), "
      "DIR/candidates.csv, DIR/report.json, DIR/verification/ and DIR/journal.jsonl (a rerun "
      "with the same arguments continues from it). Under `mpirun -n N` the DEM tests go to the MPI "
      "ranks (--jobs is then ignored).\nExit codes: 0 done, 2 bad input, "
      "3 interrupted (best so far written, not verified), 1 other failure.");
  add_config_options(*cmd, args->config);
  cmd->add_option("-t,--target", opt->target_path,
                  "Laboratory target table (CSV); this and/or --target-curves")
      ->check(CLI::ExistingFile);
  cmd->add_option("--target-curves", opt->curves_path,
                  "Measured curves (CSV: sigma3_kPa, axial_strain, deviator_kPa and/or "
                  "volumetric_strain, one row per point): one error term per curve and quantity, "
                  "the RMS misfit over the measured points as a fraction of the curve's scale "
                  "(largest q, range of epsv; tolerance 10 %). With or instead of --target")
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", opt->out_dir, "Output directory")->required();
  cmd->add_option(
         "--free", opt->free,
         "Free parameters: kn, alpha, mu, beta, eta (young, poisson under hertz_mindlin), porosity "
         "(the sample's: each candidate grows its own), or config keys (material.kn_pa)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--bounds", opt->bounds,
                  "KEY=LO:HI bounds of a free parameter, e.g. --bounds kn=1e8:1e10,mu=20:40 "
                  "(defaults: kn base/20..base*20, alpha 0.005..1, mu 5..60, beta 0..1, eta 0..3, "
                  "porosity 0.36..0.46)")
      ->delimiter(',');
  cmd->add_option("--jobs", opt->jobs, "DEM tests run at once (each with its own threads)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--budget-minutes", opt->budget_minutes,
                  "Wall time for the search (a round or refinement step that would end past it "
                  "is not started); then the best so far is verified")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--screen-count", opt->screen_count,
                  "Spheres of the screening sample (0: no screening; default count/5 when that "
                  "is >= 1000)")
      ->check(CLI::Range(int64_t(0), int64_t(100000000)));
  cmd->add_option("--elastic-strain", opt->elastic_strain,
                  "Axial strain of the elastic (E, nu) tests")
      ->check(CLI::Range(0.001, 0.1))
      ->capture_default_str();
  cmd->add_option("--refine-evaluations", opt->refine_evaluations,
                  "Candidates of the derivative-free refinement at most (0: none)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--strategy", opt->strategy,
                  "Search: staged (Gauss-Newton phases, space mapping, BOBYQA to the budget), "
                  "surrogate (a screen design, then a least-squares trust region on modelled "
                  "residuals, screen then full; ends when it converges) or fast (E and nu "
                  "always on the full sample sheared to --elastic-strain, phi and psi on the "
                  "screen sample shifted by full points; space mapping, no BOBYQA)")
      ->check(CLI::IsMember({"staged", "surrogate", "fast"}))
      ->capture_default_str();
  cmd->add_flag("--no-sensitivity", args->no_sensitivity,
                "Skip the one-at-a-time runs around the result (DIR/figures/sensitivity.csv)");
  cmd->add_option("--laws", opt->laws,
                  "Calibrate each contact law (linear, hertz_mindlin) in DIR/<law>/ with an even "
                  "share of the budget and compare their verifications (DIR/laws.json, "
                  "laws.csv; DIR/calibrated.toml is the better law's). kn and alpha name "
                  "young and poisson for hertz_mindlin")
      ->delimiter(',');
  cmd->add_flag("--no-reach", args->no_reach,
                "Skip the reach (a space-filling design at the screen level whose verdicts "
                "say which targets the free parameters can give; see `triax reach`)");
  cmd->add_flag("--keep-weights", opt->keep_weights,
                "Keep the table's weights for targets the reach finds unreachable (default: "
                "lowered so the nearest attained value counts as one tolerance)");
  cmd->add_flag("--lower-conflicting", opt->lower_conflicting,
                "Also lower the weights of targets the reach finds conflicting (reachable alone, "
                "not with the others) to their value at the compromise point (default: only "
                "targets outside what any design test gave are lowered)");
  cmd->add_option("--reach-samples", opt->reach_samples,
                  "Parameter sets of the reach's design (0: 4 per free parameter + 4, at least 8)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", opt->quiet, "No progress on stderr");
  cmd->callback([args]() {
    studies::CalibrationOptions& co = args->cal;
    const TriaxConfig base = load_config_or_exit(args->config);
    studies::CalibrationTargets targets;
    try {
      targets = studies::load_calibration_targets(co.target_path, co.curves_path);
    } catch (const studies::TargetError& e) {
      std::fprintf(stderr, "triax: target error: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
    co.config_origin = args->config.file;
    co.sensitivity = !args->no_sensitivity;
    co.reach = !args->no_reach;
    const std::unique_ptr<studies::Farm> farm = calibration_farm(co, args->config);
    if (!farm) return;  // an MPI worker rank, done
    auto evaluator = studies::make_farm_evaluator(*farm);
    studies::CalibrationOutcome r;
    try {
      if (!co.laws.empty()) {
        std::vector<ContactLaw> laws;
        for (const std::string& l : co.laws) laws.push_back(studies::parse_contact_law(l));
        r = studies::run_law_comparison(base, targets, co, laws, *evaluator);
      } else {
        r = studies::run_calibration(base, targets, co, *evaluator);
      }
    } catch (const ConfigError& e) {
      std::fprintf(stderr, "triax: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const PackingError& e) {
      std::fprintf(stderr, "triax: %s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "triax: calibration failed: %s\n", e.what());
      throw CLI::RuntimeError(1);
    }
    // The reach's figure (the calibration's first phase wrote reach.json), and per law.
    for (const std::string& d : reach_dirs(co)) try {
        plots::write_reach_figure(d);
      } catch (const std::exception&) {
      }
    std::printf(
        "calibrated set in %s/calibrated.toml (%lld DEM tests run, %lld replayed from "
        "the journal)%s\n",
        co.out_dir.c_str(), static_cast<long long>(r.runs), static_cast<long long>(r.replayed),
        r.verified ? (r.within_tolerance ? "; verification within tolerance"
                                         : "; verification NOT within tolerance (see report.json)")
                   : "");
    if (r.exit_code != 0) throw CLI::RuntimeError(r.exit_code);
  });
}

}  // namespace triax
