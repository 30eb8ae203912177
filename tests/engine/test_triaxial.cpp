// The drained triaxial test on a ~1,500-sphere sample: servo accuracy and the trends of
// the paper's parametric study (§6, §8.3): phi_peak rises with beta and with mu, E rises
// in proportion to kn, nu falls as alpha rises, and the dense sample contracts then dilates.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>

#include "engine/macro.hpp"
#include "engine/triaxial_test.hpp"
#include "engine/world.hpp"

using namespace triax;

namespace {

TriaxConfig small_sample() {
  TriaxConfig c;
  c.sample.count = 1500;
  c.sample.size = Vec3(1.054, 2.108, 1.054);  // 1,500 spheres of the paper's sizes at n = 0.40
  c.sample.seed = 42;
  c.test.axial_strain_max = 0.06;
  c.test.snapshot_interval = 0;
  c.test.threads = 2;
  return c;
}

// One shared sample, generated once, as in a laboratory series.
class TriaxialTrends : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    prep_ = new TriaxialTest(small_sample());
    prep_->run_generation();
  }
  static void TearDownTestSuite() {
    delete prep_;
    prep_ = nullptr;
  }
  static TestSummary run(const std::function<void(TriaxConfig&)>& change,
                         std::vector<CurvePoint>* curve = nullptr) {
    TriaxConfig c = small_sample();
    change(c);
    TriaxialTest t(c, prep_->world());
    while (t.advance(20000)) {
    }
    EXPECT_EQ(t.stage(), Stage::Done) << t.progress().message;
    if (curve) *curve = t.curve();
    const TestSummary s = t.summary();
    std::printf("  [run] E %.1f MPa, nu %.3f, phi %.2f deg, psi %.2f deg, n0 %.4f\n",
                s.macro.young_modulus / 1e6, s.macro.poisson_ratio, s.macro.peak_friction_deg,
                s.macro.dilatancy_deg, s.initial_porosity);
    return s;
  }
  // The Table 2 reference run, shared by the comparisons.
  static const TestSummary& base() {
    static const TestSummary s = run([](TriaxConfig&) {}, &base_curve_);
    return s;
  }
  static TriaxialTest* prep_;
  static std::vector<CurvePoint> base_curve_;
};
TriaxialTest* TriaxialTrends::prep_ = nullptr;
std::vector<CurvePoint> TriaxialTrends::base_curve_;

}  // namespace

TEST_F(TriaxialTrends, GeneratedSampleHasTheTargetPorosity) {
  // Radii are only reduced at the very end to remove overlaps: porosity at or just above.
  EXPECT_NEAR(prep_->world().porosity(), 0.40, 0.005);
  EXPECT_LT(prep_->world().max_overlap_ratio(), 1e-9);
}

TEST_F(TriaxialTrends, ServoHoldsSigma3AndSampleContractsThenDilates) {
  const TestSummary& s = base();
  const std::vector<CurvePoint>& curve = base_curve_;
  ASSERT_GT(curve.size(), 50u);
  for (const CurvePoint& p : curve)
    EXPECT_NEAR(p.sigma3, 100e3, 2e3) << "at eps1 = " << p.eps1;  // within 2 %
  // contraction first (epsv > 0), then dilation well past the initial volume
  EXPECT_GT(s.macro.characteristic_epsv, 0.0);
  EXPECT_LT(s.macro.characteristic_strain, 0.02);
  EXPECT_LT(curve.back().epsv, -0.01);
  EXPECT_GT(s.macro.dilatancy_deg, 0.0);
  EXPECT_GT(s.macro.peak_friction_deg, 25.0);
  EXPECT_LT(s.macro.peak_friction_deg, 50.0);
}

TEST_F(TriaxialTrends, PeakFrictionRisesWithRollingResistance) {
  const double with = base().macro.peak_friction_deg;
  const double without = run([](TriaxConfig& c) { c.material.beta = 0; }).macro.peak_friction_deg;
  EXPECT_GT(with, without + 1.0) << "beta 0.12: " << with << " deg, beta 0: " << without;
}

TEST_F(TriaxialTrends, PeakFrictionRisesWithInterparticleFriction) {
  const double mu30 = base().macro.peak_friction_deg;
  const double mu15 = run([](TriaxConfig& c) { c.material.mu_deg = 15; }).macro.peak_friction_deg;
  EXPECT_GT(mu30, mu15 + 2.0) << "mu 30: " << mu30 << " deg, mu 15: " << mu15;
}

TEST_F(TriaxialTrends, YoungModulusRoughlyProportionalToKn) {
  // The quasi-elastic modulus: fitted over the first 0.1 % of axial strain, where contacts
  // barely slide (at 0.5 % plastic sliding already softens the response).
  auto elastic = [](double kn_factor) {
    return [kn_factor](TriaxConfig& c) {
      c.material.kn *= kn_factor;
      c.test.record_interval = 1e-4;
      c.test.small_strain = 1e-3;
      c.test.axial_strain_max = 0.01;
    };
  };
  const double e1 = run(elastic(1)).macro.young_modulus;
  const double e2 = run(elastic(2)).macro.young_modulus;
  EXPECT_GT(e2 / e1, 1.5) << e1 << " vs " << e2;
  EXPECT_LT(e2 / e1, 2.5) << e1 << " vs " << e2;
}

TEST_F(TriaxialTrends, PoissonRatioFallsAsAlphaRises) {
  const double nu_low = base().macro.poisson_ratio;
  const double nu_high = run([](TriaxConfig& c) { c.material.alpha = 0.3; }).macro.poisson_ratio;
  EXPECT_LT(nu_high, nu_low - 0.03) << "alpha 0.04: " << nu_low << ", alpha 0.3: " << nu_high;
}

// At lab-like stiffness (a set the calibration met: kn 2.2e9, alpha 0.11, mu 24 deg, beta 0.3,
// eta 0.6) the sample dilates from eps1 ~ 0.2 %: the 0.5 % range took that in and reported
// nu > 0.5; the elastic window (0.1-0.3 q_peak, before the epsv turning point) reads the
// contracting, elastic part, on the same curve.
TEST_F(TriaxialTrends, ElasticWindowKeepsDilationOutOfNu) {
  std::vector<CurvePoint> curve;
  const TestSummary s = run(
      [](TriaxConfig& c) {
        c.material.kn = 2.2e9;
        c.material.alpha = 0.11;
        c.material.mu_deg = 24;
        c.material.beta = 0.3;
        c.material.eta = 0.6;
        c.test.axial_strain_max = 0.03;
        c.test.record_interval = 1e-4;  // the elastic part ends within 0.2 %
        c.test.modulus_rule = ModulusRule::Elastic;
      },
      &curve);
  const MacroParameters& m = s.macro;
  ModulusWindow old;
  old.rule = ModulusRule::SmallStrain;
  const MacroParameters o = extract_macro(curve, old);
  std::printf(
      "  [window] elastic: nu %.3f E %.1f MPa over eps1 %.3f-%.3f %% (%lld points); "
      "eps1 <= 0.5 %%: nu %.3f E %.1f MPa\n",
      m.poisson_ratio, m.young_modulus / 1e6, 100 * m.modulus.eps1_from, 100 * m.modulus.eps1_to,
      static_cast<long long>(m.modulus.points), o.poisson_ratio, o.young_modulus / 1e6);
  EXPECT_EQ(m.modulus.window.rule, ModulusRule::Elastic);
  EXPECT_EQ(m.modulus.note, ModulusNote::None);  // recorded finely enough
  EXPECT_GE(m.modulus.points, 3);
  EXPECT_LE(m.modulus.eps1_to, m.characteristic_strain);
  EXPECT_LT(m.modulus.eps1_to, 0.005);
  EXPECT_GT(m.poisson_ratio, 0.0);
  EXPECT_LT(m.poisson_ratio, 0.5);
  EXPECT_GE(o.poisson_ratio, 0.5);
  EXPECT_GT(o.poisson_ratio, m.poisson_ratio + 0.1);
}

// The isotropic stage starts from a sample with next to no contacts (generation removes the
// overlaps) and ends dense: the time step must follow the contacts as they form. A step kept
// from the loose start ran ~2x past the stability bound (2,129 spheres, beta 0.46: the
// sample never came to rest and the stage failed after 400,000 steps).
TEST_F(TriaxialTrends, IsotropicTimeStepFollowsTheFormingContacts) {
  TriaxConfig c = small_sample();
  c.material.beta = 0.46;
  c.material.eta = 0.45;
  c.material.mu_deg = 15.7;
  c.material.alpha = 0.23;
  TriaxialTest t(c, prep_->world());
  const double loose_dt = t.world().dt();
  double worst = 0;
  int64_t checks = 0;
  while (t.stage() == Stage::Isotropic && t.advance(50)) {
    // Contacts formed since the last refresh (at most 50 steps ago) may lower the bound a
    // little below dt / dt_safety; well past 1 means the step was not refreshed.
    worst = std::max(worst, t.world().dt() / t.world().critical_time_step());
    ++checks;
  }
  EXPECT_GT(checks, 2);
  EXPECT_EQ(t.stage(), Stage::Shear) << t.progress().message;
  EXPECT_LT(worst, 0.95) << "dt / critical step reached " << worst << " (dt_safety "
                         << c.test.dt_safety << ")";
  EXPECT_LT(t.world().dt(), 0.8 * loose_dt) << "the dense sample's step is that of the loose one";
}

// Frictionless isotropic compression (YADE's compFricDegree = 0) packs the sample denser
// than compression with the test's friction, which jams near the grown porosity; shear
// then runs with the material's friction.
TEST_F(TriaxialTrends, CompactionFrictionSetsTheDensityAtTheStartOfShear) {
  auto compact = [](double compaction_mu) {
    TriaxConfig c = small_sample();
    c.test.compaction_mu_deg = compaction_mu;
    auto t = std::make_unique<TriaxialTest>(c, prep_->world());
    EXPECT_EQ(t->world().material().mu_deg, compaction_mu < 0 ? 30.0 : compaction_mu);
    while (t->stage() == Stage::Isotropic && t->advance(1000)) {
    }
    EXPECT_EQ(t->stage(), Stage::Shear) << t->progress().message;
    EXPECT_EQ(t->world().material().mu_deg, 30.0) << "shear runs with material.mu_deg";
    return t->world().porosity();
  };
  const double with_test_mu = compact(-1);
  const double frictionless = compact(0);
  std::printf("  porosity at the start of shear: %.4f (mu 30), %.4f (compaction mu 0)\n",
              with_test_mu, frictionless);
  EXPECT_GT(with_test_mu, 0.39);
  EXPECT_LT(frictionless, with_test_mu - 0.005);
}

// test.stop_past_peak on a dense sample with a calibrated Labenne set (peak near 5 %):
// the shear ends well before axial_strain_max, its curve is the whole shear's, point for
// point, up to there, and phi, psi, E and nu are the whole shear's bit for bit.
TEST(StopPastPeak, EndsTheShearWithTheWholeShearsPhiAndPsi) {
  TriaxConfig c = small_sample();
  c.sample.porosity = 0.396;
  c.material.kn = 1.02e9;
  c.material.alpha = 0.978;
  c.material.mu_deg = 14.9;
  c.material.beta = 0.259;
  c.material.eta = 2.38;
  c.test.axial_strain_max = 0.15;
  TriaxialTest prep(c);
  prep.run_generation();
  auto shear = [&](bool stop) {
    TriaxConfig k = c;
    k.test.stop_past_peak = stop;
    auto t = std::make_unique<TriaxialTest>(k, prep.world());
    while (t->advance(20000)) {
    }
    EXPECT_EQ(t->stage(), Stage::Done) << t->progress().message;
    return t;
  };
  const auto whole = shear(false), cut = shear(true);
  const auto &cw = whole->curve(), &cc = cut->curve();
  ASSERT_GT(cc.size(), 10u);
  ASSERT_LT(cc.size(), cw.size());
  std::printf("  the shear ended at eps1 = %.2f %% (whole: %.2f %%), peak at %.2f %%\n",
              100 * cc.back().eps1, 100 * cw.back().eps1,
              100 * whole->summary().macro.axial_strain_at_peak);
  EXPECT_LT(cc.back().eps1, 0.8 * c.test.axial_strain_max);
  for (size_t i = 0; i < cc.size(); ++i) {
    ASSERT_EQ(cc[i].step, cw[i].step) << i;
    ASSERT_EQ(cc[i].q, cw[i].q) << i;
    ASSERT_EQ(cc[i].epsv, cw[i].epsv) << i;
  }
  const TestSummary a = whole->summary(), b = cut->summary();
  EXPECT_EQ(b.macro.peak_friction_deg, a.macro.peak_friction_deg);
  EXPECT_EQ(b.macro.dilatancy_deg, a.macro.dilatancy_deg);
  EXPECT_EQ(b.macro.young_modulus, a.macro.young_modulus);
  EXPECT_EQ(b.macro.poisson_ratio, a.macro.poisson_ratio);
  EXPECT_EQ(b.status, "completed");
  EXPECT_NE(b.notes.find("test.stop_past_peak"), std::string::npos) << b.notes;
  EXPECT_EQ(a.notes.find("test.stop_past_peak"), std::string::npos) << a.notes;
}
