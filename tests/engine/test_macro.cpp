// Macro-parameter extraction on synthetic drained triaxial curves with known E, nu, phi, psi.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "engine/macro.hpp"

using triax::CurvePoint;
using triax::extract_macro;
using triax::fit_envelope;
using triax::ModulusNote;
using triax::ModulusRule;
using triax::ModulusWindow;
using triax::MohrCircle;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;

// The elastic window with its default fractions.
ModulusWindow elastic() {
  ModulusWindow w;
  w.rule = ModulusRule::Elastic;
  return w;
}

// The default rule: eps1 <= small.
ModulusWindow small_strain(double small = 0.005) {
  ModulusWindow w;
  w.rule = ModulusRule::SmallStrain;
  w.small_strain = small;
  return w;
}

// Portable deterministic noise: std::normal_distribution differs between standard
// libraries, so Box-Muller on raw mt19937 output.
struct Noise {
  std::mt19937 rng;
  explicit Noise(uint32_t seed) : rng(seed) {}
  double uniform() { return (double(rng()) + 0.5) / 4294967296.0; }
  double gauss(double sd) {
    const double u1 = uniform(), u2 = uniform();
    return sd * std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
  }
};

// Known parameters of the synthetic test.
struct Synthetic {
  double E = 100e6;       // Pa, q linear up to e_el
  double nu = 0.25;       // epsv = (1 - 2 nu) eps1 up to e_el
  double sigma3 = 300e3;  // Pa
  double phi_deg = 36.0;  // peak friction angle -> q_peak
  double d = -0.6;        // constant dilatant slope on [e_dil0, e_dil1]
  double e_el = 0.006, e_peak = 0.03;
  double e_dil0 = 0.028, e_dil1 = 0.06, e_crit = 0.10, e_max = 0.15;
  double de = 1e-4;  // recording interval

  double q_peak() const {
    const double s = std::sin(phi_deg / kDeg);
    return 2 * sigma3 * s / (1 - s);  // from sin(phi) = q / (q + 2 sigma3)
  }
  double psi_deg() const { return std::asin(-d / (2 - d)) * kDeg; }
  // Strain where the slope d(epsv)/d(eps1), ramping linearly from 1-2nu to d, is zero.
  double e_char() const {
    const double a = 1 - 2 * nu;
    return e_el + (e_dil0 - e_el) * a / (a - d);
  }
  double epsv_char() const {
    const double a = 1 - 2 * nu;
    return a * e_el + 0.5 * a * (e_char() - e_el);
  }

  double q(double e) const {
    const double qe = E * e_el, qp = q_peak(), qr = 0.7 * qp;
    if (e <= e_el) return E * e;
    if (e <= e_peak) {
      const double t = (e - e_el) / (e_peak - e_el);
      return qe + (qp - qe) * (1 - (1 - t) * (1 - t));
    }
    return qr + (qp - qr) * std::exp(-(e - e_peak) / 0.03);
  }
  // Slope of epsv: contractant plateau, ramp to d, dilatant plateau, ramp to 0 (critical).
  double slope(double e) const {
    const double a = 1 - 2 * nu;
    if (e <= e_el) return a;
    if (e <= e_dil0) return a + (d - a) * (e - e_el) / (e_dil0 - e_el);
    if (e <= e_dil1) return d;
    if (e <= e_crit) return d * (1 - (e - e_dil1) / (e_crit - e_dil1));
    return 0;
  }

  std::vector<CurvePoint> curve() const {
    std::vector<CurvePoint> c;
    const int n = int(std::lround(e_max / de));
    double epsv = 0;
    for (int i = 0; i <= n; ++i) {
      const double e = i * de;
      // Trapezoid integration is exact here: the slope is piecewise linear with its
      // breakpoints on the recording grid.
      if (i > 0) epsv += 0.5 * (slope(e - de) + slope(e)) * de;
      CurvePoint p;
      p.step = i;
      p.eps1 = e;
      p.epsv = epsv;
      p.eps3 = (epsv - e) / 2;
      p.sigma3 = sigma3;
      p.q = q(e);
      p.sigma1 = sigma3 + p.q;
      p.p = (p.sigma1 + 2 * p.sigma3) / 3;
      c.push_back(p);
    }
    return c;
  }
};

TEST(Macro, RecoversKnownParametersOfSyntheticCurve) {
  const Synthetic s;
  const auto m = extract_macro(s.curve());
  EXPECT_NEAR(m.young_modulus, s.E, 0.02 * s.E);
  EXPECT_NEAR(m.young_modulus, s.E, 1e-6 * s.E);  // linear range: exact up to rounding
  EXPECT_NEAR(m.poisson_ratio, s.nu, 0.01);
  EXPECT_NEAR(m.poisson_ratio, s.nu, 1e-9);
  EXPECT_NEAR(m.peak_deviator, s.q_peak(), 1e-6 * s.q_peak());
  EXPECT_NEAR(m.axial_strain_at_peak, s.e_peak, 1e-9);
  EXPECT_NEAR(m.peak_friction_deg, s.phi_deg, 0.1);
  EXPECT_NEAR(m.peak_friction_deg, s.phi_deg, 1e-9);
  EXPECT_NEAR(m.dilatancy_deg, s.psi_deg(), 0.3);
  EXPECT_NEAR(m.dilatancy_deg, s.psi_deg(), 1e-6);
  EXPECT_NEAR(m.characteristic_strain, s.e_char(), 1e-4);  // nearest grid point
  EXPECT_NEAR(m.characteristic_epsv, s.epsv_char(), 1e-7);
  EXPECT_NEAR(m.secant_modulus_1pct, s.q(0.01) / 0.01, 1e-3 * s.q(0.01) / 0.01);
  // The elastic window (0.15-0.3 q(1 %), 0.1-0.2 %) lies in the linear range too.
  const auto e = extract_macro(s.curve(), elastic());
  EXPECT_NEAR(e.young_modulus, s.E, 1e-6 * s.E);
  EXPECT_NEAR(e.poisson_ratio, s.nu, 1e-9);
  EXPECT_EQ(e.peak_friction_deg, m.peak_friction_deg);  // the rest does not depend on it
  EXPECT_EQ(e.dilatancy_deg, m.dilatancy_deg);
}

TEST(Macro, RecoversParametersForOtherValues) {
  Synthetic s;
  s.E = 60e6;
  s.nu = 0.32;
  s.sigma3 = 500e3;
  s.phi_deg = 41.0;
  s.d = -0.35;
  // The linear segment ends at 0.6 % (q = 360 kPa): eps1 <= 0.5 % and the elastic window
  // (up to 0.3 q(1 %) = 250 kPa) lie inside it.
  const auto m = extract_macro(s.curve(), small_strain());
  EXPECT_NEAR(m.young_modulus, s.E, 0.02 * s.E);
  EXPECT_NEAR(m.poisson_ratio, s.nu, 0.01);
  const auto e = extract_macro(s.curve(), elastic());
  EXPECT_NEAR(e.young_modulus, s.E, 1e-6 * s.E);
  EXPECT_NEAR(e.poisson_ratio, s.nu, 1e-9);
  EXPECT_NEAR(m.peak_friction_deg, s.phi_deg, 0.1);
  EXPECT_NEAR(m.dilatancy_deg, s.psi_deg(), 0.3);
  // psi values well apart from the first test, so the test can tell them apart.
  EXPECT_GT(std::abs(s.psi_deg() - Synthetic{}.psi_deg()), 3.0);
}

TEST(Macro, RobustToNoise) {
  const Synthetic s;
  auto c = s.curve();
  Noise noise(12345);
  for (auto& p : c) {
    // Servo ripple on sigma3, force noise on sigma1, small epsv noise from wall jitter.
    p.sigma3 += noise.gauss(0.5e3);
    p.sigma1 = s.sigma3 + s.q(p.eps1) + noise.gauss(2e3);
    p.q = p.sigma1 - p.sigma3;
    p.epsv += noise.gauss(2e-5);
  }
  const auto m = extract_macro(c);
  EXPECT_NEAR(m.young_modulus, s.E, 0.02 * s.E);
  EXPECT_NEAR(m.poisson_ratio, s.nu, 0.01);
  EXPECT_NEAR(m.peak_friction_deg, s.phi_deg, 0.3);
  EXPECT_NEAR(m.peak_deviator, s.q_peak(), 0.02 * s.q_peak());
  EXPECT_NEAR(m.axial_strain_at_peak, s.e_peak, 0.01);
  EXPECT_NEAR(m.dilatancy_deg, s.psi_deg(), 0.3);
  EXPECT_NEAR(m.characteristic_strain, s.e_char(), 0.004);
  EXPECT_NEAR(m.characteristic_epsv, s.epsv_char(), 1e-4);
}

TEST(Macro, WindowedSlopeIgnoresASingleSpike) {
  // One point-to-point jump would give a huge local slope; the 1 % window must not see it.
  const Synthetic s;
  auto c = s.curve();
  c[800].epsv -= 5e-4;  // eps1 = 8 %, after the dilatant plateau
  const auto m = extract_macro(c);
  EXPECT_NEAR(m.dilatancy_deg, s.psi_deg(), 0.3);
}

TEST(Macro, HyperbolicCurveSecantAndInitialModulus) {
  // q = E0 e / (1 + E0 e / qa): initial slope E0, asymptote qa.
  const double E0 = 100e6, qa = 400e3, s3 = 100e3, de = 1e-5;
  std::vector<CurvePoint> c;
  for (int i = 0; i <= 5000; ++i) {
    CurvePoint p;
    p.eps1 = i * de;
    p.q = E0 * p.eps1 / (1 + E0 * p.eps1 / qa);
    p.sigma3 = s3;
    p.sigma1 = s3 + p.q;
    p.epsv = 0.45 * p.eps1;  // nu = 0.275, contracting throughout
    c.push_back(p);
  }
  const double q1 = E0 * 0.01 / (1 + E0 * 0.01 / qa);
  // Fit over a range small against qa / E0 = 0.4 %: the LS slope is E0 (1 - E0 h / qa).
  const auto m = extract_macro(c, small_strain(5e-5));
  EXPECT_NEAR(m.young_modulus, E0, 0.02 * E0);
  EXPECT_LT(m.young_modulus, E0);  // concave curve: the chord fit lies below the tangent
  EXPECT_NEAR(m.secant_modulus_1pct, q1 / 0.01, 1e-6 * q1 / 0.01);
  EXPECT_NEAR(m.poisson_ratio, 0.275, 1e-9);
  // With the 0.5 % range the fit sees the curvature: E well below E0.
  const auto m2 = extract_macro(c, small_strain());
  EXPECT_LT(m2.young_modulus, 0.6 * E0);
  // Monotonic hardening: the peak is the last point; never dilates.
  EXPECT_DOUBLE_EQ(m.axial_strain_at_peak, c.back().eps1);
  EXPECT_NEAR(m.peak_friction_deg, std::asin(c.back().q / (c.back().q + 2 * s3)) * kDeg, 1e-9);
  EXPECT_TRUE(std::isnan(m.dilatancy_deg));
  EXPECT_DOUBLE_EQ(m.characteristic_strain, c.back().eps1);
}

TEST(Macro, FrictionFromStressRatioNotDeviator) {
  // sigma3 drifts: the largest q is not the largest (s1 - s3) / (s1 + s3).
  std::vector<CurvePoint> c(3);
  const double s1[] = {300e3, 500e3, 560e3}, s3[] = {100e3, 100e3, 140e3};
  for (int i = 0; i < 3; ++i) {
    c[i].eps1 = 0.001 * (i + 1);
    c[i].sigma1 = s1[i];
    c[i].sigma3 = s3[i];
    c[i].q = s1[i] - s3[i];
  }
  const auto m = extract_macro(c);
  EXPECT_DOUBLE_EQ(m.peak_deviator, 420e3);
  EXPECT_DOUBLE_EQ(m.axial_strain_at_peak, 0.003);
  EXPECT_NEAR(m.peak_friction_deg, std::asin(400.0 / 600.0) * kDeg, 1e-12);
}

TEST(Macro, CoarseRecordingFallsBackToFirstThreePoints) {
  // Recording every 0.4 %: only eps1 = 0 and 0.4 % lie in the 0.5 % range.
  std::vector<CurvePoint> c;
  for (int i = 0; i <= 10; ++i) {
    CurvePoint p;
    p.eps1 = 0.004 * i;
    p.q = 50e6 * p.eps1 + 1e3;  // offset: the fit has an intercept
    p.epsv = 0.4 * p.eps1;
    c.push_back(p);
  }
  const auto m = extract_macro(c, small_strain());
  EXPECT_NEAR(m.young_modulus, 50e6, 1e-6 * 50e6);
  EXPECT_NEAR(m.poisson_ratio, 0.3, 1e-9);
  EXPECT_EQ(m.modulus.note, ModulusNote::FirstThree);
  EXPECT_EQ(m.modulus.points, 3);
  // 1 % lies between grid points 0.8 % and 1.2 %: linear interpolation.
  EXPECT_NEAR(m.secant_modulus_1pct, (50e6 * 0.01 + 1e3) / 0.01, 1e-9 * 50e6);
  // The elastic window: q_ref = q(1.2 %), the first point past 1 %; only q(0.4 %) lies in
  // 0.15-0.3 q_ref: widened to 3 points.
  const auto e = extract_macro(c, elastic());
  EXPECT_NEAR(e.young_modulus, 50e6, 1e-6 * 50e6);
  EXPECT_NEAR(e.poisson_ratio, 0.3, 1e-9);
  EXPECT_DOUBLE_EQ(e.modulus.q_ref, 50e6 * 0.012 + 1e3);
  EXPECT_EQ(e.modulus.note, ModulusNote::Widened);
  EXPECT_EQ(e.modulus.points_in_rule, 1);
  EXPECT_EQ(e.modulus.points, 3);
  EXPECT_DOUBLE_EQ(e.modulus.eps1_from, 0.004);
  EXPECT_DOUBLE_EQ(e.modulus.eps1_to, 0.012);
}

TEST(Macro, DegenerateCurves) {
  const auto empty = extract_macro({});
  EXPECT_TRUE(std::isnan(empty.young_modulus));
  EXPECT_TRUE(std::isnan(empty.poisson_ratio));
  EXPECT_TRUE(std::isnan(empty.secant_modulus_1pct));
  EXPECT_TRUE(std::isnan(empty.peak_friction_deg));
  EXPECT_TRUE(std::isnan(empty.dilatancy_deg));
  EXPECT_TRUE(std::isnan(empty.peak_deviator));
  EXPECT_TRUE(std::isnan(empty.characteristic_strain));

  // Two points: too few for a modulus fit; short of 1 %.
  std::vector<CurvePoint> two(2);
  two[1].eps1 = 0.001;
  two[1].q = 1e5;
  two[1].sigma1 = 2e5;
  two[1].sigma3 = 1e5;
  const auto m = extract_macro(two);
  EXPECT_TRUE(std::isnan(m.young_modulus));
  EXPECT_TRUE(std::isnan(m.poisson_ratio));
  EXPECT_TRUE(std::isnan(m.secant_modulus_1pct));
  EXPECT_TRUE(std::isnan(m.dilatancy_deg));
  EXPECT_DOUBLE_EQ(m.peak_deviator, 1e5);
  EXPECT_NEAR(m.peak_friction_deg, std::asin(1.0 / 3.0) * kDeg, 1e-12);
}

TEST(Macro, DenseSampleDilatingFromTheStart) {
  // Characteristic state at the first point; constant dilatant slope afterwards.
  std::vector<CurvePoint> c;
  const double d = -0.8;
  for (int i = 0; i <= 500; ++i) {
    CurvePoint p;
    p.eps1 = 1e-4 * i;
    p.epsv = d * p.eps1;
    p.q = 1e5;
    p.sigma3 = 1e5;
    p.sigma1 = 2e5;
    c.push_back(p);
  }
  const auto m = extract_macro(c);
  EXPECT_DOUBLE_EQ(m.characteristic_strain, 0.0);
  EXPECT_NEAR(m.dilatancy_deg, std::asin(0.8 / 2.8) * kDeg, 1e-9);
}

TEST(Macro, ShortDilatantTailIsFittedAsOneWindow) {
  // The curve ends 0.6 % after the characteristic state: less than a window, >= 5 points.
  std::vector<CurvePoint> c;
  for (int i = 0; i <= 100; ++i) {
    CurvePoint p;
    p.eps1 = 1e-4 * i;
    p.epsv = p.eps1 <= 0.004 ? 0.5 * p.eps1 : 0.002 - 0.5 * (p.eps1 - 0.004);
    c.push_back(p);
  }
  const auto m = extract_macro(c);
  EXPECT_NEAR(m.characteristic_strain, 0.004, 1e-12);
  EXPECT_NEAR(m.dilatancy_deg, std::asin(0.5 / 2.5) * kDeg, 1e-9);
}

// A stiff sample's start of shear, as DEM gives it at lab-like stiffness: a start-up
// transient (q jumps as the platens set off, the lateral walls lag), a linear elastic
// segment (E, nu), then dilation from an early epsv turning point while q still hardens
// to its peak, then softening.
struct StiffStart {
  double E = 150e6, nu = 0.3;
  double q_pk = 500e3, e_turn = 0.0016, e_pk = 0.009;
  double d = -0.5;   // dilatant slope after the turning point
  double de = 1e-4;  // recording interval
  double e_max = 0.05;
  static constexpr int kTransient = 3;  // points 1..3
  double transient[kTransient + 1] = {0.0, 45e3, 40e3, 42e3};
  double q(int i, double e) const {
    if (i <= kTransient) return transient[i];
    const double e3 = kTransient * 1e-4, q_turn = 40e3 + E * (e_turn - e3);
    if (e <= e_turn) return 40e3 + E * (e - e3);
    if (e <= e_pk) return q_turn + (q_pk - q_turn) * (e - e_turn) / (e_pk - e_turn);
    return q_pk - 5e6 * (e - e_pk);
  }
  double epsv(double e) const {
    const double e3 = kTransient * 1e-4, v3 = 0.8 * e3;
    if (e <= e3) return 0.8 * e;  // the lateral walls lag: nearly no lateral strain
    if (e <= e_turn) return v3 + (1 - 2 * nu) * (e - e3);
    return v3 + (1 - 2 * nu) * (e_turn - e3) + d * (e - e_turn);
  }
  std::vector<CurvePoint> curve() const {
    std::vector<CurvePoint> c;
    const int n = int(std::lround(e_max / de));
    const int stride = int(std::lround(de / 1e-4));
    for (int i = 0; i <= n; ++i) {
      const double e = i * de;
      CurvePoint p;
      p.eps1 = e;
      p.epsv = epsv(e);
      p.q = q(i * stride, e);
      p.sigma3 = 100e3;
      p.sigma1 = p.sigma3 + p.q;
      c.push_back(p);
    }
    return c;
  }
};

TEST(Macro, ElasticWindowRecoversEAndNuBetweenTransientAndDilation) {
  const StiffStart s;
  const auto c = s.curve();
  const auto m = extract_macro(c, elastic());  // q from 0.15 to 0.3 q_ref
  EXPECT_EQ(m.modulus.window.rule, ModulusRule::Elastic);
  EXPECT_NEAR(m.young_modulus, s.E, 1e-6 * s.E);
  EXPECT_NEAR(m.poisson_ratio, s.nu, 1e-9);
  EXPECT_EQ(triax::poisson_note_text(m.poisson_ratio), "");
  // The transient (q 40-45 kPa) is out; q >= 0.15 q_ref = 75 kPa from 0.06 % (q 85 kPa).
  EXPECT_DOUBLE_EQ(m.modulus.eps1_from, 6e-4);
  EXPECT_NEAR(m.modulus.q_from_fraction, 85e3 / s.q_pk, 1e-9);
  EXPECT_DOUBLE_EQ(m.modulus.q_ref, s.q_pk);  // the peak lies within 1 %
  // q <= 0.3 q_ref = 150 kPa ends it at 0.1 % (q 145 kPa).
  EXPECT_NEAR(m.modulus.eps1_to, 1e-3, 1e-12);
  EXPECT_NEAR(m.modulus.q_to_fraction, 145e3 / s.q_pk, 1e-9);
  EXPECT_EQ(m.modulus.points, 5);
  EXPECT_EQ(m.modulus.note, ModulusNote::None);
  EXPECT_NEAR(m.modulus.turning_eps1, s.e_turn, 1e-12);
  // The rest of the reading does not depend on the window.
  EXPECT_NEAR(m.peak_deviator, s.q_pk, 1e-6 * s.q_pk);
  EXPECT_NEAR(m.characteristic_strain, s.e_turn, 1e-12);

  // The eps1 <= 0.5 % range takes in the transient and the dilation: nu past 0.5, flagged.
  const auto old = extract_macro(c, small_strain());
  EXPECT_EQ(old.modulus.window.rule, ModulusRule::SmallStrain);
  EXPECT_GT(old.poisson_ratio, 0.5);
  EXPECT_EQ(old.modulus.points, 51);
  EXPECT_NE(triax::poisson_note_text(old.poisson_ratio).find("the window dilates"),
            std::string::npos)
      << triax::poisson_note_text(old.poisson_ratio);
}

TEST(Macro, ElasticWindowStopsAtTheVolumetricTurningPoint) {
  const StiffStart s;
  ModulusWindow w = elastic();
  w.q_to = 0.9;  // the q bound alone would run into the dilation
  const auto m = extract_macro(s.curve(), w);
  EXPECT_NEAR(m.modulus.eps1_to, s.e_turn, 1e-12);
  EXPECT_EQ(m.modulus.points, 11);  // 0.06 % to 0.16 %
  EXPECT_NEAR(m.young_modulus, s.E, 1e-6 * s.E);
  EXPECT_NEAR(m.poisson_ratio, s.nu, 1e-9);
  // A curve that ends before 1 %: q_ref is its largest q, and the fit says so.
  auto rising = s.curve();
  rising.resize(60);  // ends at 0.59 %
  EXPECT_EQ(extract_macro(rising, elastic()).modulus.note, ModulusNote::ShortCurve);
  // Without a q bound the window starts at the transient's lowest q (0.02 %): its spike is
  // out, its plateau in, and E is off.
  w.q_from = 0;
  const auto t = extract_macro(s.curve(), w);
  EXPECT_DOUBLE_EQ(t.modulus.eps1_from, 2e-4);
  EXPECT_GT(std::abs(t.young_modulus - s.E), 0.02 * s.E);
}

TEST(Macro, ElasticWindowStartsAfterTheSpikeOfTheStartUp) {
  // As on the 10,648-sphere sample: q spikes to 0.24 q_ref at the first point, above
  // q_from q_ref, and falls back before the elastic rise.
  StiffStart s;
  s.transient[1] = 120e3;
  s.transient[2] = 100e3;
  s.transient[3] = 80e3;
  const auto m = extract_macro(s.curve(), elastic());
  EXPECT_DOUBLE_EQ(m.modulus.eps1_from, 6e-4);
  EXPECT_EQ(m.modulus.points, 5);
  EXPECT_NEAR(m.young_modulus, s.E, 1e-6 * s.E);
  EXPECT_NEAR(m.poisson_ratio, s.nu, 1e-9);
}

TEST(Macro, ElasticWindowWidenedOnACoarseCurveSaysSo) {
  StiffStart s;
  s.de = 1e-3;  // only q(0.1 %) = 145 kPa lies inside 0.15-0.3 q_ref
  const auto m = extract_macro(s.curve(), elastic());
  EXPECT_EQ(m.modulus.note, ModulusNote::Widened);
  EXPECT_EQ(m.modulus.points_in_rule, 1);
  EXPECT_EQ(m.modulus.points, 3);
  EXPECT_DOUBLE_EQ(m.modulus.eps1_from, 1e-3);
  EXPECT_DOUBLE_EQ(m.modulus.eps1_to, 3e-3);
  EXPECT_NE(triax::modulus_note_text(m.modulus).find("widened to 3"), std::string::npos)
      << triax::modulus_note_text(m.modulus);
  EXPECT_TRUE(std::isfinite(m.young_modulus));
}

TEST(Macro, ElasticWindowIsTheSameOnAShearStoppedAtOnePercent) {
  // The calibration's elastic levels stop at 1 %: they must read the window of the whole
  // test, though the peak (1.22 % here) lies beyond.
  StiffStart s;
  s.e_pk = 0.0122;
  s.q_pk = 560e3;
  const auto whole = s.curve();
  const std::vector<CurvePoint> stopped(whole.begin(), whole.begin() + 101);  // to 1.00 %
  const auto a = extract_macro(whole, elastic()), b = extract_macro(stopped, elastic());
  EXPECT_LT(a.modulus.q_ref, a.peak_deviator);  // q(1 %), not the peak
  EXPECT_EQ(a.modulus.q_ref, b.modulus.q_ref);
  EXPECT_EQ(a.young_modulus, b.young_modulus);
  EXPECT_EQ(a.poisson_ratio, b.poisson_ratio);
  EXPECT_EQ(a.modulus.points, b.modulus.points);
  EXPECT_EQ(b.modulus.note, ModulusNote::None);
  EXPECT_NEAR(a.poisson_ratio, s.nu, 1e-9);
}

TEST(Macro, PoissonNoteOnlyAtOrPastOneHalf) {
  EXPECT_EQ(triax::poisson_note_text(0.3), "");
  EXPECT_EQ(triax::poisson_note_text(0.4999), "");
  EXPECT_EQ(triax::poisson_note_text(std::numeric_limits<double>::quiet_NaN()), "");
  EXPECT_NE(triax::poisson_note_text(0.54).find("not a Poisson ratio"), std::string::npos);
  EXPECT_NE(triax::poisson_note_text(0.54).find("dilates"), std::string::npos);
  EXPECT_NE(triax::poisson_note_text(0.5).find("no volume change"), std::string::npos);
}

// The first point at which strength_window_closed says the strength is behind (the
// curve's size when it never does).
size_t first_closed(const std::vector<CurvePoint>& c, const triax::StrengthWindowRule& r = {}) {
  for (size_t n = 1; n <= c.size(); ++n)
    if (triax::strength_window_closed({c.begin(), c.begin() + long(n)}, r)) return n - 1;
  return c.size();
}

TEST(Macro, StrengthWindowClosesOncePeakAndDilatancyAreBehind) {
  // Peak at 3 %; dilatant slope d on [2.8 %, 6 %], halving linearly to 0 by 10 %: the last
  // window dilates at 0.8 d once its middle is 0.8 % past 6 %, i.e. at eps1 = 7.3 %.
  const Synthetic syn;
  const auto c = syn.curve();
  const size_t k = first_closed(c);
  ASSERT_LT(k, c.size());
  const double e = c[k].eps1;
  EXPECT_GE(e, 0.073 - 1e-9);  // not while the window dilates faster
  EXPECT_LE(e, 0.09 + 1e-9);   // the steepest window ends by 6 %: 3 % later at the latest
  // The curve up to there gives the whole curve's phi, psi, E, nu and peak, bit for bit.
  const std::vector<CurvePoint> cut(c.begin(), c.begin() + long(k) + 1);
  const auto whole = extract_macro(c), part = extract_macro(cut);
  EXPECT_EQ(part.peak_friction_deg, whole.peak_friction_deg);
  EXPECT_EQ(part.dilatancy_deg, whole.dilatancy_deg);
  EXPECT_EQ(part.young_modulus, whole.young_modulus);
  EXPECT_EQ(part.poisson_ratio, whole.poisson_ratio);
  EXPECT_EQ(part.axial_strain_at_peak, whole.axial_strain_at_peak);
  EXPECT_NEAR(part.dilatancy_deg, syn.psi_deg(), 1e-6);
}

TEST(Macro, StrengthWindowStaysOpenWhileTheSampleHardensOrDilatesAtItsSteepest) {
  Synthetic still_dilating;  // the steepest slope lasts to the end of the shear
  still_dilating.e_dil1 = 0.15;
  still_dilating.e_crit = 0.2;
  EXPECT_EQ(first_closed(still_dilating.curve()), still_dilating.curve().size());

  Synthetic hardening;  // q rises to the end: the peak is never behind
  auto c = hardening.curve();
  for (size_t i = 0; i < c.size(); ++i) {
    c[i].q = 1e5 * c[i].eps1 / (c[i].eps1 + 0.01) + 1e3;
    c[i].sigma1 = c[i].sigma3 + c[i].q;
  }
  EXPECT_EQ(first_closed(c), c.size());

  // The peak behind but q within 5 % of it (a flat plateau): still open.
  auto flat = Synthetic().curve();
  const double qp = Synthetic().q_peak();
  for (auto& p : flat)
    if (p.eps1 > 0.03) {
      p.q = qp * (1 - 0.04 * (p.eps1 - 0.03) / 0.12);
      p.sigma1 = p.sigma3 + p.q;
    }
  EXPECT_EQ(first_closed(flat), flat.size());
  triax::StrengthWindowRule loose;
  loose.q_drop = 0.01;  // the same curve closes once a 1 % drop is enough
  EXPECT_LT(first_closed(flat, loose), flat.size());
}

TEST(Envelope, RecoversExactFrictionAngle) {
  const double phi = 35.7 / kDeg, s = std::sin(phi);
  std::vector<MohrCircle> circles;
  for (double s3 : {100e3, 200e3, 300e3})
    circles.push_back({s3 * (1 + s) / (1 - s), s3});  // sigma1 at failure on the envelope
  const auto e = fit_envelope(circles);
  EXPECT_NEAR(e.friction_angle_deg, 35.7, 1e-9);
  EXPECT_NEAR(e.rms_misfit, 0.0, 1e-6);
}

TEST(Envelope, LeastSquaresOfCirclesWithDifferentAngles) {
  const double phis[] = {33.0, 36.0, 38.0}, s3s[] = {100e3, 200e3, 300e3};
  std::vector<MohrCircle> circles;
  for (int i = 0; i < 3; ++i) {
    const double s = std::sin(phis[i] / kDeg);
    circles.push_back({s3s[i] * (1 + s) / (1 - s), s3s[i]});
  }
  // Independent check: minimise sum (R - c sin phi)^2 by golden-section search over phi.
  const auto cost = [&](double ph) {
    double j = 0;
    for (const auto& m : circles) {
      const double c = (m.sigma1 + m.sigma3) / 2, r = (m.sigma1 - m.sigma3) / 2;
      j += (r - c * std::sin(ph)) * (r - c * std::sin(ph));
    }
    return j;
  };
  double a = 0, b = kPi / 2;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 200; ++it) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    if (cost(x1) < cost(x2))
      b = x2;
    else
      a = x1;
  }
  const double best = 0.5 * (a + b);
  const auto e = fit_envelope(circles);
  EXPECT_NEAR(e.friction_angle_deg, best * kDeg, 1e-6);
  EXPECT_GT(e.friction_angle_deg, 36.0);  // weighted towards the large (high sigma3) circles
  EXPECT_LT(e.friction_angle_deg, 38.0);
  EXPECT_NEAR(e.rms_misfit, std::sqrt(cost(best) / 3), 1e-6 * std::sqrt(cost(best) / 3));
  EXPECT_GT(e.rms_misfit, 1e3);  // clearly non-zero: circles do not share one tangent
}

TEST(Envelope, EmptyListIsNaN) {
  const auto e = fit_envelope({});
  EXPECT_TRUE(std::isnan(e.friction_angle_deg));
  EXPECT_TRUE(std::isnan(e.rms_misfit));
}

}  // namespace
