// The calibration's objective (app/studies/calibration/objective.hpp): the normalised terms
// and their tolerances, which terms a level counts, the weighted mean square, and the
// scoring of a candidate from its tests (missing or failed tests, the psi proxy).
#include <gtest/gtest.h>

#include <cmath>

#include "app/formats/config_file.hpp"
#include "app/studies/calibration/objective.hpp"

using namespace triax;
using namespace triax::studies;
using namespace triax::studies::calibration;

namespace {

TargetTable table(const std::string& csv) {
  return parse_target_table(csv, "t.csv");
}

TestRecord test_with(double e, double nu, double phi, double psi, bool ok = true) {
  TestRecord r;
  r.result.ok = ok;
  r.result.summary.macro.young_modulus = e;
  r.result.summary.macro.poisson_ratio = nu;
  r.result.summary.macro.peak_friction_deg = phi;
  r.result.summary.macro.dilatancy_deg = psi;
  return r;
}

}  // namespace

TEST(CalibrationObjective, TermsAreOneAtTheTolerance) {
  const Tolerances tol;
  // E in log form: ln(1.1) / 0.1, about the 10 % relative error near 0.
  EXPECT_NEAR(normalised_term(Measure::E, 110e6, 100e6, tol), std::log(1.1) / 0.1, 1e-12);
  EXPECT_NEAR(normalised_term(Measure::E, 100e6 * std::exp(-0.1), 100e6, tol), -1.0, 1e-12);
  EXPECT_NEAR(normalised_term(Measure::Nu, 0.33, 0.30, tol), 1.0, 1e-12);
  EXPECT_NEAR(normalised_term(Measure::Phi, 37.0, 36.0, tol), 1.0, 1e-12);
  EXPECT_NEAR(normalised_term(Measure::Psi, 12.5, 14.0, tol), -1.5, 1e-12);
  // Tolerances scale the term.
  Tolerances wide;
  wide.phi_deg = 2.0;
  EXPECT_NEAR(normalised_term(Measure::Phi, 37.0, 36.0, wide), 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(normalised_term(Measure::E, NAN, 100e6, tol)));
  EXPECT_TRUE(std::isnan(normalised_term(Measure::E, -1.0, 100e6, tol)));
  EXPECT_NEAR(raw_error(Measure::E, 110e6, 100e6), 0.1, 1e-12);
  EXPECT_NEAR(raw_error(Measure::Phi, 35.0, 36.5), -1.5, 1e-12);
}

TEST(CalibrationObjective, WeightsAndLevelsDecideTheTerms) {
  const TargetTable t = table(
      "sigma3_kPa,young_modulus_MPa,poisson_ratio,peak_friction_angle_deg,weight_nu\n"
      "100,60,0.3,36,0\n"
      "300,120,0.28,35,2\n");
  const Objective obj(t, nullptr, 0.01, 0.1);
  // Row 100: E and phi (nu has weight 0); row 300: E, nu (weight 2), phi.
  ASSERT_EQ(obj.size(), 5u);
  EXPECT_TRUE(obj.need_strength());
  const std::vector<Measure> elastic = measures_at(true), full = measures_at(false);
  EXPECT_EQ(elastic.size(), 2u);
  int at_elastic = 0, at_full = 0;
  for (size_t s = 0; s < obj.size(); ++s) {
    at_elastic += obj.counts(s, elastic, true);
    at_full += obj.counts(s, full, false);
  }
  EXPECT_EQ(at_elastic, 3);  // E, E, nu
  EXPECT_EQ(at_full, 5);
  // The weighted mean square: (1 + 4 + 2 * 9) / (1 + 1 + 2) over E, E, nu.
  Eigen::VectorXd r = Eigen::VectorXd::Constant(5, NAN);
  for (size_t s = 0; s < obj.size(); ++s) {
    const ErrorTerm& term = obj.terms()[s];
    if (term.m == Measure::E) r[s] = term.row == 0 ? 1 : 2;
    if (term.m == Measure::Nu) r[s] = 3;
  }
  bool ok = false;
  EXPECT_NEAR(obj.value(r, elastic, true, &ok), (1 + 4 + 9) / 4.0, 1e-12);
  EXPECT_TRUE(ok);
  // At the full level phi is missing: no value.
  EXPECT_TRUE(std::isinf(obj.value(r, full, false, &ok)));
  EXPECT_FALSE(ok);
  // Only E and nu targeted: the elastic levels decide.
  EXPECT_FALSE(Objective(table("sigma3_kPa,young_modulus_MPa\n100,60\n"), nullptr, 0.01, 0.1)
                   .need_strength());
  EXPECT_THROW(
      Objective(table("sigma3_kPa,young_modulus_MPa,weight_E\n100,60,0\n"), nullptr, 0.01, 0.1),
      ConfigError);
}

TEST(CalibrationObjective, CurveTermsCountWhereTheShearReachesThem) {
  const TargetTable t = table("sigma3_kPa,young_modulus_MPa\n100,60\n");
  TargetCurves curves = parse_target_curves(
      "sigma3_kPa,axial_strain,deviator_kPa,volumetric_strain\n"
      "100,0.002,20,0.001\n100,0.005,40,\n100,0.02,80,-0.002\n100,0.05,100,-0.01\n",
      "c.csv");
  const Objective obj(t, &curves, 0.01, 0.1);
  ASSERT_EQ(obj.size(), 3u);         // E, q-curve, epsv-curve
  EXPECT_TRUE(obj.need_strength());  // measured to 5 %, past the elastic 1 %
  const ErrorTerm& q = obj.terms()[1];
  const ErrorTerm& v = obj.terms()[2];
  EXPECT_STREQ(term_name(q), "q-curve");
  EXPECT_STREQ(term_name(v), "epsv-curve");
  EXPECT_TRUE(q.on_elastic);   // two q points by 1 %
  EXPECT_FALSE(v.on_elastic);  // one epsv point by 1 %
  EXPECT_TRUE(v.on_full);
  // A DEM curve that matches the measured q exactly: a q misfit of 0.
  std::vector<CurvePoint> dem;
  for (double e : {0.0, 0.002, 0.005, 0.02, 0.05}) {
    CurvePoint p;
    p.eps1 = e;
    p.q = e <= 0.002   ? 1e7 * e
          : e <= 0.005 ? 20e3 + (e - 0.002) / 0.003 * 20e3
          : e <= 0.02  ? 40e3 + (e - 0.005) / 0.015 * 40e3
                       : 80e3 + (e - 0.02) / 0.03 * 20e3;
    p.epsv = 0;
    dem.push_back(p);
  }
  const auto err = obj.curve_errors(0, dem);
  EXPECT_NEAR(err[0], 0.0, 1e-9);
  EXPECT_GT(err[1], 0.0);
  EXPECT_TRUE(std::isnan(obj.curve_errors(0, {})[0]));
}

TEST(CalibrationObjective, ScoreNeedsEveryTestAndProxiesAMissingPsi) {
  const TargetTable t = table(
      "sigma3_kPa,young_modulus_MPa,poisson_ratio,dilatancy_angle_deg\n100,60,0.3,2\n"
      "200,90,0.3,2\n");
  const Objective obj(t, nullptr, 0.01, 0.1);
  const TestRecord a = test_with(60e6, 0.3, 36, NAN), b = test_with(90e6, 0.33, 36, 3);
  Candidate c;
  c.elastic = false;
  obj.score(c, {&a, &b});
  ASSERT_TRUE(c.ok);
  // Terms: E 0, nu 0, psi (0 - 2) / 1 (the proxy) ; E 0, nu 1, psi 1.
  EXPECT_NEAR(c.objective, (4.0 + 1 + 1) / 6.0, 1e-9);
  EXPECT_NEAR(c.max_term, 2.0, 1e-9);
  // At an elastic level psi does not count.
  Candidate e;
  e.elastic = true;
  obj.score(e, {&a, &b});
  EXPECT_TRUE(e.ok);
  EXPECT_NEAR(e.objective, 1.0 / 4.0, 1e-9);
  // A missing or failed test: no objective.
  Candidate m;
  obj.score(m, {&a, nullptr});
  EXPECT_FALSE(m.ok);
  EXPECT_TRUE(std::isinf(m.objective));
  const TestRecord failed = test_with(90e6, 0.3, 36, 2, false);
  Candidate f;
  obj.score(f, {&a, &failed});
  EXPECT_FALSE(f.ok);
  // Raw test errors: phi and psi only at the full-strain levels.
  const auto raw = obj.test_errors(1, b.result.summary, true);
  EXPECT_NEAR(raw[1], 0.1, 1e-12);
  EXPECT_TRUE(std::isnan(raw[3]));
  EXPECT_NEAR(obj.test_errors(1, b.result.summary, false)[3], 1.0, 1e-12);
}
