// The calibration's output space mapping between fidelity levels, against an analytic
// evaluator: closed-form E(kn, alpha, sigma3) and nu(alpha) stand in for the DEM tests, and
// the screen level is biased the way the small Labenne sample is (E +45 %, nu +0.03). The
// screen optimum is then far from the full one; only the mapping (the full - screen offset
// added to the screen residuals) can take the search to the full optimum, on cheap screen
// evaluations with a few full ones. Sample generation and the verification series still run
// the real engine, on a small loose sample.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/formats/config_file.hpp"
#include "app/studies/calibration.hpp"
#include "app/studies/target_table.hpp"

using namespace triax;
using namespace triax::studies;
namespace fs = std::filesystem;

namespace {

constexpr double kTrueKn = 2.0e9, kTrueAlpha = 0.10;

bool on_screen(const TriaxConfig& c) {
  return fs::path(c.sample.packing_file).filename() == "screen.txt";
}

// E grows as kn and as sqrt(sigma3), falls slowly with alpha; nu falls with ln(alpha). Both
// are smooth and monotonic, as the DEM's are (paper §6), so the true optimum is unique.
double model_e(double kn, double alpha, double sigma3, bool screen) {
  return 40e6 * (kn / 1e9) * std::sqrt(sigma3 / 100e3) * std::pow(alpha / 0.04, 0.15) *
         (screen ? 1.45 : 1.0);
}
double model_nu(double alpha, double sigma3, bool screen) {
  return 0.30 - 0.06 * std::log(alpha / 0.04) + 0.01 * (sigma3 / 100e3) + (screen ? 0.03 : 0);
}

class AnalyticEvaluator final : public Evaluator {
 public:
  int full_tests = 0, screen_tests = 0;
  std::vector<EvalResult> evaluate(const std::vector<EvalJob>& jobs,
                                   const std::function<void(const EvalResult&)>& on_done) override {
    std::vector<EvalResult> out;
    for (const EvalJob& j : jobs) {
      const bool s = on_screen(j.config);
      (s ? screen_tests : full_tests) += 1;
      EvalResult r;
      r.id = j.id;
      r.ok = true;
      r.summary.sigma3 = j.config.test.sigma3;
      r.summary.status = "completed";
      r.summary.particles = j.config.sample.count;
      const Material& m = j.config.material;
      r.summary.macro.young_modulus = model_e(m.kn, m.alpha, j.config.test.sigma3, s);
      r.summary.macro.poisson_ratio = model_nu(m.alpha, j.config.test.sigma3, s);
      if (on_done) on_done(r);
      out.push_back(r);
    }
    return out;
  }
  int workers() const override { return 2; }
  std::string describe() const override { return "analytic"; }
};

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(CalibrationMapping, ReachesTheFullOptimumFromABiasedScreenLevel) {
  // A small loose sample: its generation and the verification series run the engine.
  const TriaxConfig base =
      parse_config(read_all(fs::path(TRIAX_SOURCE_DIR) / "assets/configs/quick.toml"), "quick.toml",
                   {"sample.count=500", "sample.porosity=0.45", "sample.size_m=[0.80, 1.60, 0.80]",
                    "test.axial_strain_max=0.004", "test.snapshot_interval=0", "test.threads=1"});
  std::ostringstream csv;
  csv << "sigma3_kPa,young_modulus_MPa,poisson_ratio\n";
  for (double s3 : {100e3, 300e3})
    csv << s3 / 1e3 << ',' << model_e(kTrueKn, kTrueAlpha, s3, false) / 1e6 << ','
        << model_nu(kTrueAlpha, s3, false) << '\n';
  const TargetTable target = parse_target_table(csv.str(), "analytic.csv");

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
