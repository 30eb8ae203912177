// The contact law sub-models against their analytic responses (paper eqs. 5-14, Fig. 4).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/contact_law.hpp"
#include "engine/world.hpp"

using namespace triax;

namespace {
Material table2() {
  return Material{};
}  // kn 9.6e8, alpha 0.04, mu 30, beta 0.12, eta 1

// Two spheres on the x axis, overlapping by `overlap`, at rest.
World pressed_pair(double ra, double rb, double overlap, const Material& m = table2()) {
  World w(m);
  w.add_particle(Vec3(0, 0, 0), ra);
  w.add_particle(Vec3(ra + rb - overlap, 0, 0), rb);
  w.set_dt(1e-9);
  return w;
}

ContactKinematics kinematics(const Vec3& n, double overlap) {
  ContactKinematics k;
  k.n = n;
  k.overlap = overlap;
  k.dus.setZero();
  k.dtheta.setZero();
  k.twist = 0;
  return k;
}
}  // namespace

TEST(NormalLaw, ForceIsKnTimesOverlapWithSeriesStiffness) {
  const double ra = 0.05, rb = 0.12, un = 1e-4;
  World w = pressed_pair(ra, rb, un);
  w.set_stiffness(0, 9.6e8, 0.04 * 9.6e8);
  w.set_stiffness(1, 4.0e8, 0.04 * 4.0e8);
  w.step();
  const double kn = (9.6e8 * 4.0e8 / (9.6e8 + 4.0e8)) * 0.5 * (ra + rb);  // eq. 6, paper reading
  ASSERT_EQ(w.observables().contacts, 1);
  EXPECT_NEAR(w.contacts().fn[0] / (kn * un), 1.0, 1e-12);
  // Newton's third law and the direction: A is pushed to -x, B to +x.
  EXPECT_NEAR(w.particles().f[w.slot_of_id()[0]].x(), -kn * un, 1e-12 * kn * un);
  EXPECT_NEAR(w.particles().f[w.slot_of_id()[1]].x(), kn * un, 1e-12 * kn * un);
}

TEST(NormalLaw, ModuliChangedBetweenStepsTakeEffectAtTheNextStep) {
  // One material first (the kernel's scalar path), then one particle's moduli changed.
  const double r = 0.1, un = 1e-4;
  World w = pressed_pair(r, r, un);
  w.step();
  const double fn_same = w.contacts().fn[0];
  EXPECT_NEAR(fn_same / (0.5 * 9.6e8 * r * un), 1.0, 1e-9);  // kn r / 2 for like spheres
  w.set_stiffness(1, 4.0e8, 0.04 * 4.0e8);
  w.step();
  const double kn = (9.6e8 * 4.0e8 / (9.6e8 + 4.0e8)) * r;
  const Vec3 d = w.particles().x[w.slot_of_id()[1]] - w.particles().x[w.slot_of_id()[0]];
  EXPECT_NEAR(w.contacts().fn[0] / (kn * (2 * r - d.norm())), 1.0, 1e-9);
  EXPECT_LT(w.contacts().fn[0], 0.8 * fn_same);
}

TEST(NormalLaw, FullReadingDoublesTheStiffness) {
  Material m = table2();
  m.stiffness_reading = StiffnessReading::Full;
  World w = pressed_pair(0.1, 0.1, 1e-4, m);
  w.step();
  EXPECT_NEAR(w.contacts().fn[0] / (9.6e8 * 0.1 * 1e-4), 1.0, 1e-10);  // Kn = kn r, equal kn
}

TEST(NormalLaw, SeparationGivesNoForceAndDropsHistory) {
  World w = pressed_pair(0.1, 0.1, 1e-4);
  w.set_velocity(1, Vec3::Zero(), Vec3::Zero());
  w.set_velocity(0, Vec3(0, 0, 1e-3), Vec3::Zero());  // shear the contact to build history
  w.set_dt(1e-6);
  w.steps(5);
  const double ft_before = w.contacts().ft[0].norm();
  ASSERT_GT(ft_before, 0.0);
  w.set_position(1, Vec3(0.2 + 1e-5, 0, 0));  // apart, but within the skin
  w.set_velocity(0, Vec3::Zero(), Vec3::Zero());
  w.step();
  EXPECT_EQ(w.observables().contacts, 0);
  EXPECT_EQ(w.contacts().fn[0], 0.0);
  EXPECT_EQ(w.contacts().ft[0].norm(), 0.0);
  EXPECT_EQ(w.particles().f[0].norm(), 0.0);
  w.set_position(1, Vec3(0.2 - 1e-4, 0, 0));  // touching again: fresh, no shear memory
  w.step();
  // One step's increment from the current relative motion, not the old shear force.
  EXPECT_LT(w.contacts().ft[0].norm(), 1e-3 * ft_before);
}

TEST(TangentialLaw, ElasticThenSlidingThenElasticUnloading) {
  const LawParameters p = LawParameters::from(table2());
  const PairStiffness s = pair_stiffness(p, 9.6e8, 9.6e8, 0.04 * 9.6e8, 0.04 * 9.6e8, 0.1, 0.1);
  ContactKinematics k = kinematics(Vec3::UnitX(), 1e-4);
  const double fn = s.kn * 1e-4, cap = fn * std::tan(30.0 * std::numbers::pi / 180);
  ContactHistory h;
  const double du = 2e-6;
  k.dus = Vec3(0, du, 0);
  double us = 0;
  bool slid = false;
  for (int step = 0; step < 2000; ++step) {
    const ContactOutcome o = evaluate_contact(p, s, k, h);
    us += du;
    if (s.ks * us < cap * (1 - 1e-9)) {
      EXPECT_FALSE(o.sliding);
      EXPECT_NEAR(h.ft.y(), s.ks * us, 1e-9 * cap);  // elastic: Ft = Ks Us
    } else if (s.ks * us > cap * (1 + 1e-9)) {
      EXPECT_TRUE(o.sliding);
      EXPECT_NEAR(h.ft.norm(), cap, 1e-9 * cap);  // at the Coulomb cap
      slid = true;
    }
    EXPECT_NEAR(h.ft.dot(k.n), 0.0, 1e-12 * cap);
  }
  ASSERT_TRUE(slid);
  // Unloading is elastic again: every reverse increment removes Ks dUs.
  k.dus = Vec3(0, -du, 0);
  for (int step = 1; step <= 100; ++step) {
    const ContactOutcome o = evaluate_contact(p, s, k, h);
    EXPECT_FALSE(o.sliding);
    EXPECT_NEAR(h.ft.y(), cap - s.ks * du * step, 1e-9 * cap);
  }
}

// Rotating the pair rigidly (both spheres with the same angular velocity, no relative
// motion) must carry the shear force with the contact plane, unchanged in size.
TEST(TangentialLaw, FrameIndifferenceUnderRigidRotation) {
  const LawParameters p = LawParameters::from(table2());
  const PairStiffness s = pair_stiffness(p, 9.6e8, 9.6e8, 0.04 * 9.6e8, 0.04 * 9.6e8, 0.1, 0.1);
  for (const Vec3& axis : {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0.6, 0.0, 0.8)}) {
    ContactHistory h;
    h.ft = Vec3(0, 1000, 0);
    h.theta = Vec3(0, 0, 1e-4);
    const Vec3 n0 = Vec3::UnitX();
    const int steps = 4000;
    const double total = std::numbers::pi / 2, dphi = total / steps;
    for (int k = 1; k <= steps; ++k) {
      const Eigen::AngleAxisd rot(k * dphi, axis);
      ContactKinematics kin = kinematics(rot * n0, 1e-4);
      kin.twist = dphi * axis.dot(kin.n);  // 0.5 dt (wA + wB) . n with wA = wB
      evaluate_contact(p, s, kin, h);
    }
    const Eigen::AngleAxisd rot(total, axis);
    const Vec3 expect_ft = rot * Vec3(0, 1000, 0);
    const Vec3 expect_th = rot * Vec3(0, 0, 1e-4);
    EXPECT_NEAR((h.ft - expect_ft).norm() / 1000, 0.0, 2e-3) << axis.transpose();
    EXPECT_NEAR(h.ft.norm(), 1000, 1e-9);
    EXPECT_NEAR(h.ft.dot(rot * n0), 0.0, 1e-9);
    EXPECT_NEAR((h.theta - expect_th).norm() / 1e-4, 0.0, 2e-3) << axis.transpose();
  }
}

TEST(RollingLaw, ElasticPlasticLoopOfFig4c) {
  const LawParameters p = LawParameters::from(table2());
  const PairStiffness s = pair_stiffness(p, 9.6e8, 9.6e8, 0.04 * 9.6e8, 0.04 * 9.6e8, 0.08, 0.12);
  EXPECT_NEAR(s.kr, 0.12 * s.ks * 0.1 * 0.1, 1e-12 * s.kr);  // eq. 9 with the mean radius
  ContactKinematics k = kinematics(Vec3::UnitX(), 2e-5);
  const double fn = s.kn * 2e-5, m_pl = 1.0 * 0.1 * fn;  // eq. 10
  const double dth = 1e-4;
  ContactHistory h;
  double theta = 0;  // what an unlimited spring would see
  bool plastic_seen = false;
  auto step = [&](double d) {
    k.dtheta = Vec3(0, 0, d);
    const ContactOutcome o = evaluate_contact(p, s, k, h);
    return o;
  };
  // Loading: M = kr theta up to the plastic moment, then constant.
  for (int i = 0; i < 3000; ++i) {
    const ContactOutcome o = step(dth);
    theta += dth;
    const double m = o.moment_on_a.z();
    if (s.kr * theta < m_pl * (1 - 1e-9)) {
      EXPECT_NEAR(m, s.kr * theta, 1e-9 * m_pl);
      EXPECT_FALSE(o.rolling_plastic);
    } else {
      EXPECT_NEAR(m, m_pl, 1e-9 * m_pl);
      EXPECT_NEAR(h.theta.z(), m_pl / s.kr, 1e-12);  // eq. 14: theta reset to Mpl/kr
      plastic_seen = true;
    }
  }
  ASSERT_TRUE(plastic_seen);
  // Unloading: elastic with slope kr from the plateau, then plastic at -Mpl.
  double m_prev = m_pl;
  bool reverse_plastic = false;
  for (int i = 0; i < 8000; ++i) {
    const ContactOutcome o = step(-dth);
    const double m = o.moment_on_a.z();
    if (!o.rolling_plastic) {
      EXPECT_NEAR(m_prev - m, s.kr * dth, 1e-6 * s.kr * dth + 1e-12 * m_pl);
    } else {
      EXPECT_NEAR(m, -m_pl, 1e-9 * m_pl);
      reverse_plastic = true;
    }
    m_prev = m;
  }
  EXPECT_TRUE(reverse_plastic);
}

TEST(RollingLaw, NoMomentWithoutRollingStiffness) {
  Material m = table2();
  m.beta = 0;
  const LawParameters p = LawParameters::from(m);
  const PairStiffness s = pair_stiffness(p, 9.6e8, 9.6e8, 0.04 * 9.6e8, 0.04 * 9.6e8, 0.1, 0.1);
  ContactKinematics k = kinematics(Vec3::UnitX(), 1e-4);
  k.dtheta = Vec3(0, 1e-3, 0);
  ContactHistory h;
  for (int i = 0; i < 10; ++i) {
    const ContactOutcome o = evaluate_contact(p, s, k, h);
    EXPECT_EQ(o.moment_on_a.norm(), 0.0);
  }
}

TEST(RollingLaw, MomentIsOppositeOnTheTwoSpheresAndActsOnRotationsOnly) {
  World w = pressed_pair(0.1, 0.1, 1e-4);
  w.set_dt(1e-6);
  // Counter-rotation of equal spheres: the contact points move together (rolling).
  w.set_velocity(0, Vec3::Zero(), Vec3(0, 0, 1.0));
  w.set_velocity(1, Vec3::Zero(), Vec3(0, 0, -1.0));
  w.steps(3);
  const ContactStore& c = w.contacts();
  // Counter-rotating equal spheres roll without slip: no shear force, only a moment.
  EXPECT_LT(c.ft[0].norm(), 1e-9 * c.fn[0]);
  // one contact: the particles' torques are its two torques, the rolling moment on i
  // (no shear force, so no lever-arm torque) and its opposite on j
  const Vec3 ti = w.particles().t[c.i[0]], tj = w.particles().t[c.j[0]];
  const Snapshot snap = w.snapshot();
  ASSERT_EQ(snap.contacts.size(), 1u);
  EXPECT_GT(ti.norm(), 0.0);
  EXPECT_LT((ti - snap.contacts[0].moment).norm(), 1e-6 * ti.norm());
  EXPECT_NEAR((ti + tj).norm(), 0.0, 1e-12 * ti.norm());
  // Translational forces stay along the normal.
  EXPECT_NEAR(w.particles().f[c.i[0]].y(), 0.0, 1e-12 * c.fn[0]);
  EXPECT_NEAR(w.particles().f[c.j[0]].y(), 0.0, 1e-12 * c.fn[0]);
}
