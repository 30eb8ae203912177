// Why a calibration stopped (report.hpp stop_reason): "converged" only when every term of
// the best is within its tolerance; a search whose phases end with budget left and a term
// outside says "stalled". Against the analytic evaluator: a table the model can meet, and
// one it cannot (nu falling with the pressure where the model's rises). Sample generation
// and the verification run the engine on a small loose sample.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analytic_evaluator.hpp"
#include "app/formats/config_file.hpp"
#include "app/studies/calibration/calibration.hpp"
#include "app/studies/calibration/report/report.hpp"

using namespace triax;
using namespace triax::studies;
using namespace triax::studies::calibration;
using namespace triax::studies::testing;
namespace fs = std::filesystem;

namespace {

nlohmann::json calibrate(const TargetTable& target, const std::string& name) {
  const TriaxConfig base =
      parse_config(read_all(fs::path(TRIAX_SOURCE_DIR) / "assets/configs/quick.toml"), "quick.toml",
                   {"sample.count=500", "sample.porosity=0.45", "sample.size_m=[0.80, 1.60, 0.80]",
                    "test.axial_strain_max=0.004", "test.snapshot_interval=0", "test.threads=1"});
  const fs::path dir = scratch_dir("stop_" + name);
  CalibrationOptions opt;
  opt.out_dir = dir.string();
  opt.free = {"kn", "alpha"};
  opt.screen_count = 0;
  opt.refine_evaluations = 8;
  opt.sensitivity = false;
  opt.quiet = true;
  opt.budget_minutes = 10;
  AnalyticEvaluator ev;
  run_calibration(base, target, opt, ev);
  const auto rep = nlohmann::json::parse(read_all(dir / "report.json"));
  fs::remove_all(dir);
  return rep;
}

}  // namespace

TEST(CalibrationStop, ConvergedOnlyWithEveryTermWithinTolerance) {
  const auto met = calibrate(analytic_target(), "met");
  EXPECT_EQ(met["stopped_by"], "converged");
  EXPECT_TRUE(met["calibration_sample"]["terms_outside_tolerance"].empty());

  // nu 0.40 at 100 kPa and 0.20 at 300 kPa: no alpha gives both within 10 %.
  std::ostringstream csv;
  csv << "sigma3_kPa,young_modulus_MPa,poisson_ratio\n"
      << "100," << model_e(kTrueKn, kTrueAlpha, 100e3, false) / 1e6 << ",0.40\n"
      << "300," << model_e(kTrueKn, kTrueAlpha, 300e3, false) / 1e6 << ",0.20\n";
  const auto unmet = calibrate(parse_target_table(csv.str(), "unmet.csv"), "unmet");
  EXPECT_EQ(unmet["stopped_by"], "stalled") << "budget left, terms outside: not converged";
  EXPECT_LT(unmet["search_wall_seconds"].get<double>(), 600);
  const auto& outside = unmet["calibration_sample"]["terms_outside_tolerance"];
  ASSERT_FALSE(outside.empty());
  for (const auto& t : outside) EXPECT_EQ(t["term"], "nu") << t;
}

TEST(CalibrationStop, Reasons) {
  Candidate c;
  c.id = 3;
  c.max_term = 0.7;
  EXPECT_EQ(stop_reason(false, false, c), "converged");
  c.max_term = 1.3;
  EXPECT_EQ(stop_reason(false, false, c), "stalled");
  EXPECT_EQ(stop_reason(false, true, c), "budget");
  EXPECT_EQ(stop_reason(true, true, c), "interrupted");
  Candidate none;
  EXPECT_EQ(stop_reason(false, false, none), "stalled");
}
