// The calibration's report (app/studies/calibration/report/): the tables hold a row per DEM
// test and per candidate with what the figures read, calibrated.toml runs as a config with
// the calibrated values, and report.json counts the runs by level. Over the analytic
// evaluator on a fixed packing (no engine run).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "analytic_evaluator.hpp"
#include "app/studies/calibration/evaluation.hpp"
#include "app/studies/calibration/report/report.hpp"
#include "app/studies/calibration/report/tables.hpp"

using namespace triax;
using namespace triax::studies;
using namespace triax::studies::calibration;
using namespace triax::studies::testing;
namespace fs = std::filesystem;

namespace {

const TableColumn* column(const Table& t, const std::string& name) {
  for (const TableColumn& c : t.columns)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace

TEST(CalibrationReport, TablesAndReportHoldEveryTestAndTheBest) {
  const fs::path dir = scratch_dir("report");
  const TriaxConfig base = packing_config();
  const ParameterSpace space(base, {"kn", "alpha"}, {});
  const Objective objective(analytic_target(), nullptr, 0.01, base.test.axial_strain_max);
  Journal journal((dir / "journal.jsonl").string(), "report test");
  LevelSettings set;
  set.need_strength = false;
  const Log log(true, nullptr);
  Levels levels(base, set, dir, false, log);
  levels.prepare();
  CalibrationOptions opt;
  AnalyticEvaluator ev;
  Evaluation evaluation(space, objective, levels, ev, journal, opt, log);
  // Three candidates, the second the true point; then the first again (reused).
  const std::vector<double> truth = space.to_unit({kTrueKn, kTrueAlpha});
  evaluation.evaluate("elastic", levels.full(), {{0.2, 0.2}, truth, {0.8, 0.7}});
  evaluation.evaluate("refine", levels.full(), {{0.2, 0.2}});

  const Table tests = evaluations_table(evaluation);
  EXPECT_EQ(tests.rows(), 8u);  // four candidates at two pressures
  for (const char* c : {"phase", "level", "evaluation", "candidate", "source", "material.kn_pa",
                        "material.alpha", "sigma3_kPa", "completed", "young_modulus_MPa",
                        "poisson_ratio", "err_E_rel", "err_nu_rel", "wall_s", "elapsed_s", "error"})
    EXPECT_TRUE(column(tests, c)) << c;
  EXPECT_FALSE(column(tests, "err_q_curve_rel")) << "no target curves";
  const TableColumn& err_e = *column(tests, "err_E_rel");
  EXPECT_NEAR(err_e.numbers[2], 0.0, 1e-5);  // the true point at 100 kPa (the CSV: 6 digits)
  EXPECT_EQ(column(tests, "source")->texts[6], "reused");
  EXPECT_NEAR(column(tests, "young_modulus_MPa")->numbers[2],
              model_e(kTrueKn, kTrueAlpha, 100e3, false) / 1e6, 1e-6);

  const Table cands = candidates_table(evaluation);
  EXPECT_EQ(cands.rows(), 4u);
  const TableColumn& best = *column(cands, "best_so_far");
  const TableColumn& obj = *column(cands, "objective");
  for (size_t k = 1; k < best.numbers.size(); ++k) EXPECT_LE(best.numbers[k], best.numbers[k - 1]);
  EXPECT_EQ(best.numbers.back(), std::min({obj.numbers[0], obj.numbers[1], obj.numbers[2]}));
  EXPECT_LT(obj.numbers[1], 1e-8);
  // Every candidate is on the full sample here: its best is the best at any level.
  EXPECT_EQ(column(cands, "best_full_so_far")->numbers, best.numbers);

  write_tables(dir, evaluation, base, "analytic.csv");
  EXPECT_TRUE(fs::exists(dir / "calibration.csv"));
  EXPECT_TRUE(fs::exists(dir / "calibration.h5"));
  EXPECT_TRUE(fs::exists(dir / "candidates.csv"));

  const Candidate& b = evaluation.best();
  EXPECT_EQ(b.id, 1);
  ReportContext rc;
  rc.dir = dir;
  rc.base = &base;
  rc.config_origin = "quick.toml";
  rc.target_origin = "analytic.csv";
  rc.evaluator = ev.describe();
  rc.search_elapsed = 12.5;
  write_calibrated_toml(rc, space, b);
  const TriaxConfig cal = load_config_file((dir / "calibrated.toml").string());
  EXPECT_NEAR(cal.material.kn / kTrueKn, 1.0, 1e-6);
  EXPECT_NEAR(cal.material.alpha / kTrueAlpha, 1.0, 1e-6);
  EXPECT_EQ(cal.test.threads, base.test.threads);

  write_report_json(rc, evaluation, b, nlohmann::json::object(), false, "budget");
  const auto rep = nlohmann::json::parse(read_all(dir / "report.json"));
  EXPECT_EQ(rep["target"], "analytic.csv");
  EXPECT_EQ(rep["base_config"], "quick.toml");
  EXPECT_EQ(rep["stopped_by"], "budget");
  EXPECT_EQ(rep["runs"]["total"], 6);  // the reused tests are not new DEM tests
  EXPECT_EQ(rep["runs"]["by_level"]["full_elastic"], 6);
  EXPECT_EQ(rep["runs"]["reused_within_session"], 2);
  EXPECT_EQ(rep["runs"]["candidates"], 4);
  EXPECT_EQ(rep["calibration_sample"]["candidate"], 1);
  EXPECT_EQ(rep["calibration_sample"]["per_target"].size(), 2u);
  EXPECT_EQ(rep["free"].size(), 2u);
  EXPECT_EQ(rep["free"][0]["key"], "material.kn_pa");
  EXPECT_DOUBLE_EQ(rep["search_wall_seconds"].get<double>(), 12.5);
  EXPECT_TRUE(rep["screen_count"].is_null());
  EXPECT_FALSE(rep.contains("target_curves"));
  fs::remove_all(dir);
}

// calibrated.toml names the search's full-level sample relative to itself; a copy in
// another folder (--laws: the better law's set one level up) still leads to that packing.
TEST(CalibrationReport, CalibratedTomlNamesTheSearchSampleFromAnyFolder) {
  const fs::path dir = scratch_dir("report_packing");
  const fs::path law = dir / "linear";
  fs::create_directories(law / "samples");
  const TriaxConfig base = packing_config();
  fs::copy_file(base.sample.packing_file, law / "samples" / "full.txt");
  const ParameterSpace space(base, {"kn"}, {});
  Candidate best;
  best.id = 0;
  best.x = {kTrueKn};
  ReportContext rc;
  rc.dir = law;
  rc.base = &base;
  rc.config_origin = "quick.toml";
  rc.target_origin = "analytic.csv";
  rc.evaluator = "analytic";
  rc.search_elapsed = 1.0;
  rc.packing = (law / "samples" / "full.txt").string();
  write_calibrated_toml(rc, space, best);
  const std::string text = read_all(law / "calibrated.toml");
  EXPECT_NE(text.find("packing_file = \"samples/full.txt\""), std::string::npos) << text;
  EXPECT_NE(text.find("its generation keys: count = "), std::string::npos) << text;
  copy_calibrated_toml(law, dir);
  for (const fs::path& toml : {law / "calibrated.toml", dir / "calibrated.toml"}) {
    const TriaxConfig cal = load_config_file(toml.string());
    EXPECT_TRUE(fs::equivalent(cal.sample.packing_file, law / "samples" / "full.txt")) << toml;
    EXPECT_NEAR(cal.material.kn / kTrueKn, 1.0, 1e-6);
  }
  fs::remove_all(dir);
}
