// The reach (app/studies/calibration/reach/) over the analytic evaluator on a fixed packing
// (no engine run): the verdict rules on clouds of points made by hand; then the phase itself:
// a table the analytic model makes at a known set is reachable, a nu below what the alpha
// bounds allow is outside (and its weight lowered so its nearest value sits at one
// tolerance), E at two pressures in a ratio the model cannot make with kn alone is
// conflicting, naming the other; a second session replays the design from the journal and
// a calibration reads a matching reach.json instead of running the design.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analytic_evaluator.hpp"
#include "app/studies/calibration/evaluation.hpp"
#include "app/studies/calibration/reach/before_search.hpp"
#include "app/studies/calibration/reach/reach.hpp"
#include "app/studies/calibration/reach/reach_files.hpp"
#include "app/studies/calibration/reach/response_surface.hpp"
#include "app/studies/calibration/reach/reweight.hpp"

using namespace triax;
using namespace triax::studies;
using namespace triax::studies::calibration;
using namespace triax::studies::testing;
namespace fs = std::filesystem;

namespace {

TargetTable table_of(const std::string& csv) {
  return parse_target_table(csv, "reach_test.csv");
}

// One reach session: journal, levels, objective, evaluation over the analytic model.
struct Session {
  Session(const fs::path& dir, AnalyticEvaluator& ev, const TargetTable& t,
          std::vector<std::string> free, std::vector<std::string> bounds = {})
      : base(packing_config()),
        space(base, free, bounds),
        objective(t, nullptr, 0.01, base.test.axial_strain_max),
        journal((dir / "journal.jsonl").string(), "reach test"),
        levels(base, settings(), dir, journal.resumed(), log),
        evaluation(space, objective, levels, ev, journal, opt, log) {
    levels.prepare();
  }
  static LevelSettings settings() {
    LevelSettings s;
    s.need_strength = false;
    return s;
  }
  ReachResult reach() {
    return run_reach_phase(evaluation, levels, space, objective, ReachSettings{}, 0.01, log);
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

const TargetReach& find(const ReachResult& r, const std::string& label) {
  for (const TargetReach& t : r.targets)
    if (t.target.label() == label) return t;
  throw std::runtime_error("no target " + label);
}

}  // namespace

TEST(ReachVerdict, RulesOnPointsMadeByHand) {
  // Three targets: A and B are met together by point 0, C only by point 2 which meets
  // neither A nor B; D by no point.
  std::vector<ReachTarget> t{{0, Measure::Phi, 100e3, 30.0, 1},
                             {0, Measure::Psi, 100e3, 10.0, 1},
                             {1, Measure::Phi, 200e3, 40.0, 1},
                             {1, Measure::Psi, 200e3, 50.0, 1}};
  std::vector<ReachPoint> p(3);
  p[0].value = {30.5, 9.5, 35.0, 12.0};
  p[1].value = {33.0, 9.8, 38.0, 12.0};
  p[2].value = {35.0, 15.0, 40.2, 13.0};
  const ReachAnalysis a = analyse_reach(t, p, Tolerances{});
  EXPECT_EQ(a.verdict[0], Verdict::Conflicting);
  EXPECT_EQ(a.verdict[1], Verdict::Conflicting);
  EXPECT_EQ(a.verdict[2], Verdict::Conflicting);
  EXPECT_EQ(a.verdict[3], Verdict::Outside);
  EXPECT_EQ(a.conflicts[0], std::vector<int>{2});       // A with C, not with B (point 0)
  EXPECT_EQ(a.conflicts[2], (std::vector<int>{0, 1}));  // C with both
  EXPECT_EQ(a.nearest[3], 2);                           // psi 13 nearest to 50
  // Drop C: A and B hold together.
  for (ReachPoint& q : p) q.value[2] = NAN;
  const ReachAnalysis b = analyse_reach(t, p, Tolerances{});
  EXPECT_EQ(b.verdict[0], Verdict::Reachable);
  EXPECT_EQ(b.verdict[1], Verdict::Reachable);
  EXPECT_EQ(b.verdict[2], Verdict::Outside);
  EXPECT_EQ(b.compromise, 0);
}

TEST(ReachVerdict, AHigherOrderConflictNamesWhatTheBestPointLeavesUnmet) {
  // Every pair is met somewhere, never all three.
  std::vector<ReachTarget> t{{0, Measure::Phi, 100e3, 0.0, 1},
                             {1, Measure::Phi, 200e3, 0.0, 1},
                             {2, Measure::Phi, 300e3, 0.0, 1}};
  std::vector<ReachPoint> p(3);
  p[0].value = {0, 0, 5};
  p[1].value = {0, 5, 0};
  p[2].value = {5, 0, 0};
  const ReachAnalysis a = analyse_reach(t, p, Tolerances{});
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a.verdict[k], Verdict::Conflicting);
    EXPECT_EQ(a.conflicts[k].size(), 1u);
  }
}

TEST(ReachSurface, QuadraticRecoveredWithItsLeaveOneOutError) {
  std::vector<std::vector<double>> u = halton_points(30, 2);
  std::vector<double> y;
  for (const auto& p : u) y.push_back(1 + 2 * p[0] - p[1] + 3 * p[0] * p[1] + p[1] * p[1]);
  const ResponseSurface s = ResponseSurface::fit(u, y);
  EXPECT_EQ(s.kind(), ResponseSurface::Kind::Quadratic);
  EXPECT_LT(s.loo_rms(), 1e-6);
  EXPECT_NEAR(s.predict({0.3, 0.7}), 1 + 0.6 - 0.7 + 3 * 0.21 + 0.49, 1e-6);
  // A noisy, non-polynomial response: the leave-one-out error says so.
  for (size_t i = 0; i < y.size(); ++i) y[i] = std::sin(40 * u[i][0]);
  EXPECT_GT(ResponseSurface::fit(u, y).loo_rms(), 0.3);
  // Too few points: no surface.
  EXPECT_FALSE(ResponseSurface::fit({{0.1, 0.2}, {0.5, 0.5}}, {1, 2}).usable());
}

TEST(Reach, ATableMadeByAKnownSetIsReachable) {
  const fs::path dir = scratch_dir("reach_known");
  AnalyticEvaluator ev;
  Session s(dir, ev, analytic_target({100e3, 300e3}), {"kn", "alpha"},
            {"kn=1e8:2e10", "alpha=0.005:1"});
  const ReachResult r = s.reach();
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.design_size, reach_design_size(2));
  EXPECT_EQ(ev.tests(), r.design_size * 2);
  ASSERT_EQ(r.targets.size(), 4u);
  for (const TargetReach& t : r.targets) {
    EXPECT_EQ(t.verdict, Verdict::Reachable) << t.target.label() << " " << t.basis;
    EXPECT_TRUE(t.conflicts.empty());
    EXPECT_LE(t.dem_min, t.target.value * 1.1) << t.target.label();
    EXPECT_GE(t.dem_max, t.target.value * 0.9) << t.target.label();
  }
  // Smooth closed forms: the surfaces are trusted, and their nearest point is at the target.
  for (const TargetReach& t : r.targets) {
    EXPECT_TRUE(t.surrogate_trusted) << t.target.label() << " loo " << t.surrogate_loo;
    EXPECT_LT(t.nearest_sur_distance, 0.2) << t.target.label();
  }
  EXPECT_TRUE(weight_changes(r).empty());
  fs::remove_all(dir);
}

TEST(Reach, ANuBelowWhatTheAlphaBoundsAllowIsOutsideAndItsWeightLowered) {
  const fs::path dir = scratch_dir("reach_outside");
  AnalyticEvaluator ev;
  // alpha <= 0.5 keeps nu(100 kPa) >= 0.31 - 0.06 ln(12.5) = 0.158; the table asks 0.10.
  const double e100 = model_e(kTrueKn, kTrueAlpha, 100e3, false);
  std::ostringstream csv;
  csv << "sigma3_kPa,young_modulus_MPa,poisson_ratio\n100," << e100 / 1e6 << ",0.10\n";
  Session s(dir, ev, table_of(csv.str()), {"kn", "alpha"}, {"kn=1e8:2e10", "alpha=0.02:0.5"});
  const ReachResult r = s.reach();
  const TargetReach& nu = find(r, "nu at 100 kPa");
  EXPECT_EQ(nu.verdict, Verdict::Outside) << nu.basis;
  const double nu_min = model_nu(0.5, 100e3, false);
  EXPECT_GE(nu.dem_min, nu_min - 1e-9);
  EXPECT_LT(nu.dem_min, nu_min + 0.03);  // the design reaches near the bound
  // Its nearest value: the surrogate's (trusted: a closed form), at the alpha bound.
  EXPECT_TRUE(nu.surrogate_trusted);
  EXPECT_NEAR(nu.nearest_sur, nu_min, 0.005);
  EXPECT_EQ(find(r, "E at 100 kPa").verdict, Verdict::Reachable);
  // Lowered: weight 1/d^2, d the nearest value's distance in tolerances.
  const std::vector<WeightChange> w = weight_changes(r);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(r.targets[size_t(w[0].target)].target.label(), "nu at 100 kPa");
  const double d = (nu.nearest_sur / 0.10 - 1) / 0.10;
  EXPECT_NEAR(w[0].distance, d, 1e-9);
  EXPECT_NEAR(w[0].after, 1 / (d * d), 1e-12);
  const TargetTable lowered = with_weights(s.objective.target(), r, w);
  EXPECT_NEAR(lowered.rows[0].w(Measure::Nu), 1 / (d * d), 1e-12);
  EXPECT_EQ(lowered.rows[0].w(Measure::E), 1);
  // The files: the verdict, the nearest value, one csv row per test.
  write_reach_files(dir, r);
  const auto j = nlohmann::json::parse(read_all(dir / "reach.json"));
  EXPECT_EQ(j["targets"][1]["verdict"], "outside");
  EXPECT_EQ(j["design"]["size"], r.design_size);
  std::istringstream rows(read_all(dir / "reach.csv"));
  std::string line;
  int n = 0;
  while (std::getline(rows, line)) ++n;
  EXPECT_EQ(n, 1 + r.design_size);
  fs::remove_all(dir);
}

TEST(Reach, ETwoPressuresInARatioKnCannotMakeConflictAndNameEachOther) {
  const fs::path dir = scratch_dir("reach_conflict");
  AnalyticEvaluator ev;
  // E ~ kn sqrt(sigma3): E(300)/E(100) = 1.73 for every kn; the table asks 1.0.
  Session s(dir, ev, table_of("sigma3_kPa,young_modulus_MPa\n100,60\n300,60\n"), {"kn"},
            {"kn=1e8:2e10"});
  const ReachResult r = s.reach();
  const TargetReach& a = find(r, "E at 100 kPa");
  const TargetReach& b = find(r, "E at 300 kPa");
  EXPECT_EQ(a.verdict, Verdict::Conflicting);
  EXPECT_EQ(b.verdict, Verdict::Conflicting);
  ASSERT_EQ(a.conflicts.size(), 1u);
  ASSERT_EQ(b.conflicts.size(), 1u);
  EXPECT_EQ(r.targets[size_t(a.conflicts[0])].target.label(), "E at 300 kPa");
  EXPECT_EQ(r.targets[size_t(b.conflicts[0])].target.label(), "E at 100 kPa");
  // By default a conflict keeps its weights; with lower_conflicting the compromise meets
  // neither: both are lowered, by their distance there.
  EXPECT_TRUE(weight_changes(r).empty());
  const std::vector<WeightChange> w = weight_changes(r, true);
  EXPECT_EQ(w.size(), 2u);
  for (const WeightChange& c : w) EXPECT_GT(c.distance, 1);
  fs::remove_all(dir);
}

TEST(Reach, ASecondSessionReplaysTheDesignAndACalibrationReadsAMatchingReachJson) {
  const fs::path dir = scratch_dir("reach_resume");
  const TargetTable t = analytic_target({100e3, 300e3});
  ReachResult first;
  {
    AnalyticEvaluator ev;
    Session s(dir, ev, t, {"kn", "alpha"});
    first = s.reach();
    EXPECT_EQ(first.runs, first.design_size * 2);
    write_reach_files(dir, first);
  }
  AnalyticEvaluator ev;
  Session s(dir, ev, t, {"kn", "alpha"});
  const ReachResult again = s.reach();
  EXPECT_EQ(ev.tests(), 0) << "a journaled test ran again";
  EXPECT_EQ(again.replayed, first.design_size * 2);
  EXPECT_EQ(again.identity, first.identity);
  for (size_t k = 0; k < first.targets.size(); ++k)
    EXPECT_EQ(again.targets[k].verdict, first.targets[k].verdict);
  // reach_before_search reads reach.json (same identity): no new candidate.
  const size_t before = s.evaluation.candidates().size();
  const ReachBeforeSearch b =
      reach_before_search(s.evaluation, s.levels, s.space, s.objective, s.opt, dir, s.log);
  EXPECT_TRUE(b.done);
  EXPECT_TRUE(b.read);
  EXPECT_EQ(s.evaluation.candidates().size(), before);
  ASSERT_EQ(b.result.targets.size(), first.targets.size());
  for (size_t k = 0; k < first.targets.size(); ++k) {
    EXPECT_EQ(b.result.targets[k].verdict, first.targets[k].verdict);
    EXPECT_EQ(b.result.targets[k].nearest_dem, first.targets[k].nearest_dem);
  }
  // Another bound: another identity, so the file is not taken.
  Session other(dir, ev, t, {"kn", "alpha"}, {"alpha=0.01:0.5"});
  EXPECT_FALSE(read_reach_json(dir, reach_identity(other.space, other.levels.screen(),
                                                   reach_targets(t, true), ReachSettings{}, 0.01))
                   .has_value());
  fs::remove_all(dir);
}

TEST(Reach, RescoringAfterLoweredWeightsKeepsTheBestConsistent) {
  const fs::path dir = scratch_dir("reach_rescore");
  AnalyticEvaluator ev;
  Session s(dir, ev, table_of("sigma3_kPa,young_modulus_MPa,poisson_ratio\n100,80,0.02\n"),
            {"kn", "alpha"}, {"alpha=0.02:0.5"});
  const ReachResult r = s.reach();
  const std::vector<WeightChange> w = weight_changes(r);
  ASSERT_FALSE(w.empty());
  const double before = s.evaluation.best().objective;
  s.objective = Objective(with_weights(s.objective.target(), r, w), nullptr, 0.01,
                          s.base.test.axial_strain_max);
  s.evaluation.rescore();
  // Lower weights on the unreachable term: a lower best, and the best is the minimum of the
  // rescored candidates.
  EXPECT_LT(s.evaluation.best().objective, before);
  double m = kInf;
  for (const Candidate& c : s.evaluation.candidates()) m = std::min(m, c.objective);
  EXPECT_EQ(s.evaluation.best().objective, m);
  fs::remove_all(dir);
}
