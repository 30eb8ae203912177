// The calibration's search strategies (app/studies/calibration/search/) on a closed-form
// problem: the analytic E and nu of analytic_evaluator.hpp, the free kn and alpha in log
// unit coordinates as ParameterSpace maps them, scored by the real Objective. No engine,
// no files. Each strategy reaches the optimum of the level it searches; the mapping reaches
// the full level's from the biased screen level; and every strategy keeps the contract
// (points in [0, 1], never worse than its start, the same points on the same problem).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "analytic_evaluator.hpp"
#include "app/studies/calibration/search/gauss_newton.hpp"
#include "app/studies/calibration/search/refine.hpp"
#include "app/studies/calibration/search/space_mapping.hpp"

using namespace triax;
using namespace triax::studies;
using namespace triax::studies::calibration;
using namespace triax::studies::testing;

namespace {

// kn in [1e8, 4e10] and alpha in [0.005, 1], both on a log scale.
double kn_of(double u) {
  return 1e8 * std::pow(400.0, u);
}
double alpha_of(double u) {
  return 0.005 * std::pow(200.0, u);
}

class ClosedForm final : public SearchProblem {
 public:
  ClosedForm() : obj_(analytic_target({100e3, 200e3, 300e3}), nullptr, 0.01, 0.01) {}

  std::vector<Candidate> evaluate(const std::string& phase, const Level& L,
                                  const std::vector<std::vector<double>>& us) override {
    std::vector<Candidate> out;
    for (const std::vector<double>& u0 : us) {
      Candidate c;
      c.id = next_++;
      c.phase = phase;
      c.level = L.name;
      c.elastic = L.elastic;
      c.full = L.full;
      c.u = u0;
      for (double& v : c.u) v = std::clamp(v, 0.0, 1.0);
      c.x = {kn_of(c.u[0]), alpha_of(c.u[1])};
      points.push_back(u0);
      std::vector<TestRecord> tests(obj_.target().rows.size());
      std::vector<const TestRecord*> per_row;
      for (size_t r = 0; r < tests.size(); ++r) {
        const double s3 = obj_.target().rows[r].sigma3;
        tests[r].result.ok = true;
        tests[r].result.summary.macro.young_modulus = model_e(c.x[0], c.x[1], s3, !L.full);
        tests[r].result.summary.macro.poisson_ratio = model_nu(c.x[1], s3, !L.full);
        per_row.push_back(&tests[r]);
      }
      obj_.score(c, per_row);
      (L.full ? full_evaluations : screen_evaluations) += 1;
      out.push_back(c);
    }
    return out;
  }
  bool out_of_time() const override { return false; }
  size_t dimensions() const override { return 2; }
  const Objective& objective() const override { return obj_; }
  const Log& log() const override { return log_; }
  void enter_phase(const std::string&, const std::string&) override {}

  std::vector<std::vector<double>> points;  // every point asked, in order (before clamping)
  int full_evaluations = 0, screen_evaluations = 0;

 private:
  Objective obj_;
  Log log_{true, nullptr};
  int64_t next_ = 0;
};

const Level kScreen{"screen_elastic", true, false, "screen.txt", "screen", {}};
const Level kFull{"full_elastic", true, true, "full.txt", "full", {}};
const std::vector<Measure> kElastic{Measure::E, Measure::Nu};

Candidate start_at(double u0, double u1) {
  Candidate c;
  c.u = {u0, u1};
  return c;
}

Candidate run_gauss_newton(SearchProblem& p, const Level& L, Candidate start, int iterations) {
  GaussNewtonStep step;
  step.phase = "joint";
  step.level = &L;
  step.params = {0, 1};
  step.measures = kElastic;
  step.max_iterations = iterations;
  return gauss_newton(p, step, std::move(start));
}

void expect_true_point(const Candidate& c, double tol) {
  ASSERT_TRUE(c.ok);
  EXPECT_NEAR(c.x[0] / kTrueKn, 1.0, tol) << "kn " << c.x[0];
  EXPECT_NEAR(c.x[1] / kTrueAlpha, 1.0, tol) << "alpha " << c.x[1];
}

}  // namespace

TEST(CalibrationSearch, GaussNewtonReachesTheLevelOptimum) {
  ClosedForm p;
  const Candidate c = run_gauss_newton(p, kFull, start_at(0.25, 0.3), 8);
  expect_true_point(c, 0.01);
  EXPECT_LT(c.objective, 1e-3);
  // A forward-difference Jacobian (start + 2 perturbations), then a candidate per step.
  EXPECT_LE(p.full_evaluations, 3 + 8);
}

TEST(CalibrationSearch, GaussNewtonOnTheScreenFindsTheScreenOptimum) {
  // The biased level's own optimum is not the true point: E 45 % high needs kn lower.
  ClosedForm p;
  const Candidate c = run_gauss_newton(p, kScreen, start_at(0.25, 0.3), 8);
  ASSERT_TRUE(c.ok);
  EXPECT_LT(c.objective, 1e-3);
  EXPECT_LT(c.x[0], 0.9 * kTrueKn);
}

TEST(CalibrationSearch, RefinementReachesTheLevelOptimum) {
  ClosedForm p;
  const Candidate start = p.evaluate("full", kFull, {{0.45, 0.5}}).front();
  ASSERT_GT(start.objective, 0.1);
  const Candidate c = refine(p, kFull, start, 80);
  expect_true_point(c, 0.03);
  EXPECT_LT(c.objective, 0.01 * start.objective);
  EXPECT_LE(p.full_evaluations, 1 + 80);
  // No evaluations allowed: the start comes back, nothing is run.
  ClosedForm q;
  const Candidate s = q.evaluate("full", kFull, {{0.45, 0.5}}).front();
  EXPECT_EQ(refine(q, kFull, s, 0).id, s.id);
  EXPECT_EQ(q.full_evaluations, 1);
}

TEST(CalibrationSearch, SpaceMappingReachesTheFullOptimumFromTheScreen) {
  ClosedForm p;
  Eigen::MatrixXd jac;
  GaussNewtonStep step;
  step.phase = "joint";
  step.level = &kScreen;
  step.params = {0, 1};
  step.measures = kElastic;
  step.max_iterations = 8;
  step.jacobian = &jac;
  const Candidate screen_opt = gauss_newton(p, step, start_at(0.25, 0.3));
  ASSERT_TRUE(screen_opt.ok);
  const int screen_before = p.screen_evaluations;
  SpaceMapping m;
  m.screen = &kScreen;
  m.full = &kFull;
  m.params = {0, 1};
  m.measures = kElastic;
  m.jacobian = &jac;
  const Candidate c = space_mapping(p, m, screen_opt);
  expect_true_point(c, 0.01);
  EXPECT_EQ(c.level, "full_elastic");
  EXPECT_LE(c.max_term, 1.0);
  // The mapping moves on the screen level; the full level only measures where it went.
  EXPECT_GT(p.screen_evaluations, screen_before);
  EXPECT_LE(p.full_evaluations, m.max_rounds);
}

// The contract every strategy keeps, checked over all of them.
TEST(CalibrationSearch, EveryStrategyKeepsTheContract) {
  using Strategy = std::function<Candidate(ClosedForm&, const Candidate&)>;
  const std::vector<std::pair<std::string, Strategy>> strategies{
      {"gauss_newton",
       [](ClosedForm& p, const Candidate& s) { return run_gauss_newton(p, kFull, s, 6); }},
      {"refine", [](ClosedForm& p, const Candidate& s) { return refine(p, kFull, s, 40); }},
      {"space_mapping", [](ClosedForm& p, const Candidate& s) {
         SpaceMapping m;
         m.screen = &kScreen;
         m.full = &kFull;
         m.params = {0, 1};
         m.measures = kElastic;
         const Candidate at_screen = p.evaluate("joint", kScreen, {s.u}).front();
         return space_mapping(p, m, at_screen);
       }}};
  for (const auto& [name, run] : strategies) {
    SCOPED_TRACE(name);
    std::vector<std::vector<double>> first_points;
    for (int pass = 0; pass < 2; ++pass) {
      ClosedForm p;
      const Candidate start = p.evaluate("full", kFull, {{0.9, 0.05}}).front();
      const Candidate c = run(p, start);
      ASSERT_TRUE(c.ok);
      EXPECT_LE(c.objective, start.objective);
      EXPECT_LT(c.objective, 0.5 * start.objective) << "no progress";
      for (const auto& u : p.points)
        for (double v : u) {
          EXPECT_GE(v, 0.0);
          EXPECT_LE(v, 1.0);
        }
      // The same problem gives the same points, in the same order.
      if (pass == 0)
        first_points = p.points;
      else
        EXPECT_EQ(p.points, first_points);
    }
  }
}
