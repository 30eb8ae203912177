// A run's folder through app/session: the file set of a new, a stopped and resumed, and a
// recorded run; results.xdmf always indexing results.h5's snapshots; a stopped run (its
// checkpoint) and a recorded run with its state (the studio's Save state) both continue to
// the uninterrupted run's bits, folder included.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "app/formats/config_file.hpp"
#include "app/formats/results_file.hpp"
#include "app/session/checkpointing.hpp"
#include "app/session/run_directory.hpp"
#include "app/session/run_loop.hpp"
#include "engine/state_hash.hpp"
#include "engine/world.hpp"

using namespace triax;
namespace fs = std::filesystem;

namespace {
// 300 spheres to 3 % axial strain, a snapshot every 1 %: about a second.
TriaxConfig tiny() {
  return parse_config(
      "", "tiny",
      {"sample.count=300", "sample.size_m=[0.616,1.232,0.616]", "sample.porosity=0.45",
       "test.axial_strain_max=0.03", "test.snapshot_interval=0.01", "test.threads=1"});
}

// ctest runs each test of this file in a process of its own, two at once (-j2): every
// process gets folders of its own (its pid), or one's reference run would be removed
// under another reading it.
std::string fresh_dir(const std::string& name) {
  const fs::path d =
      fs::path(testing::TempDir()) / ("triax_session_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  return d.string();
}

std::set<std::string> files_in(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) names.insert(e.path().filename().string());
  return names;
}

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

size_t xdmf_grids(const std::string& dir) {
  const std::string doc = read(fs::path(dir) / "results.xdmf");
  size_t n = 0;
  for (size_t at = doc.find("<Grid Name=\"spheres "); at != std::string::npos;
       at = doc.find("<Grid Name=\"spheres ", at + 1))
    ++n;
  return n;
}

const std::set<std::string> kFolder = {"curve.csv", "results.h5", "results.xdmf", "summary.json"};

struct Reference {
  std::string dir;
  uint64_t hash = 0;
};
// The uninterrupted run, once for the whole executable.
const Reference& reference() {
  static const Reference ref = [] {
    Reference r;
    r.dir = fresh_dir("reference");
    const TriaxConfig cfg = tiny();
    RunDirectory dir = RunDirectory::create(r.dir, cfg);
    TriaxialTest test(cfg);
    r.hash = run_test(test, &dir, {}).state_hash;
    return r;
  }();
  return ref;
}

// Continues dir's checkpoint to the end, as `triax resume` does.
RunResult resume(const std::string& dir, const TriaxConfig& cfg) {
  ResumePoint rp = load_resume_point(checkpoint_path(dir), cfg);
  RunDirectory d = RunDirectory::resume(dir, cfg, *rp.test, rp.snapshots, true);
  return run_test(*rp.test, &d, {});
}

void expect_same_folder_as_reference(const std::string& dir) {
  const std::string ref = reference().dir;
  EXPECT_EQ(read(fs::path(dir) / "curve.csv"), read(fs::path(ref) / "curve.csv"));
  // Bitwise continuation: the same snapshots, so the same ParaView index to the letter.
  EXPECT_EQ(read(fs::path(dir) / "results.xdmf"), read(fs::path(ref) / "results.xdmf"));
  EXPECT_EQ(ResultsReader((fs::path(dir) / "results.h5").string()).snapshot_count(),
            ResultsReader((fs::path(ref) / "results.h5").string()).snapshot_count());
}
}  // namespace

TEST(RunDirectory, NewFolderReplacesAnOlderRunsCheckpointsAndIndex) {
  const std::string d = fresh_dir("new");
  fs::create_directories(d);
  for (const char* f :
       {"checkpoint.h5", "checkpoint_prev.h5", "results_before_resume.h5", "results.xdmf"})
    std::ofstream(fs::path(d) / f) << "an older run's spheres 000000";
  const TriaxConfig cfg = tiny();
  RunDirectory dir = RunDirectory::create(d, cfg);
  EXPECT_FALSE(fs::exists(fs::path(d) / "checkpoint.h5"));
  EXPECT_FALSE(fs::exists(fs::path(d) / "checkpoint_prev.h5"));
  EXPECT_FALSE(fs::exists(fs::path(d) / "results_before_resume.h5"));
  EXPECT_EQ(xdmf_grids(d), 0u);
  EXPECT_NE(read(fs::path(d) / "results.xdmf").find("<Xdmf"), std::string::npos);
  dir.finish(TestSummary{}, {}, nullptr);
  EXPECT_EQ(files_in(d), kFolder);
  EXPECT_THROW(dir.finish(TestSummary{}, {}, nullptr), std::logic_error);
}

TEST(RunDirectory, FolderThatCannotBeMadeIsRefusedByName) {
  // A regular file where a parent folder should be: refused for root too (CI runs as root).
  const std::string f = fresh_dir("not_a_folder");
  std::ofstream(f) << "a file, not a folder";
  const std::string d = f + "/run";
  try {
    RunDirectory::create(d, tiny());
    ADD_FAILURE() << "a folder under a regular file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(d), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(d));
}

TEST(RunDirectory, UnwritableFolderIsRefusedByName) {
  if (geteuid() == 0) GTEST_SKIP() << "root writes anywhere (the case above holds for root)";
  const std::string d = fresh_dir("readonly");
  fs::create_directories(d);
  fs::permissions(d, fs::perms::owner_read | fs::perms::owner_exec);
  try {
    RunDirectory::create(d, tiny());
    ADD_FAILURE() << "a read-only folder was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(d), std::string::npos) << e.what();
  }
  fs::permissions(d, fs::perms::owner_all);
}

TEST(RunLoop, WritesTheWholeFolderAsTheTestGoes) {
  const std::string d = fresh_dir("loop");
  const TriaxConfig cfg = tiny();
  RunDirectory dir = RunDirectory::create(d, cfg);
  TriaxialTest test(cfg);
  size_t points = 0, lasts = 0;
  RunHooks hooks;
  hooks.on_point = [&](const TriaxialTest&, const CurvePoint&) { ++points; };
  hooks.on_chunk = [&](const TriaxialTest&, bool last) { lasts += last; };
  const RunResult r = run_test(test, &dir, {}, hooks);
  EXPECT_TRUE(r.completed) << r.error;
  EXPECT_EQ(r.state_hash, state_hash(test.world()));
  EXPECT_EQ(r.state_hash, reference().hash);
  EXPECT_EQ(r.checkpoints, 0);  // the default policy (off) writes none
  EXPECT_EQ(points, test.curve().size());
  EXPECT_EQ(lasts, 1u);
  EXPECT_EQ(files_in(d), kFolder);
  const ResultsReader results((fs::path(d) / "results.h5").string());
  EXPECT_EQ(results.snapshot_count(), 4u);  // 0, 1, 2 and 3 % of the shear
  EXPECT_EQ(xdmf_grids(d), results.snapshot_count());
  EXPECT_EQ(results.curve().size(), test.curve().size());
  EXPECT_TRUE(results.fabric("isotropic").has_value());
  EXPECT_TRUE(results.fabric("final").has_value());
  ASSERT_TRUE(results.summary().has_value());
  EXPECT_EQ(results.summary()->status, "completed");
}

TEST(RunLoop, StoppedRunLeavesACheckpointThatResumesBitwise) {
  const std::string d = fresh_dir("stopped");
  const TriaxConfig cfg = tiny();
  std::atomic<bool> stop{false};
  {
    RunDirectory dir = RunDirectory::create(d, cfg);
    TriaxialTest test(cfg);
    RunHooks hooks;
    hooks.on_chunk = [&](const TriaxialTest& t, bool) {
      if (t.stage() == Stage::Shear && t.progress().axial_strain > 0.015) stop = true;
    };
    RunLoopOptions opt;
    opt.checkpoint = CheckpointPolicy{};  // every 60 s: none in this run but on stop
    opt.stop = &stop;
    const RunResult r = run_test(test, &dir, opt, hooks);
    EXPECT_FALSE(r.completed);
    EXPECT_TRUE(r.stopped);
    EXPECT_FALSE(r.simulation_failed);
    EXPECT_FALSE(r.error.empty());
    EXPECT_EQ(r.checkpoints, 1);
  }
  std::set<std::string> stopped = kFolder;
  stopped.insert("checkpoint.h5");
  EXPECT_EQ(files_in(d), stopped);  // finished with what it recorded
  EXPECT_EQ(xdmf_grids(d), 2u);     // 0 and 1 %
  const RunResult r = resume(d, cfg);
  EXPECT_TRUE(r.completed) << r.error;
  EXPECT_EQ(r.state_hash, reference().hash);
  EXPECT_EQ(files_in(d), stopped);  // results_before_resume.h5 removed once copied
  expect_same_folder_as_reference(d);
}

TEST(RunDirectory, RecordedRunWithItsStateIsAFolderThatResumesBitwise) {
  // What the studio records of a live run, up to 1.5 % of the shear.
  const TriaxConfig cfg = tiny();
  TriaxialTest test(cfg);
  std::vector<CurvePoint> curve;
  std::vector<std::shared_ptr<const Snapshot>> snapshots;
  std::optional<Fabric> isotropic;
  TestEvents ev;
  ev.on_record = [&](const CurvePoint& p) { curve.push_back(p); };
  ev.on_snapshot_due = [&] {
    snapshots.push_back(std::make_shared<const Snapshot>(test.snapshot()));
  };
  ev.on_stage = [&](Stage from, Stage) {
    if (from == Stage::Isotropic) isotropic = test.fabric();
  };
  test.set_events(ev);
  while (!(test.stage() == Stage::Shear && test.progress().axial_strain > 0.015))
    ASSERT_TRUE(test.advance(200));
  test.set_events({});
  const TestSummary summary = test.summary();
  const std::string d = fresh_dir("recorded");
  write_run_directory(d,
                      {.config = cfg,
                       .curve = curve,
                       .snapshots = snapshots,
                       .fabric_isotropic = isotropic ? &*isotropic : nullptr,
                       .summary = summary},
                      [&](StateWriter& w) { test.save_state(w); });
  std::set<std::string> saved = kFolder;
  saved.insert("checkpoint.h5");
  EXPECT_EQ(files_in(d), saved);
  EXPECT_EQ(xdmf_grids(d), snapshots.size());
  EXPECT_EQ(read(fs::path(d) / "curve.csv").empty(), false);
  const RunResult r = resume(d, cfg);
  EXPECT_TRUE(r.completed) << r.error;
  EXPECT_EQ(r.state_hash, reference().hash);
  expect_same_folder_as_reference(d);
}
