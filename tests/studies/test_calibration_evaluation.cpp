// The calibration's evaluation and journal (app/studies/calibration/evaluation.hpp,
// journal.hpp) over the analytic evaluator on a fixed packing (no engine run): a batch runs
// each distinct test once; a second session on the same journal replays every test with
// zero new evaluations and gives the same candidates; the journal's lines keep their format
// and a committed journal of the first format still loads.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analytic_evaluator.hpp"
#include "app/studies/calibration/evaluation.hpp"

using namespace triax;
using namespace triax::studies;
using namespace triax::studies::calibration;
using namespace triax::studies::testing;
namespace fs = std::filesystem;

namespace {

// One calibration session's evaluation: its journal, levels and objective.
struct Session {
  Session(const fs::path& dir, AnalyticEvaluator& ev)
      : base(packing_config()),
        space(base, {"kn", "alpha"}, {}),
        objective(analytic_target(), nullptr, 0.01, base.test.axial_strain_max),
        journal((dir / "journal.jsonl").string(), "test arguments"),
        levels(base, settings(), dir, journal.resumed(), log),
        evaluation(space, objective, levels, ev, journal, opt, log) {
    levels.prepare();
  }
  static LevelSettings settings() {
    LevelSettings s;
    s.need_strength = false;
    return s;
  }
  TriaxConfig base;
  ParameterSpace space;
  Objective objective;
  CalibrationOptions opt;
  Log log{true, nullptr};
  Journal journal;
  Levels levels;
  Evaluation evaluation;
};

const std::vector<std::vector<double>> kPoints{{0.2, 0.3}, {0.6, 0.5}, {0.2, 0.3}, {0.7, 0.9}};

}  // namespace

TEST(CalibrationEvaluation, ABatchRunsEachDistinctTestOnce) {
  const fs::path dir = scratch_dir("batch");
  AnalyticEvaluator ev;
  Session s(dir, ev);
  int batches = 0;
  s.evaluation.after_batch = [&] { ++batches; };
  const Level& L = s.levels.full();
  EXPECT_EQ(L.name, "full_elastic");  // only E and nu targeted
  const std::vector<Candidate> cs = s.evaluation.evaluate("joint", L, kPoints);
  ASSERT_EQ(cs.size(), 4u);
  EXPECT_EQ(batches, 1);
  // Four candidates at two pressures, one point asked twice: six DEM tests.
  EXPECT_EQ(ev.tests(), 6);
  EXPECT_EQ(s.evaluation.runs(), 6);
  EXPECT_EQ(s.evaluation.tests().size(), 6u);
  for (const Candidate& c : cs) {
    EXPECT_TRUE(c.ok);
    EXPECT_TRUE(c.elastic);
    EXPECT_TRUE(c.full);
  }
  EXPECT_EQ(cs[0].objective, cs[2].objective);
  EXPECT_NE(cs[0].id, cs[2].id);
  // The elastic levels shear to the elastic strain only, on the packing.
  for (const EvalJob& j : ev.seen) {
    EXPECT_NEAR(j.config.test.axial_strain_max, 0.01, 1e-12);
    EXPECT_EQ(j.config.sample.packing_file, s.base.sample.packing_file);
    EXPECT_EQ(j.config.test.snapshot_interval, 0);
  }
  // The same points in a later batch: reused from this session's journal, not run.
  const std::vector<Candidate> again = s.evaluation.evaluate("refine", L, {kPoints[1]});
  EXPECT_EQ(ev.tests(), 6);
  EXPECT_EQ(s.evaluation.reused(), 2);
  EXPECT_EQ(again[0].objective, cs[1].objective);
  EXPECT_EQ(s.evaluation.tests().back().source, "reused");
  // The best: the lowest objective of the decisive kind.
  double best = cs[0].objective;
  for (const Candidate& c : cs) best = std::min(best, c.objective);
  EXPECT_EQ(s.evaluation.best().objective, best);
  fs::remove_all(dir);
}

TEST(CalibrationEvaluation, JournalReplayGivesTheSameResultsWithNoNewTests) {
  const fs::path dir = scratch_dir("replay");
  std::vector<Candidate> first;
  {
    AnalyticEvaluator ev;
    Session s(dir, ev);
    first = s.evaluation.evaluate("joint", s.levels.full(), kPoints);
    EXPECT_FALSE(s.journal.resumed());
    EXPECT_EQ(ev.tests(), 6);
  }
  AnalyticEvaluator ev;
  Session s(dir, ev);
  EXPECT_TRUE(s.journal.resumed());
  EXPECT_TRUE(s.journal.header_matches());
  EXPECT_EQ(s.journal.size(), 6u);
  const std::vector<Candidate> second = s.evaluation.evaluate("joint", s.levels.full(), kPoints);
  EXPECT_EQ(ev.tests(), 0) << "a journaled test ran again";
  EXPECT_EQ(s.evaluation.runs(), 0);
  EXPECT_EQ(s.evaluation.replayed(), 8);  // every candidate's two tests
  ASSERT_EQ(second.size(), first.size());
  for (size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(second[k].objective, first[k].objective);
    EXPECT_EQ(second[k].x, first[k].x);
    for (Eigen::Index t = 0; t < first[k].r.size(); ++t) EXPECT_EQ(second[k].r[t], first[k].r[t]);
  }
  for (const TestRecord& r : s.evaluation.tests()) {
    EXPECT_EQ(r.source, "journal");
    EXPECT_TRUE(r.counted);
  }
  fs::remove_all(dir);
}

TEST(CalibrationEvaluation, TheJournalKeepsItsFormat) {
  const fs::path dir = scratch_dir("format");
  {
    AnalyticEvaluator ev;
    Session s(dir, ev);
    s.evaluation.evaluate("joint", s.levels.full(), {kPoints[0]});
  }
  std::istringstream in(read_all(dir / "journal.jsonl"));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const auto header = nlohmann::json::parse(line);
  EXPECT_EQ(header["calibration_journal"], 1);
  EXPECT_EQ(header["arguments"], "test arguments");
  int entries = 0;
  while (std::getline(in, line)) {
    const auto e = nlohmann::json::parse(line);
    for (const char* k : {"key", "level", "sigma3_pa", "ok", "error", "young_modulus_pa",
                          "poisson_ratio", "peak_friction_deg", "dilatancy_deg", "particles",
                          "steps", "status", "wall_seconds", "elapsed_s"})
      EXPECT_TRUE(e.contains(k)) << k;
    EXPECT_EQ(e["level"], "full_elastic");
    EXPECT_EQ(e["key"].get<std::string>().size(), 16u);  // FNV-1a 64, hex
    ++entries;
  }
  EXPECT_EQ(entries, 2);
  fs::remove_all(dir);
}

// A journal written by the first calibration format (committed: data/journal_v1.jsonl, with
// a torn last line as a kill leaves it): it still loads, entry for entry, and appends.
TEST(CalibrationEvaluation, ACommittedJournalStillLoads) {
  const fs::path dir = scratch_dir("old_journal");
  const fs::path path = dir / "journal.jsonl";
  fs::copy_file(fs::path(TRIAX_SOURCE_DIR) / "tests/studies/data/journal_v1.jsonl", path);
  const std::string header =
      "[material]\nkn_pa = 960000000.0\ntarget=labenne.csv\nfree=kn,alpha,\nbounds=\n"
      "screen_count=-1\nelastic_strain=0.01";
  {
    Journal j(path.string(), header);
    EXPECT_TRUE(j.resumed());
    EXPECT_TRUE(j.header_matches());
    EXPECT_EQ(j.size(), 3u);  // the torn line is not an entry
    EXPECT_DOUBLE_EQ(j.last_elapsed(), 51.5);
    const JournalEntry* e = j.find("5b1e0a3c9d2f4e61");
    ASSERT_TRUE(e);
    EXPECT_TRUE(e->previous);
    EXPECT_EQ(e->level, "screen_elastic");
    EXPECT_DOUBLE_EQ(e->sigma3, 100e3);
    EXPECT_TRUE(e->result.ok);
    EXPECT_DOUBLE_EQ(e->result.summary.macro.young_modulus, 96.4e6);
    EXPECT_DOUBLE_EQ(e->result.summary.macro.poisson_ratio, 0.291);
    EXPECT_TRUE(std::isnan(e->result.summary.macro.peak_friction_deg));
    EXPECT_EQ(e->result.summary.particles, 2129);
    const JournalEntry* f = j.find("0f3a77c2e8b19d05");
    ASSERT_TRUE(f);
    ASSERT_EQ(f->result.curve.size(), 3u);
    EXPECT_DOUBLE_EQ(f->result.curve[1].q, 180e3);
    EXPECT_TRUE(std::isnan(f->result.curve[2].epsv));
    EXPECT_DOUBLE_EQ(f->result.summary.macro.dilatancy_deg, 14.2);
    const JournalEntry* g = j.find("c4d2e6f8a0b1c3d5");
    ASSERT_TRUE(g);
    EXPECT_FALSE(g->result.ok);
    EXPECT_EQ(g->result.error, "the sample could not be confined");
    EXPECT_FALSE(j.find("7777777777777777"));
    JournalEntry n;
    n.key = "0123456789abcdef";
    n.level = "full";
    n.sigma3 = 200e3;
    n.result.ok = true;
    n.elapsed = 60;
    j.append(n);
  }
  Journal again(path.string(), header);
  EXPECT_EQ(again.size(), 4u);  // the appended entry on a line of its own, after the torn one
  EXPECT_TRUE(again.find("0123456789abcdef"));
  EXPECT_DOUBLE_EQ(again.last_elapsed(), 60);
  EXPECT_FALSE(Journal((dir / "other.jsonl").string(), header).resumed());
  fs::remove_all(dir);
}

// A calibration folder copied elsewhere replays its journal: the samples inside the folder
// enter the test keys by their path relative to it. A journal written with the older keys
// (the packing path as given) still replays in place.
TEST(CalibrationEvaluation, ACopiedFolderReplaysItsJournal) {
  const fs::path a = scratch_dir("copied_a"), b = scratch_dir("copied_b");
  TriaxConfig in_a = packing_config(), outside = in_a;
  in_a.sample.packing_file = (a / "samples" / "screen.txt").string();
  TriaxConfig in_b = in_a, other = in_a;
  in_b.sample.packing_file = (b / "samples" / "screen.txt").string();
  other.sample.packing_file = (b / "samples" / "full.txt").string();
  const fs::path old_a = a / "old";
  fs::create_directories(old_a);
  TriaxConfig old_cfg = in_a;
  old_cfg.sample.packing_file = (old_a / "samples" / "screen.txt").string();
  {
    Journal ja((a / "journal.jsonl").string(), "h");
    JournalEntry e;
    e.key = ja.key("screen", in_a);
    e.level = "screen";
    e.sigma3 = 100e3;
    e.result.ok = true;
    ja.append(e);
    EXPECT_NE(ja.key("screen", in_a), ja.key("full", in_a));
    EXPECT_EQ(ja.key("screen", outside), job_key("screen", outside, {}));  // kept as given
    TriaxConfig spelled = in_a;
    spelled.sample.packing_file = (a / "samples" / "." / "screen.txt").string();
    EXPECT_EQ(ja.key("screen", spelled), e.key);
    // The older key: the path as the process gave it.
    Journal jo((old_a / "journal.jsonl").string(), "h");
    JournalEntry o = e;
    o.key = job_key("screen", old_cfg, {});
    jo.append(o);
    EXPECT_NE(o.key, jo.key("screen", old_cfg));
  }
  fs::copy_file(a / "journal.jsonl", b / "journal.jsonl");
  Journal jb((b / "journal.jsonl").string(), "h");
  ASSERT_TRUE(jb.find(jb.key("screen", in_b), "screen", in_b));
  EXPECT_TRUE(jb.find(jb.key("screen", in_b), "screen", in_b)->previous);
  EXPECT_FALSE(jb.find(jb.key("screen", other), "screen", other));
  EXPECT_FALSE(jb.find(jb.key("full", in_b), "full", in_b));
  Journal jo((old_a / "journal.jsonl").string(), "h");
  EXPECT_TRUE(jo.find(jo.key("screen", old_cfg), "screen", old_cfg));
  fs::remove_all(a);
  fs::remove_all(b);
}

// A level per point (the fast strategy's blended level, its anchor): one batch for both
// levels, each point's tests on its own level's sample.
TEST(CalibrationEvaluation, ALevelPerPointIsOneBatch) {
  const fs::path dir = scratch_dir("levels");
  AnalyticEvaluator ev;
  Session s(dir, ev);
  int batches = 0;
  s.evaluation.after_batch = [&] { ++batches; };
  Level screen = s.levels.full();
  screen.name = "screen_elastic";
  screen.full = false;
  screen.packing = (dir / "screen.txt").string();  // the analytic evaluator's biased sample
  const std::vector<Candidate> cs =
      s.evaluation.evaluate_levels("anchor", {&s.levels.full(), &screen}, {kPoints[0], kPoints[0]});
  EXPECT_EQ(batches, 1);
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_EQ(ev.full_tests, 2);
  EXPECT_EQ(ev.screen_tests, 2);
  EXPECT_EQ(cs[0].level, "full_elastic");
  EXPECT_EQ(cs[1].level, "screen_elastic");
  EXPECT_TRUE(cs[0].full);
  EXPECT_FALSE(cs[1].full);
  // E is the screen's 45 % higher: ln(1.45) / 0.1 more on each E term.
  EXPECT_NEAR(cs[1].r[0] - cs[0].r[0], std::log(1.45) / 0.1, 1e-9);
  fs::remove_all(dir);
}
