// The calibration's fidelity levels (app/studies/calibration/levels.hpp): which sample and
// which shear each level uses, when there is a screening level, and that a resumed
// calibration reuses the samples it made. The sample generation runs the engine on a small
// loose sample (a few hundred spheres).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "analytic_evaluator.hpp"
#include "app/studies/calibration/levels.hpp"
#include "engine/packing_io.hpp"

using namespace triax;
using namespace triax::studies;
using namespace triax::studies::calibration;
using namespace triax::studies::testing;
namespace fs = std::filesystem;

namespace {

TriaxConfig small_config() {
  return parse_config(
      read_all(fs::path(TRIAX_SOURCE_DIR) / "assets/configs/quick.toml"), "quick.toml",
      {"sample.count=500", "sample.porosity=0.45", "sample.size_m=[0.80, 1.60, 0.80]",
       "test.axial_strain_max=0.004", "test.snapshot_interval=0", "test.threads=1"});
}

}  // namespace

TEST(CalibrationLevels, APackingFileIsEveryLevelsSampleAndTheShearsDiffer) {
  const fs::path dir = scratch_dir("levels_packing");
  const TriaxConfig base = packing_config();
  LevelSettings set;
  set.screen_count = 100;  // ignored: the sample is read from the packing
  set.elastic_strain = 0.008;
  set.threads_per_test = 3;
  Levels levels(base, set, dir, false, Log(true, nullptr));
  levels.prepare();
  EXPECT_FALSE(levels.screening());
  EXPECT_EQ(levels.screen_count(), 0);
  EXPECT_EQ(levels.screen().name, "full");
  EXPECT_EQ(levels.screen_elastic().name, "full_elastic");
  EXPECT_TRUE(levels.full().full && !levels.full().elastic);
  EXPECT_TRUE(levels.full_elastic().elastic);
  EXPECT_FALSE(fs::exists(dir / "samples"));  // nothing generated
  const TriaxConfig e = levels.config(levels.full_elastic(), base);
  const TriaxConfig f = levels.config(levels.full(), base);
  for (const TriaxConfig& c : {e, f}) {
    EXPECT_EQ(c.sample.packing_file, base.sample.packing_file);
    EXPECT_EQ(c.test.threads, 3);
    EXPECT_EQ(c.test.snapshot_interval, 0);
  }
  EXPECT_NEAR(e.test.axial_strain_max, 0.008, 1e-15);
  EXPECT_EQ(f.test.axial_strain_max, base.test.axial_strain_max);
  // Only E and nu targeted: the full-strain levels are the elastic ones.
  set.need_strength = false;
  Levels elastic(base, set, dir, false, Log(true, nullptr));
  elastic.prepare();
  EXPECT_EQ(elastic.full().name, "full_elastic");
  EXPECT_EQ(elastic.screen().name, "full_elastic");
  fs::remove_all(dir);
}

TEST(CalibrationLevels, TheScreenSampleIsSmallerWithTheSameShapeAndIsReusedOnResume) {
  const fs::path dir = scratch_dir("levels_screen");
  const TriaxConfig base = small_config();
  LevelSettings set;
  set.screen_count = 200;
  std::vector<std::string> lines;
  CalibrationEvents events;
  events.on_message = [&](const std::string& l) { lines.push_back(l); };
  {
    Levels levels(base, set, dir, false, Log(true, &events));
    levels.prepare();
    ASSERT_TRUE(levels.screening());
    EXPECT_EQ(levels.screen_count(), 200);
    EXPECT_EQ(levels.screen().name, "screen");
    EXPECT_FALSE(levels.screen().full);
    EXPECT_EQ(fs::path(levels.screen().packing).filename(), "screen.txt");
    EXPECT_EQ(fs::path(levels.full().packing).filename(), "full.txt");
    const Packing screen = read_packing(levels.screen().packing);
    const Packing full = read_packing(levels.full().packing);
    EXPECT_EQ(screen.radii.size(), 200u);
    EXPECT_EQ(full.radii.size(), 500u);
    // The box scales with the cube root of the count: the same slenderness.
    const double k = std::cbrt(200.0 / 500.0);
    EXPECT_NEAR(levels.screen().sample.size[1], base.sample.size[1] * k, 1e-12);
    const double hs = screen.box_hi[1] - screen.box_lo[1], ws = screen.box_hi[0] - screen.box_lo[0];
    const double hf = full.box_hi[1] - full.box_lo[1], wf = full.box_hi[0] - full.box_lo[0];
    EXPECT_NEAR(hs / ws, hf / wf, 0.05 * hf / wf);
    // The screen level's tests start from its own sample.
    EXPECT_EQ(levels.config(levels.screen_elastic(), base).sample.packing_file,
              levels.screen().packing);
  }
  const auto stamp = fs::last_write_time(dir / "samples" / "screen.txt");
  lines.clear();
  Levels resumed(base, set, dir, true, Log(true, &events));
  resumed.prepare();
  EXPECT_EQ(fs::last_write_time(dir / "samples" / "screen.txt"), stamp);
  int reusing = 0;
  for (const std::string& l : lines) reusing += l.find("reusing") != std::string::npos;
  EXPECT_EQ(reusing, 2) << "the full and the screen sample";
  // A screening sample as large as the config's: no screening level.
  set.screen_count = 500;
  Levels none(base, set, dir, true, Log(true, nullptr));
  none.prepare();
  EXPECT_FALSE(none.screening());
  EXPECT_EQ(none.screen().name, "full");
  fs::remove_all(dir);
}

// A sample the tests wait for grows on all their cores (growth_threads): the same packing,
// byte for byte, as grown on one thread, and the tests still get their own thread count.
TEST(CalibrationLevels, AGrowthOnMoreThreadsGivesTheSamePacking) {
  std::string text[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path dir = scratch_dir(k ? "levels_growth2" : "levels_growth1");
    LevelSettings set;
    set.screen_count = 0;
    set.threads_per_test = 1;
    set.growth_threads = k ? 2 : 1;
    Levels levels(small_config(), set, dir, false, Log(true, nullptr));
    levels.prepare();
    EXPECT_EQ(levels.growths(), 1);
    text[k] = read_all(dir / "samples" / "full.txt");
    EXPECT_EQ(levels.config(levels.full(), small_config()).test.threads, 1);
    fs::remove_all(dir);
  }
  ASSERT_FALSE(text[0].empty());
  EXPECT_EQ(text[0], text[1]);
}
