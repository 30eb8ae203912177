// The calibration's search strategies (app/studies/calibration/search/) on a closed-form
// problem: the analytic E and nu of analytic_evaluator.hpp, the free kn and alpha in log
// unit coordinates as ParameterSpace maps them, scored by the real Objective. No engine,
// no files. Each strategy reaches the optimum of the level it searches; the mapping reaches
// the full level's from the biased screen level; and every strategy keeps the contract
// (points in [0, 1], never worse than its start, the same points on the same problem).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "analytic_evaluator.hpp"
#include "app/studies/calibration/search/blended_level.hpp"
#include "app/studies/calibration/search/fast.hpp"
#include "app/studies/calibration/search/gauss_newton.hpp"
#include "app/studies/calibration/search/refine.hpp"
#include "app/studies/calibration/search/space_mapping.hpp"
#include "app/studies/calibration/search/surrogate.hpp"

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

// E and nu of a point on the full level or the screen one: its physical values (what
// Candidate::x holds) and, from them, E (Pa) and nu at one target row.
struct ElasticModel {
  size_t dims = 2;
  std::function<std::vector<double>(const std::vector<double>& u)> x;
  std::function<std::array<double, 2>(const std::vector<double>& x, const TargetRow& row,
                                      bool full)>
      e_nu;
};

// analytic_evaluator.hpp's model of kn and alpha (the screen biased).
ElasticModel kn_alpha_model() {
  return {2,
          [](const std::vector<double>& u) {
            return std::vector{kn_of(u[0]), alpha_of(u[1])};
          },
          [](const std::vector<double>& x, const TargetRow& row, bool full) {
            return std::array{model_e(x[0], x[1], row.sigma3, !full),
                              model_nu(x[1], row.sigma3, !full)};
          }};
}

class ClosedForm final : public SearchProblem {
 public:
  explicit ClosedForm(ElasticModel model = kn_alpha_model())
      : model_(std::move(model)),
        obj_(analytic_target({100e3, 200e3, 300e3}), nullptr, 0.01, 0.01) {}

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
      c.x = model_.x(c.u);
      points.push_back(u0);
      std::vector<TestRecord> tests(obj_.target().rows.size());
      std::vector<const TestRecord*> per_row;
      for (size_t r = 0; r < tests.size(); ++r) {
        const auto [e, nu] = model_.e_nu(c.x, obj_.target().rows[r], L.full);
        tests[r].result.ok = true;
        tests[r].result.summary.macro.young_modulus = e;
        tests[r].result.summary.macro.poisson_ratio = nu;
        per_row.push_back(&tests[r]);
      }
      obj_.score(c, per_row);
      (L.full ? full_evaluations : screen_evaluations) += 1;
      if (L.full) full_objectives.push_back(c.objective);
      out.push_back(c);
    }
    return out;
  }
  bool out_of_time() const override { return false; }
  size_t dimensions() const override { return model_.dims; }
  const Objective& objective() const override { return obj_; }
  const Log& log() const override { return log_; }
  void enter_phase(const std::string&, const std::string&) override {}

  std::vector<std::vector<double>> points;  // every point asked, in order (before clamping)
  int full_evaluations = 0, screen_evaluations = 0;
  std::vector<double> full_objectives;  // every full point's objective, in order

 private:
  ElasticModel model_;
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

// One parameter whose full level responds 2.5 times as steeply as the screen level (and
// the screen is biased by +30 % in E): a Gauss-Newton step on the shifted screen level
// overshoots the full optimum 1.5 times over, so each full point is worse than the last
// unless the mapping steps back and moves less far. The E term, ln(E / E_lab) / 0.1, is
// 50 (u - 0.5) on the full level; nu is the target's.
ElasticModel steeper_full_model() {
  return {1, [](const std::vector<double>& u) { return u; },
          [](const std::vector<double>& x, const TargetRow& row, bool full) {
            const double slope = full ? 50 : 20, bias = full ? 1.0 : 1.3;
            return std::array{row.get(Measure::E) * bias * std::exp(0.1 * slope * (x[0] - 0.5)),
                              row.get(Measure::Nu)};
          }};
}

TEST(CalibrationSearch, TheMappingStepsBackWhenTheFullPointIsWorse) {
  ClosedForm p(steeper_full_model());
  SpaceMapping m;
  m.screen = &kScreen;
  m.full = &kFull;
  m.params = {0};
  m.measures = {Measure::E};
  const Candidate start = p.evaluate("joint", kScreen, {{0.55}}).front();
  const Candidate c = space_mapping(p, m, start);
  ASSERT_TRUE(c.ok);
  ASSERT_GE(p.full_objectives.size(), 3u);
  // The first step overshoots to u = 0.425 (a full point 2.25 times worse; the damping
  // keeps it 0.1 % short). Moving on from there would overshoot again, 1.5 times over;
  // back at 0.55, half as far (0.0625): u = 0.4875, a term of -0.625, within tolerance.
  // (The objective is the mean over the E and the nu terms, the nu ones 0: half E's.)
  EXPECT_NEAR(p.full_objectives[0], 2.5 * 2.5 / 2, 1e-6);
  EXPECT_NEAR(p.full_objectives[1], 3.75 * 3.75 / 2, 0.05);
  EXPECT_NEAR(p.full_objectives[2], 0.625 * 0.625 / 2, 0.01);
  EXPECT_LE(c.max_term, 1.0) << "u " << c.u[0];
  EXPECT_NEAR(c.u[0], 0.4875, 1e-3);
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

// The surrogate trust region (search/surrogate.hpp) on the two-parameter problem: the
// design on the biased screen level, the trust region there, then on the full level with
// the screen model corrected by the full points. It recovers the known parameters, and
// never needs more full candidates than the staged strategy (Gauss-Newton on the screen,
// output space mapping), which is exact here: both residuals are linear in u.
TEST(CalibrationSearch, SurrogateRecoversTheKnownPoint) {
  SurrogateSearch s;
  s.screen = &kScreen;
  s.full = &kFull;
  s.measures = kElastic;
  s.batch = 1;
  ClosedForm p;
  const Candidate c = surrogate_search(p, s, start_at(0.25, 0.3));
  expect_true_point(c, 0.02);
  EXPECT_EQ(c.level, "full_elastic");
  EXPECT_LE(c.max_term, 1.0);
  for (const auto& u : p.points)
    for (double v : u) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
    }

  ClosedForm q;
  Eigen::MatrixXd jac;
  GaussNewtonStep step;
  step.phase = "joint";
  step.level = &kScreen;
  step.params = {0, 1};
  step.measures = kElastic;
  step.max_iterations = 8;
  step.jacobian = &jac;
  const Candidate screen_opt = gauss_newton(q, step, start_at(0.25, 0.3));
  SpaceMapping m;
  m.screen = &kScreen;
  m.full = &kFull;
  m.params = {0, 1};
  m.measures = kElastic;
  m.jacobian = &jac;
  space_mapping(q, m, screen_opt);
  EXPECT_LE(p.full_evaluations, q.full_evaluations);

  // The same problem gives the same points.
  ClosedForm again;
  surrogate_search(again, s, start_at(0.25, 0.3));
  EXPECT_EQ(again.points, p.points);
}

namespace {

// Five parameters against E, nu, phi and psi at three pressures, coupled and nonlinear as
// the DEM's are (beta raises E, mu lowers nu, eta sets how phi and psi fall with sigma3,
// psi saturates in beta), the screen level biased as the small Labenne sample is (E +45 %,
// nu +0.03, phi +2 deg, psi +4.5 deg). The targets are the full level's at kTrue.
constexpr double kTrue[5] = {2.0e9, 0.10, 25.0, 0.40, 0.8};
std::array<double, 4> strength_model(const std::vector<double>& x, double s3, bool screen) {
  const double kn = x[0], a = x[1], mu = x[2], beta = x[3], eta = x[4], s = s3 / 100e3;
  const double e = 40e6 * (kn / 1e9) * std::sqrt(s) * std::pow(a / 0.04, 0.15) * (1 + 0.4 * beta);
  const double nu = 0.30 - 0.06 * std::log(a / 0.04) + 0.01 * s - 0.002 * (mu - 20);
  const double phi =
      18 + 0.55 * mu + 8 * beta * (1 + eta) / (1 + beta * eta) - (0.6 + 0.8 * eta) * std::log(s);
  const double psi =
      0.3 * mu + 14 * std::sqrt(beta) - 2 * eta * eta - 0.4 * (1 + eta) * std::log(s);
  return {e * (screen ? 1.45 : 1.0), nu + (screen ? 0.03 : 0), phi + (screen ? 2 : 0),
          psi + (screen ? 4.5 : 0)};
}
std::vector<double> strength_x(const std::vector<double>& u) {
  return {1e8 * std::pow(400.0, u[0]), 0.005 * std::pow(200.0, u[1]), 5 + 55 * u[2], u[3],
          3 * u[4]};
}
TargetTable strength_target() {
  std::ostringstream csv;
  csv << "sigma3_kPa,young_modulus_MPa,poisson_ratio,peak_friction_angle_deg,"
         "dilatancy_angle_deg\n";
  const std::vector<double> x(std::begin(kTrue), std::end(kTrue));
  for (double s3 : {100e3, 200e3, 300e3}) {
    const auto m = strength_model(x, s3, false);
    csv << s3 / 1e3 << ',' << m[0] / 1e6 << ',' << m[1] << ',' << m[2] << ',' << m[3] << '\n';
  }
  return parse_target_table(csv.str(), "strength.csv");
}

// A DEM test's scatter between neighbouring parameter sets: a fixed pseudo-random function of
// the point (the same point gives the same value, as the DEM's common random numbers do),
// E and nu relative, phi and psi in degrees.
double scatter(const std::vector<double>& u, double s3, int measure) {
  uint64_t h = 1469598103934665603ull ^ uint64_t(measure * 7919 + int(s3 / 1e3));
  for (double v : u) {
    h ^= uint64_t(std::llround(v * 1e9));
    h *= 1099511628211ull;
  }
  h ^= h >> 29;
  return double(h % 2000001) / 1e6 - 1;  // in [-1, 1]
}

const Level kScreenS{"screen", false, false, "screen.txt", "screen", {}};
const Level kFullS{"full", false, true, "full.txt", "full", {}};
const Level kFullElasticS{"full_elastic", true, true, "full.txt", "full", {}};

class StrengthProblem final : public SearchProblem {
 public:
  // `noise`: the scatter's amplitude (1: E 2 %, nu 0.005, phi and psi 0.3 deg).
  explicit StrengthProblem(double noise = 0)
      : obj_(strength_target(), nullptr, 0.01, 0.15), noise_(noise) {}
  std::vector<Candidate> evaluate(const std::string& phase, const Level& L0,
                                  const std::vector<std::vector<double>>& us) override {
    std::vector<Candidate> out;
    for (const std::vector<double>& u0 : us) {
      Candidate c;
      c.id = next_++;
      c.phase = phase;
      c.u = u0;
      for (double& v : c.u) v = std::clamp(v, 0.0, 1.0);
      // Out of the screen's reach: at the level above, as Evaluation does.
      const Level& L = reaches(L0, c.u) ? L0 : L0.elastic ? kFullElasticS : kFullS;
      c.level = L.name;
      c.full = L.full;
      c.elastic = L.elastic;
      c.x = strength_x(c.u);
      std::vector<TestRecord> tests(obj_.target().rows.size());
      std::vector<const TestRecord*> per_row;
      for (size_t r = 0; r < tests.size(); ++r) {
        const double s3 = obj_.target().rows[r].sigma3;
        const auto m = strength_model(c.x, s3, !L.full);
        tests[r].result.ok = true;
        MacroParameters& mp = tests[r].result.summary.macro;
        mp.young_modulus = m[0] * (1 + 0.02 * noise_ * scatter(c.u, s3, 0));
        mp.poisson_ratio = m[1] + 0.005 * noise_ * scatter(c.u, s3, 1);
        mp.peak_friction_deg = m[2] + 0.3 * noise_ * scatter(c.u, s3, 2);
        mp.dilatancy_deg = m[3] + 0.3 * noise_ * scatter(c.u, s3, 3);
        per_row.push_back(&tests[r]);
      }
      obj_.score(c, per_row);
      // What the Labenne tests cost, in full tests: a full_elastic one 1/14, a screen one 1/7.
      cost += L.elastic ? (L.full ? 1.0 / 14 : 1.0 / 70) : (L.full ? 1.0 : 1.0 / 7);
      if (L.elastic) {
        ++elastic_evaluations;
      } else if (L.full) {
        ++full_evaluations;
        best_full = std::min(best_full, c.objective);
        full_trace.push_back(best_full);
        if (c.max_term <= 1 && within_at < 0) {
          within_at = screen_evaluations + full_evaluations;
          within_full_at = full_evaluations;
          within_cost = cost;
        }
      } else {
        ++screen_evaluations;
        screen_samples.push_back(c.u[4]);
      }
      out.push_back(c);
    }
    return out;
  }
  // The screen sample as a free porosity's is: it cannot be grown for u[4] below
  // screen_floor; its samples are the points it was evaluated at.
  bool reaches(const Level& L, const std::vector<double>& u) override {
    return L.full || u[4] >= screen_floor;
  }
  std::vector<double> nearest_in_reach(const Level& L, const std::vector<double>& u) override {
    if (L.full) return u;
    std::vector<double> best;
    for (double g : screen_samples)
      if (best.empty() || std::abs(g - u[4]) < std::abs(best[4] - u[4])) {
        best = u;
        best[4] = g;
      }
    return best;
  }
  // The clock is the cost (in full tests), against `budget`.
  bool out_of_time() const override { return held || cost > budget; }
  double seconds_left() const override { return budget - cost; }
  bool fits(double seconds) override {
    if (seconds <= seconds_left()) return true;
    held = true;
    return false;
  }
  size_t dimensions() const override { return 5; }
  const Objective& objective() const override { return obj_; }
  const Log& log() const override { return log_; }
  void enter_phase(const std::string&, const std::string&) override {}
  double budget = kInf;
  bool held = false;  // fits() refused
  double screen_floor = 0;
  std::vector<double> screen_samples;  // u[4] of every screen evaluation
  int full_evaluations = 0, screen_evaluations = 0, elastic_evaluations = 0;
  // Candidates (both levels, and full ones) until a full one had every term in tolerance,
  // and their cost in full candidates.
  int within_at = -1, within_full_at = -1;
  double cost = 0, within_cost = -1;
  double best_full = kInf;
  std::vector<double> full_trace;  // the best full objective after each full candidate

 private:
  Objective obj_;
  double noise_ = 0;
  Log log_{true, nullptr};
  int64_t next_ = 0;
};

const std::vector<Measure> kAll{Measure::E, Measure::Nu, Measure::Phi, Measure::Psi};

// The space mapping as run.cpp sets it up, on the five parameters.
SpaceMapping strength_mapping(Eigen::MatrixXd* jacobian) {
  SpaceMapping m;
  m.screen = &kScreenS;
  m.full = &kFullS;
  m.params = {0, 1, 2, 3, 4};
  m.measures = kAll;
  m.jacobian = jacobian;
  return m;
}

// The fast strategy as run.cpp sets it up, on the five parameters.
FastSearch strength_fast_search() {
  FastSearch s;
  s.full_elastic = &kFullElasticS;
  s.screen = &kScreenS;
  s.full = &kFullS;
  s.elastic_params = {0, 1};
  s.strength_params = {2, 3, 4};
  s.all_params = {0, 1, 2, 3, 4};
  s.elastic_measures = {Measure::E, Measure::Nu};
  s.strength_measures = {Measure::Phi, Measure::Psi};
  s.all_measures = kAll;
  return s;
}

// The staged strategy as run.cpp runs it: elastic, strength and joint Gauss-Newton on the
// screen, the space mapping, BOBYQA on the full level.
void run_staged(StrengthProblem& p, const Candidate& start) {
  Eigen::MatrixXd jac;
  Candidate cur = start;
  auto gn = [&](std::vector<int> P, std::vector<Measure> M, int it, Eigen::MatrixXd* j) {
    GaussNewtonStep st;
    st.phase = "staged";
    st.level = &kScreenS;
    st.params = std::move(P);
    st.measures = std::move(M);
    st.max_iterations = it;
    st.jacobian = j;
    const Candidate c = gauss_newton(p, st, cur);
    if (c.ok) cur = c;
  };
  gn({0, 1}, {Measure::E, Measure::Nu}, 6, nullptr);
  cur.id = -1;  // the elastic phase ran on its own level in run.cpp
  gn({2, 3, 4}, {Measure::Phi, Measure::Psi}, 4, nullptr);
  gn({0, 1, 2, 3, 4}, kAll, 3, &jac);
  const Candidate f = space_mapping(p, strength_mapping(&jac), cur);
  ASSERT_TRUE(f.ok);
  refine(p, kFullS, f, 60);
}

}  // namespace

// The staged strategy as run.cpp runs it (elastic, strength and joint Gauss-Newton on the
// screen, the space mapping, BOBYQA on the full level) against the surrogate from the same
// start, without and with a DEM-like scatter: the surrogate has a full candidate with every
// term within its tolerance after fewer candidates in all, and no more full ones.
TEST(CalibrationSearch, SurrogateMeetsTheTolerancesInFewerCandidatesThanStaged) {
  for (double noise : {0.0, 1.0}) {
    SCOPED_TRACE(noise);
    Candidate start;
    start.u = {0.3, 0.35, 0.45, 0.12, 0.33};  // quick.toml's set, roughly
    StrengthProblem staged(noise);
    run_staged(staged, start);
    StrengthProblem sur(noise);
    SurrogateSearch s;
    s.screen = &kScreenS;
    s.full = &kFullS;
    s.measures = kAll;
    const Candidate c = surrogate_search(sur, s, start);
    ASSERT_TRUE(c.ok);
    EXPECT_TRUE(c.full);
    std::printf(
        "noise %g: staged %d screen + %d full candidates, best full objective %.3g, within "
        "tolerance after %d (%d full); surrogate %d + %d, %.3g, after %d (%d full)\n",
        noise, staged.screen_evaluations, staged.full_evaluations, staged.best_full,
        staged.within_at, staged.within_full_at, sur.screen_evaluations, sur.full_evaluations,
        sur.best_full, sur.within_at, sur.within_full_at);
    // To a full candidate with every term within its tolerance (the known E, nu, phi and psi
    // met): fewer candidates in all, and no more full ones.
    ASSERT_GT(staged.within_at, 0);
    ASSERT_GT(sur.within_at, 0);
    EXPECT_LT(sur.within_at, staged.within_at);
    EXPECT_LE(sur.within_full_at, staged.within_full_at);
    // Every term within its tolerance: the known E, nu, phi and psi are met.
    EXPECT_LE(c.max_term, 1.0);
  }
}

// The blended level: E and nu are the full sample's (full_elastic), phi and psi the screen's,
// from one call that asks both levels.
TEST(CalibrationSearch, TheBlendedLevelTakesEAndNuFromTheFullSample) {
  StrengthProblem p;
  BlendedProblem b(p, kFullElasticS, kScreenS);
  const std::vector<double> u{0.4, 0.5, 0.4, 0.3, 0.4};
  const Candidate m = b.evaluate("joint", b.blend(), {u}).front();
  EXPECT_EQ(p.elastic_evaluations, 1);
  EXPECT_EQ(p.screen_evaluations, 1);
  EXPECT_EQ(p.full_evaluations, 0);
  const Candidate fe = p.evaluate("x", kFullElasticS, {u}).front();
  const Candidate sc = p.evaluate("x", kScreenS, {u}).front();
  const Objective& obj = p.objective();
  ASSERT_TRUE(m.ok);
  EXPECT_FALSE(m.full);
  EXPECT_EQ(m.level, b.blend().name);
  for (size_t k = 0; k < obj.size(); ++k) {
    const Measure t = obj.terms()[k].m;
    const bool el = t == Measure::E || t == Measure::Nu;
    EXPECT_EQ(m.r[Eigen::Index(k)], (el ? fe : sc).r[Eigen::Index(k)]) << k;
  }
  EXPECT_EQ(m.objective, obj.value(m.r, kAll, false, nullptr));
  // A level other than the blend passes through.
  EXPECT_EQ(b.evaluate("x", kFullS, {u}).front().level, "full");
}

// A blended point the screen cannot grow: refused until a Jacobian is given, then its
// strength part is the nearest screen sample's carried along the Jacobian's sample column
// (one difference step at most), E and nu its own on the full sample; a carried centre is
// carried again along a new Jacobian.
TEST(CalibrationSearch, APointBelowTheScreensReachIsCarriedAlongTheJacobian) {
  StrengthProblem p;
  p.screen_floor = 0.3;
  BlendedProblem b(p, kFullElasticS, kScreenS);
  const std::vector<double> low{0.4, 0.5, 0.4, 0.3, 0.26}, grown{0.4, 0.5, 0.4, 0.3, 0.32};
  EXPECT_FALSE(b.evaluate("x", b.blend(), {low}).front().ok);  // no Jacobian yet
  EXPECT_EQ(p.screen_evaluations + p.elastic_evaluations, 0);
  ASSERT_TRUE(b.evaluate("x", b.blend(), {grown}).front().ok);
  const Objective& obj = p.objective();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(Eigen::Index(obj.size()), 5);
  for (Eigen::Index t = 0; t < J.rows(); ++t) J(t, 4) = 1.0 + double(t);
  b.extrapolate_with(J, 0.06);
  Candidate m = b.evaluate("x", b.blend(), {low}).front();
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(m.u, low);
  EXPECT_EQ(m.level, b.blend().name);
  EXPECT_EQ(b.extrapolated(), 1);
  const Candidate fe = p.evaluate("x", kFullElasticS, {low}).front();
  const Candidate sc = p.evaluate("x", kScreenS, {grown}).front();
  for (size_t k = 0; k < obj.size(); ++k) {
    const Eigen::Index i = Eigen::Index(k);
    const double want =
        elastic_term(obj.terms()[k]) ? fe.r[i] : sc.r[i] + J(i, 4) * (low[4] - grown[4]);
    EXPECT_NEAR(m.r[i], want, 1e-12) << k;
  }
  EXPECT_EQ(m.objective, obj.value(m.r, kAll, false, nullptr));
  // Farther than one difference step from every screen sample: refused.
  const std::vector<double> far{0.4, 0.5, 0.4, 0.3, 0.2};
  EXPECT_FALSE(b.evaluate("x", b.blend(), {far}).front().ok);
  EXPECT_EQ(b.extrapolated(), 1);
  // A new Jacobian carries the centre again: as if it had been evaluated with it.
  const Eigen::MatrixXd J2 = 3 * J;
  b.extrapolate_with(J2, 0.06, &m);
  const Candidate again = b.evaluate("x", b.blend(), {low}).front();
  for (Eigen::Index i = 0; i < m.r.size(); ++i) EXPECT_NEAR(m.r[i], again.r[i], 1e-12) << i;
  EXPECT_NEAR(m.objective, again.objective, 1e-12);
}

// The fast strategy against the staged one (as run.cpp runs it, above) from the same start,
// costs in full-test units (a screen test 1/7, a full_elastic one 1/14 of a full one, as on
// Labenne). Both ways a full candidate with every term within its tolerance after at most
// three full ones (the anchor and two rounds). Here the screen's bias is constant, which
// suits the staged strategy's Broyden updates, and each fast round pays for a fresh Jacobian
// in the full point's batch: to that candidate the fast strategy costs 11 % more (5.9 against
// 5.3; with the scatter 6.9 against 6.3), held below 15 %. With the scatter the staged
// strategy then spends to its refinement's limit (35 units) where the fast one stops (8).
// On Labenne the fast strategy gives 3.21 in 13 minutes, the staged one with carried screen
// points 3.13 (docs/results/2026-12-22-calibration-carry.md).
TEST(CalibrationSearch, FastMeetsTheTolerancesAndStopsCheaperThanStaged) {
  for (double noise : {0.0, 1.0}) {
    SCOPED_TRACE(noise);
    Candidate start;
    start.u = {0.3, 0.35, 0.45, 0.12, 0.33};
    StrengthProblem staged(noise);
    run_staged(staged, start);
    StrengthProblem fast(noise);
    const FastSearch s = strength_fast_search();
    const Candidate c = fast_search(fast, s, start);
    ASSERT_TRUE(c.ok);
    EXPECT_TRUE(c.full);
    std::printf(
        "noise %g: staged within tolerance at cost %.2g (%d full), stopped at %.3g; fast within "
        "at %.2g (%d full, %d full_elastic, %d screen), stopped at %.3g; fast best %.3g\n",
        noise, staged.within_cost, staged.within_full_at, staged.cost, fast.within_cost,
        fast.within_full_at, fast.elastic_evaluations, fast.screen_evaluations, fast.cost,
        c.objective);
    ASSERT_GT(staged.within_cost, 0);
    ASSERT_GT(fast.within_cost, 0);
    EXPECT_LE(fast.within_full_at, 3);
    EXPECT_LE(fast.within_cost, 1.15 * staged.within_cost);
    if (noise > 0) {
      EXPECT_LT(fast.cost, 0.5 * staged.cost);
    }
    EXPECT_LE(c.max_term, 1.0);
  }
}

// The full optimum (eta 0.8, u 0.27) lies below the screen's reach (u 0.29, as Labenne's
// porosity lies below what the 2,129-sphere sample can be grown to): the fast strategy's
// steps carry the screen's strength terms there along the Jacobian, and its full candidates
// reach the optimum within every tolerance.
TEST(CalibrationSearch, FastReachesAnOptimumBelowTheScreensReach) {
  StrengthProblem p;
  p.screen_floor = 0.29;
  ASSERT_LT(kTrue[4] / 3, p.screen_floor);
  FastSearch s = strength_fast_search();
  s.strength_params = {2, 3};  // eta moves in the rounds only, as Labenne's porosity does
  Candidate start;
  start.u = {0.3, 0.35, 0.45, 0.12, 0.33};
  const Candidate c = fast_search(p, s, start);
  ASSERT_TRUE(c.ok);
  EXPECT_TRUE(c.full);
  std::printf("best full %.3g (largest term %.3g) at eta u %.3f after %d full candidates\n",
              c.objective, c.max_term, c.u[4], p.full_evaluations);
  EXPECT_LT(c.u[4], p.screen_floor);
  EXPECT_LE(c.max_term, 1.0);
}

// The budget is a wall: a round that would end past it (the last one's cost) is not started,
// and the budget counts as spent. Without that the fast strategy starts a round with budget
// left and ends it past the budget (here by most of a round).
TEST(CalibrationSearch, FastStartsNoRoundThatWouldEndPastTheBudget) {
  const FastSearch s = strength_fast_search();
  Candidate start;
  start.u = {0.3, 0.35, 0.45, 0.12, 0.33};
  StrengthProblem free_run(1.0);
  fast_search(free_run, s, start);
  std::printf("without a budget: cost %.3g, full trace", free_run.cost);
  for (double v : free_run.full_trace) std::printf(" %.3g", v);
  std::printf("\n");
  StrengthProblem p(1.0);
  p.budget = 6;
  const Candidate c = fast_search(p, s, start);
  std::printf("budget %.3g: cost %.3g, %d full candidates, held %d\n", p.budget, p.cost,
              p.full_evaluations, int(p.held));
  EXPECT_TRUE(c.ok);
  EXPECT_LE(p.cost, p.budget);
  EXPECT_TRUE(p.held);
  EXPECT_TRUE(p.out_of_time());
  EXPECT_LT(p.full_evaluations, free_run.full_evaluations);
}

TEST(CalibrationSearch, SurrogateStartsNoBatchThatWouldEndPastTheBudget) {
  SurrogateSearch s;
  s.screen = &kScreenS;
  s.full = &kFullS;
  s.measures = kAll;
  Candidate start;
  start.u = {0.3, 0.35, 0.45, 0.12, 0.33};
  StrengthProblem free_run(1.0);
  surrogate_search(free_run, s, start);
  StrengthProblem p(1.0);
  p.budget = 0.6 * free_run.cost;
  const Candidate c = surrogate_search(p, s, start);
  std::printf("without a budget: cost %.3g, %d full; budget %.3g: cost %.3g, %d full, held %d\n",
              free_run.cost, free_run.full_evaluations, p.budget, p.cost, p.full_evaluations,
              int(p.held));
  EXPECT_TRUE(c.ok);
  EXPECT_LE(p.cost, p.budget);
  EXPECT_TRUE(p.held);
  EXPECT_LT(p.full_evaluations, free_run.full_evaluations);
}

// The staged strategy's space mapping with the full optimum below the screen's reach (as in
// FastReachesAnOptimumBelowTheScreensReach): screen points it cannot grow are carried from
// the nearest screen sample along the Jacobian instead of running on the full sample. The
// mapping then reaches the optimum within every tolerance on fewer full candidates than
// when it runs them there (carry_reach 0, as before).
TEST(CalibrationSearch, TheMappingCarriesScreenPointsBelowTheReach) {
  int full[2] = {0, 0};
  for (int carry : {0, 1}) {
    SCOPED_TRACE(carry);
    StrengthProblem p;
    p.screen_floor = 0.29;
    Candidate start;
    start.u = {0.3, 0.35, 0.45, 0.12, 0.33};
    Eigen::MatrixXd jac;
    GaussNewtonStep st;
    st.phase = "joint";
    st.level = &kScreenS;
    st.params = {0, 1, 2, 3, 4};
    st.measures = kAll;
    st.max_iterations = 4;
    st.jacobian = &jac;
    const Candidate scr = gauss_newton(p, st, start);
    ASSERT_TRUE(scr.ok);
    ASSERT_EQ(scr.level, "screen");
    SpaceMapping m = strength_mapping(&jac);
    m.carry_reach = carry ? kDifferenceStep : 0;
    const int before = p.full_evaluations;
    const Candidate f = space_mapping(p, m, scr);
    ASSERT_TRUE(f.ok);
    full[carry] = p.full_evaluations - before;
    std::printf("carry %d: best full %.3g (largest term %.3g) at eta u %.3f, %d full candidates\n",
                carry, f.objective, f.max_term, f.u[4], full[carry]);
    if (carry) {
      EXPECT_LT(f.u[4], p.screen_floor);
      EXPECT_LE(f.max_term, 1.0);
    }
  }
  EXPECT_LT(full[1], full[0]);
}
