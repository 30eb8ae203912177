// A closed-form stand-in for the DEM tests of a calibration, shared by the calibration's
// tests: E(kn, alpha, sigma3) and nu(alpha, sigma3), smooth and monotonic as the DEM's are
// (paper §6), so the true optimum is unique; the screen level (a packing named screen.txt)
// is biased the way the small Labenne sample is (E +45 %, nu +0.03).
#pragma once
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "app/formats/config_file.hpp"
#include "app/studies/calibration/evaluator.hpp"
#include "app/studies/calibration/target_table.hpp"

namespace triax::studies::testing {

constexpr double kTrueKn = 2.0e9, kTrueAlpha = 0.10;

inline bool on_screen(const TriaxConfig& c) {
  return std::filesystem::path(c.sample.packing_file).filename() == "screen.txt";
}

// E grows as kn and as sqrt(sigma3), falls slowly with alpha; nu falls with ln(alpha).
inline double model_e(double kn, double alpha, double sigma3, bool screen) {
  return 40e6 * (kn / 1e9) * std::sqrt(sigma3 / 100e3) * std::pow(alpha / 0.04, 0.15) *
         (screen ? 1.45 : 1.0);
}
inline double model_nu(double alpha, double sigma3, bool screen) {
  return 0.30 - 0.06 * std::log(alpha / 0.04) + 0.01 * (sigma3 / 100e3) + (screen ? 0.03 : 0);
}

class AnalyticEvaluator final : public Evaluator {
 public:
  int full_tests = 0, screen_tests = 0;
  std::vector<EvalJob> seen;  // every job asked, in order
  std::vector<EvalResult> evaluate(const std::vector<EvalJob>& jobs,
                                   const std::function<void(const EvalResult&)>& on_done) override {
    std::vector<EvalResult> out;
    for (const EvalJob& j : jobs) {
      seen.push_back(j);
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
  int tests() const { return full_tests + screen_tests; }
};

inline std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The lab table the analytic model gives at the true point (E and nu at these pressures).
inline TargetTable analytic_target(const std::vector<double>& pressures = {100e3, 300e3}) {
  std::ostringstream csv;
  csv << "sigma3_kPa,young_modulus_MPa,poisson_ratio\n";
  for (double s3 : pressures)
    csv << s3 / 1e3 << ',' << model_e(kTrueKn, kTrueAlpha, s3, false) / 1e6 << ','
        << model_nu(kTrueAlpha, s3, false) << '\n';
  return parse_target_table(csv.str(), "analytic.csv");
}

// quick.toml on the fixed 300-sphere packing: no sample is generated (no engine run).
inline TriaxConfig packing_config() {
  const std::string src = TRIAX_SOURCE_DIR;
  return load_config_file(
      src + "/assets/configs/quick.toml",
      {"sample.packing_file=" + src + "/tests/cli/data/tiny_packing_300.txt",
       "test.axial_strain_max=0.02", "test.snapshot_interval=0", "test.threads=1"});
}

inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() /
                 ("triax_cal_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace triax::studies::testing
