// The Calibrate panel's session (app/studio/calibrate_session.hpp) without the GUI: a
// "GUI" thread (the test) takes the published progress as fast as it can while the
// calibration runs on the session's thread; built with ThreadSanitizer (the session and this
// file instrumented), so an unsynchronised exchange fails the test. Checks the snapshots
// only grow, the end state and outputs, Stop as Ctrl-C (exit 3, best so far written) and the
// refusal of bad input before anything starts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "app/formats/config_file.hpp"
#include "app/studies/calibration/target_table.hpp"
#include "app/studio/calibrate_session.hpp"

namespace fs = std::filesystem;
using namespace triax;
using namespace triax::studio;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("triax_calsession_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// quick.toml on the fixed 300-sphere packing, sheared to 2 %: a test takes ~0.1 s.
TriaxConfig tiny_config() {
  const std::string src = TRIAX_SOURCE_DIR;
  return load_config_file(
      src + "/assets/configs/quick.toml",
      {"sample.packing_file=" + src + "/tests/cli/data/tiny_packing_300.txt",
       "test.axial_strain_max=0.02", "test.snapshot_interval=0", "test.threads=1"});
}

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

size_t csv_rows(const fs::path& p) {
  std::ifstream f(p);
  std::string line;
  size_t n = 0;
  while (std::getline(f, line)) n += !line.empty();
  return n > 0 ? n - 1 : 0;  // the header
}

// Polls like the GUI until the session ends; checks every snapshot against the previous.
std::shared_ptr<const CalibrationProgress> follow(
    CalibrateSession& s, int* snapshots,
    const std::function<void(const CalibrationProgress&)>& each = {}) {
  std::shared_ptr<const CalibrationProgress> last = s.progress();
  *snapshots = 0;
  for (;;) {
    const bool finished = s.finished();
    auto p = s.progress();
    EXPECT_TRUE(p);
    EXPECT_GE(p->serial, last->serial);
    EXPECT_GE(p->tests.size(), last->tests.size());
    EXPECT_GE(p->candidates.size(), last->candidates.size());
    if (p->serial != last->serial) ++*snapshots;
    // Read what the panel reads (the curves are shared, immutable).
    size_t points = 0;
    for (const auto& t : p->tests)
      if (t.curve) points += t.curve->size();
    (void)points;
    if (each) each(*p);
    last = p;
    if (finished) return s.progress();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace

TEST(CalibrateSession, KnAloneRunsToTheEndAndPublishesAsItGoes) {
  const fs::path d = scratch("kn");
  CalibrationSetup c;
  c.base = tiny_config();
  // About the E that kn = 2e9 gives on this packing (tests/cli/calibrate_kn.sh).
  c.target_path = write(d / "target.csv", "sigma3_kPa,young_modulus_MPa\n150,33.25\n");
  c.free = {"kn"};
  c.jobs = 2;
  c.refine_evaluations = 4;
  c.sensitivity = false;
  c.out_dir = (d / "out").string();
  CalibrateSession s(c);
  int snapshots = 0;
  const auto p = follow(s, &snapshots);
  EXPECT_EQ(p->state, CalibrationState::Done) << p->error;
  EXPECT_EQ(p->exit_code, 0);
  EXPECT_TRUE(p->verified);
  ASSERT_EQ(p->params.size(), 1u);
  EXPECT_EQ(p->params[0].key, "material.kn_pa");
  ASSERT_EQ(p->calibrated.size(), 1u);
  EXPECT_EQ(p->calibrated, p->best_x);
  EXPECT_NEAR(p->calibrated[0] / 2e9, 1, 0.05);
  EXPECT_GT(snapshots, 3);
  // The panel's table is calibration.csv, row for row.
  EXPECT_EQ(p->tests.size(), csv_rows(d / "out" / "calibration.csv"));
  EXPECT_EQ(p->candidates.size(), csv_rows(d / "out" / "candidates.csv"));
  for (const auto& t : p->tests) {
    EXPECT_TRUE(t.ok) << t.error;
    EXPECT_TRUE(t.curve && !t.curve->empty()) << "test " << t.evaluation;
  }
  ASSERT_EQ(p->verification.size(), 1u);
  EXPECT_TRUE(p->verification[0].completed);
  EXPECT_TRUE(p->verification[0].curve && !p->verification[0].curve->empty());
  EXPECT_TRUE(fs::exists(d / "out" / "calibrated.toml"));
  fs::remove_all(d);
}

TEST(CalibrateSession, StopIsCtrlC) {
  const fs::path d = scratch("stop");
  CalibrationSetup c;
  c.base = tiny_config();
  c.target_path = write(d / "target.csv",
                        "sigma3_kPa,young_modulus_MPa,poisson_ratio\n100,63.9,0.28\n"
                        "200,95.6,0.27\n300,120.3,0.38\n");
  c.jobs = 2;  // five free parameters: far more work than the test waits for
  c.out_dir = (d / "out").string();
  CalibrateSession s(c);
  int snapshots = 0;
  const auto p = follow(s, &snapshots, [&](const CalibrationProgress& v) {
    if (v.best_candidate >= 0) s.stop();  // the first decisive candidate is in
  });
  EXPECT_TRUE(s.stop_requested());
  EXPECT_EQ(p->state, CalibrationState::Stopped) << p->error;
  EXPECT_EQ(p->exit_code, 3);
  EXPECT_FALSE(p->verified);
  EXPECT_TRUE(p->verification.empty());
  ASSERT_EQ(p->calibrated.size(), 5u);
  EXPECT_TRUE(fs::exists(d / "out" / "calibrated.toml"));
  EXPECT_TRUE(fs::exists(d / "out" / "report.json"));
  EXPECT_FALSE(fs::exists(d / "out" / "verification" / "envelope.json"));
  fs::remove_all(d);
}

TEST(CalibrateSession, BadInputIsRefusedBeforeStarting) {
  const fs::path d = scratch("bad");
  CalibrationSetup c;
  c.base = tiny_config();
  c.out_dir = (d / "out").string();
  c.target_path = write(d / "twice.csv", "sigma3_kPa,young_modulus_MPa\n100,60\n100,70\n");
  try {
    CalibrateSession s(c);
    FAIL() << "a sigma3 twice was accepted";
  } catch (const studies::TargetError& e) {
    EXPECT_NE(std::string(e.what()).find(":3"), std::string::npos) << e.what();  // the line
  }
  c.target_path = write(d / "ok.csv", "sigma3_kPa,young_modulus_MPa\n100,60\n");
  c.free = {"kn"};
  c.bounds = {"kn=-1:1e9"};
  try {
    CalibrateSession s(c);
    FAIL() << "a negative kn bound was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("kn"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(d / "out"));  // nothing started, nothing written
  fs::remove_all(d);
}
