// A sample a level cannot reach (levels.hpp): with the porosity free, the 200-sphere screen
// sample jams at 0.42 where the 400-sphere full one does not. Its growth is tried once (a
// batch that asks for it twice, a later batch and the sensitivity do not grow it again;
// samples/NAME.failed keeps it for a resumed calibration), the candidate is evaluated at
// the full level, and the sensitivity around such a point runs at the full level. Real
// sample growth (the engine), analytic tests (analytic_evaluator.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "analytic_evaluator.hpp"
#include "app/formats/config_file.hpp"
#include "app/studies/calibration/evaluation.hpp"
#include "app/studies/calibration/events.hpp"
#include "app/studies/calibration/report/sensitivity.hpp"

using namespace triax;
using namespace triax::studies;
using namespace triax::studies::calibration;
using namespace triax::studies::testing;
namespace fs = std::filesystem;

namespace {

int count_lines(const std::vector<std::string>& lines, const std::string& what) {
  int n = 0;
  for (const std::string& l : lines) n += l.find(what) != std::string::npos;
  return n;
}

int files_ending(const fs::path& dir, const std::string& suffix) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    n += name.size() >= suffix.size() &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  return n;
}

}  // namespace

TEST(CalibrationUnreachableSample, GrownOnceAndEvaluatedAtTheLevelThatCan) {
  const fs::path dir = scratch_dir("unreachable");
  const TriaxConfig base = parse_config(
      read_all(fs::path(TRIAX_SOURCE_DIR) / "assets/configs/quick.toml"), "quick.toml",
      {"sample.count=400", "sample.porosity=0.44", "sample.size_m=[0.6777, 1.3554, 0.6777]",
       "test.axial_strain_max=0.004", "test.snapshot_interval=0", "test.threads=1"});
  const ParameterSpace space(base, {"porosity"}, {"porosity=0.40:0.45"});
  const Objective objective(analytic_target(), nullptr, 0.01, base.test.axial_strain_max);
  std::vector<std::string> lines;
  CalibrationEvents events;
  events.on_message = [&](const std::string& l) { lines.push_back(l); };
  const Log log(true, &events);
  LevelSettings set;
  set.screen_count = 200;
  set.need_strength = false;
  set.sample_keys = {"sample.porosity"};
  Journal journal((dir / "journal.jsonl").string(), "unreachable test");
  Levels levels(base, set, dir, false, log);
  levels.prepare();
  ASSERT_TRUE(levels.screening()) << "the 200-sphere screen sample at 0.44 should grow";
  const int prepared = levels.growths();  // full and screen
  EXPECT_EQ(prepared, 2);
  CalibrationOptions opt;
  AnalyticEvaluator ev;
  Evaluation evaluation(space, objective, levels, ev, journal, opt, log);
  const std::vector<double> low = space.to_unit({0.42}), high = space.to_unit({0.44});

  // Twice in one batch: the screen sample at 0.42 is tried once and the candidates go to
  // the full level, where it grows; 0.44 stays on the screen level.
  const std::vector<Candidate> cs = evaluation.evaluate("joint", levels.screen(), {low, low, high});
  ASSERT_EQ(cs.size(), 3u);
  for (int k : {0, 1}) {
    EXPECT_EQ(cs[k].level, "full_elastic") << k;
    EXPECT_TRUE(cs[k].ok) << k;
    EXPECT_TRUE(cs[k].full) << k;
  }
  EXPECT_EQ(cs[2].level, "screen_elastic");
  // The samples each generation has (its own at 0.44, the full one 0.42 too): the nearest
  // the screen has to 0.42 is its own, which it reaches without a growth.
  EXPECT_EQ(levels.grown(levels.screen()), (std::vector<std::vector<double>>{{0.44}}));
  EXPECT_EQ(levels.grown(levels.full_elastic()),
            (std::vector<std::vector<double>>{{0.44}, {0.42}}));
  const std::vector<double> near = evaluation.nearest_in_reach(levels.screen(), low);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_NEAR(near[0], high[0], 1e-12);
  EXPECT_EQ(evaluation.nearest_in_reach(levels.full_elastic(), low), low);
  EXPECT_EQ(levels.growths(), prepared + 2);  // screen at 0.42 (failed), full at 0.42
  EXPECT_EQ(levels.failed_growths(), 1);
  EXPECT_EQ(count_lines(lines, "cannot be grown ("), 1);
  EXPECT_EQ(count_lines(lines, "its sample could not be generated"), 0);
  EXPECT_TRUE(fs::exists(dir / "samples" / "screen_porosity0.42.failed"));
  EXPECT_FALSE(fs::exists(dir / "samples" / "screen_porosity0.42.txt"));
  EXPECT_TRUE(fs::exists(dir / "samples" / "full_porosity0.42.txt"));

  // A later batch and the sensitivity around 0.42 (0.415 and 0.425): no second try of the
  // failed sample; the sensitivity, whose centre the screen cannot grow, runs on the full
  // level (its two moves grown there only).
  evaluation.evaluate("refine", levels.screen(), {low});
  const SensitivityRuns sr = write_sensitivity(evaluation, levels, cs[0], dir);
  EXPECT_EQ(sr.level, "full_elastic");
  EXPECT_TRUE(sr.centre.ok);
  EXPECT_TRUE(sr.minus[0].ok && sr.plus[0].ok);
  EXPECT_EQ(count_lines(lines, "cannot be grown ("), 1);
  EXPECT_EQ(levels.failed_growths(), 1);
  EXPECT_EQ(files_ending(dir / "samples", ".failed"), 1);
  EXPECT_EQ(levels.growths(), prepared + 4);
  EXPECT_EQ(count_lines(lines, "cannot grow every point's sample"), 1);
  const std::string csv = read_all(dir / "figures" / "sensitivity.csv");
  EXPECT_EQ(csv.find("screen_elastic"), std::string::npos) << csv;

  // A resumed calibration reads the failures: nothing grown again.
  lines.clear();
  Levels resumed(base, set, dir, true, log);
  resumed.prepare();
  TriaxConfig at_low = space.apply({0.42});
  EXPECT_FALSE(resumed.reaches(resumed.screen(), at_low));
  EXPECT_EQ(resumed.reachable(resumed.screen(), at_low).name, "full_elastic");
  EXPECT_EQ(resumed.growths(), 0);
  EXPECT_EQ(count_lines(lines, "not tried again"), 1);
  EXPECT_EQ(count_lines(lines, "cannot be grown ("), 0);
  fs::remove_all(dir);
}
