// The calibration's output space mapping between fidelity levels, against an analytic
// evaluator: closed-form E(kn, alpha, sigma3) and nu(alpha) stand in for the DEM tests, and
// the screen level is biased the way the small Labenne sample is (E +45 %, nu +0.03). The
// screen optimum is then far from the full one; only the mapping (the full - screen offset
// added to the screen residuals) can take the search to the full optimum, on cheap screen
// evaluations with a few full ones. Sample generation and the verification series still run
// the real engine, on a small loose sample.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "analytic_evaluator.hpp"
#include "app/formats/config_file.hpp"
#include "app/studies/calibration/calibration.hpp"
#include "app/studies/calibration/target_table.hpp"

using namespace triax;
using namespace triax::studies;
using namespace triax::studies::testing;
namespace fs = std::filesystem;

TEST(CalibrationMapping, ReachesTheFullOptimumFromABiasedScreenLevel) {
  // A small loose sample: its generation and the verification series run the engine.
  const TriaxConfig base =
      parse_config(read_all(fs::path(TRIAX_SOURCE_DIR) / "assets/configs/quick.toml"), "quick.toml",
                   {"sample.count=500", "sample.porosity=0.45", "sample.size_m=[0.80, 1.60, 0.80]",
                    "test.axial_strain_max=0.004", "test.snapshot_interval=0", "test.threads=1"});
  const TargetTable target = analytic_target({100e3, 300e3});

  const fs::path dir = fs::temp_directory_path() / ("triax_mapping_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  CalibrationOptions opt;
  opt.out_dir = dir.string();
  opt.free = {"kn", "alpha"};
  opt.screen_count = 200;
  opt.refine_evaluations = 0;  // no derivative-free refinement: the mapping alone
  opt.sensitivity = false;
  opt.quiet = true;
  opt.budget_minutes = 10;
  AnalyticEvaluator ev;
  const CalibrationOutcome out = run_calibration(base, target, opt, ev);
  ASSERT_EQ(out.calibrated.size(), 2u);
  const double kn = out.calibrated[0], alpha = out.calibrated[1];
  // The screen level's own optimum: E / 1.45 (kn 31 % low) and nu 0.03 high (alpha high).
  // The mapped result is the full optimum.
  EXPECT_NEAR(kn / kTrueKn, 1.0, 0.01) << "kn " << kn;
  EXPECT_NEAR(alpha / kTrueAlpha, 1.0, 0.02) << "alpha " << alpha;
  // Most of the search ran on the screen level; the full level only measured where it went.
  EXPECT_GT(ev.screen_tests, 2 * ev.full_tests) << ev.screen_tests << " vs " << ev.full_tests;
  EXPECT_LE(ev.full_tests, 2 * 2 * 4) << "more than four mapping rounds of two pressures";
  const std::string cands = read_all(dir / "candidates.csv");
  EXPECT_NE(cands.find(",mapped,"), std::string::npos) << "no mapped candidate";
  // The result is the full level's candidate, not the screen level's.
  const auto report = nlohmann::json::parse(read_all(dir / "report.json"));
  EXPECT_EQ(report["calibration_sample"]["level"], "full_elastic");
  fs::remove_all(dir);
}
