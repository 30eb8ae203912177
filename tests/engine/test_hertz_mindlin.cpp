// The Hertz-Mindlin contact law against the elastic-sphere solutions: Hertz's normal force
// and contact duration, Mindlin's tangential stiffness, the Coulomb and rolling caps with
// the current stiffness, energy in an elastic impact, and determinism across threads.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/contact_law.hpp"
#include "engine/sample_generation.hpp"
#include "engine/state_hash.hpp"
#include "engine/triaxial_test.hpp"
#include "engine/world.hpp"

using namespace triax;

namespace {

constexpr double kE = 7.0e10, kNu = 0.25;  // quartz-like grains

Material hertz_mindlin(double damping = 0.3) {
  Material m;
  m.contact_law = ContactLaw::HertzMindlin;
  m.young = kE;
  m.poisson = kNu;
  m.damping = damping;
  return m;
}

// Effective moduli of two like grains, written from the textbook formulas (not from the
// code's per-particle moduli): 1/E* = 2 (1 - nu^2)/E, 1/G* = 2 (2 - nu)/G, G = E/(2(1+nu)).
double e_star() {
  return kE / (2 * (1 - kNu * kNu));
}
double g_star() {
  return kE / (4 * (2 - kNu) * (1 + kNu));
}
double hertz_force(double r_star, double overlap) {
  return 4.0 / 3.0 * e_star() * std::sqrt(r_star) * std::pow(overlap, 1.5);
}

World pressed_pair(double ra, double rb, double overlap, const Material& m) {
  World w(m);
  w.add_particle(Vec3(0, 0, 0), ra);
  w.add_particle(Vec3(ra + rb - overlap, 0, 0), rb);
  w.set_dt(1e-9);
  return w;
}

ContactKinematics at_rest(double overlap) {
  ContactKinematics k;
  k.n = Vec3::UnitX();
  k.overlap = overlap;
  k.dus.setZero();
  k.dtheta.setZero();
  k.twist = 0;
  k.dovl = 0;
  return k;
}

PairStiffness like_pair(const LawParameters& p, double ra, double rb, double overlap) {
  const ParticleModuli pm = particle_moduli(hertz_mindlin());
  return contact_stiffness(p, pm.kn, pm.kn, pm.ks, pm.ks, ra, rb, overlap);
}

}  // namespace

TEST(HertzMindlin, ParticleModuliCombineToTheEffectiveModuli) {
  const ParticleModuli pm = particle_moduli(hertz_mindlin());
  EXPECT_NEAR(in_series(pm.kn, pm.kn) / e_star(), 1.0, 1e-15);
  EXPECT_NEAR(in_series(pm.ks, pm.ks) / g_star(), 1.0, 1e-15);
  // The linear law keeps kn and ks = alpha kn.
  const ParticleModuli lin = particle_moduli(Material{});
  EXPECT_EQ(lin.kn, 9.6e8);
  EXPECT_EQ(lin.ks, 0.04 * 9.6e8);
}

TEST(HertzMindlin, NormalForceIsHertzsThroughTheForcePass) {
  const double ra = 0.05, rb = 0.12, r_star = ra * rb / (ra + rb);
  for (double rel : {1e-5, 1e-4, 1e-3, 1e-2}) {
    const double un = rel * r_star;
    World w = pressed_pair(ra, rb, un, hertz_mindlin());
    // the overlap the positions hold (a small one loses digits to the positions' rounding)
    const double held = ra + rb - (w.position(1) - w.position(0)).norm();
    ASSERT_NEAR(held / un, 1.0, 1e-9);
    w.step();
    ASSERT_EQ(w.observables().contacts, 1);
    const double fn = hertz_force(r_star, held);
    EXPECT_NEAR(w.contacts().fn[0] / fn, 1.0, 1e-12) << rel;
    EXPECT_NEAR(w.particles().f[w.slot_of_id()[1]].x() / fn, 1.0, 1e-12);
    EXPECT_NEAR(w.particles().f[w.slot_of_id()[0]].x() / -fn, 1.0, 1e-12);
  }
  // Fn ~ Un^3/2: ten times the overlap, 10^1.5 times the force.
  World a = pressed_pair(ra, rb, 1e-5, hertz_mindlin()),
        b = pressed_pair(ra, rb, 1e-4, hertz_mindlin());
  a.step();
  b.step();
  EXPECT_NEAR(b.contacts().fn[0] / a.contacts().fn[0], std::pow(10.0, 1.5), 1e-10);
}

TEST(HertzMindlin, WallIsAFlatOfTheGrainMaterial) {
  const double r = 0.08, un = 2e-5;
  World w(hertz_mindlin());
  w.add_particle(Vec3(0.5, r - un, 0.5), r);
  w.set_box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  w.set_dt(1e-9);
  w.step();
  // R* = r (flat), E* of two like grains; frictionless walls: the normal force only.
  const Vec3 f = w.particles().f[0];
  EXPECT_NEAR(f.y() / hertz_force(r, un), 1.0, 1e-12);
  EXPECT_NEAR(w.walls()[2].force / hertz_force(r, un), 1.0, 1e-12);
  // The servo sees the tangent stiffness dFn/dUn = 2 E* sqrt(R* Un).
  EXPECT_NEAR(w.walls()[2].stiffness / (2 * e_star() * std::sqrt(r * un)), 1.0, 1e-12);
}

TEST(HertzMindlin, TangentialStiffnessIsMindlinsThenTheCoulombCap) {
  const LawParameters p = LawParameters::from(hertz_mindlin());
  const double ra = 0.06, rb = 0.1, r_star = ra * rb / (ra + rb), un = 5e-5;
  const PairStiffness s = like_pair(p, ra, rb, un);
  const double a = std::sqrt(r_star * un);
  EXPECT_NEAR(s.ks / (8 * g_star() * a), 1.0, 1e-14);
  EXPECT_NEAR(s.kn / (2 * e_star() * a), 1.0, 1e-14);
  // Mindlin fixes Ks/Kn (tangent) through nu alone: 2 (1 - nu) / (2 - nu).
  EXPECT_NEAR(s.ks / s.kn, 2 * (1 - kNu) / (2 - kNu), 1e-14);
  ContactKinematics k = at_rest(un);
  const double fn = hertz_force(r_star, un), cap = fn * std::tan(30.0 * std::numbers::pi / 180);
  const double du = 2e-8;
  k.dus = Vec3(0, 0, du);
  ContactHistory h;
  double us = 0;
  bool slid = false;
  for (int step = 0; step < 3000; ++step) {
    const ContactOutcome o = evaluate_contact(p, s, k, h);
    us += du;
    EXPECT_NEAR(o.fn / fn, 1.0, 1e-12);
    if (8 * g_star() * a * us < cap * (1 - 1e-9)) {
      EXPECT_FALSE(o.sliding);
      EXPECT_NEAR(h.ft.z(), 8 * g_star() * a * us, 1e-9 * cap);
    } else if (8 * g_star() * a * us > cap * (1 + 1e-9)) {
      EXPECT_TRUE(o.sliding);
      EXPECT_NEAR(h.ft.norm(), cap, 1e-9 * cap);
      slid = true;
    }
  }
  EXPECT_TRUE(slid);
}

TEST(HertzMindlin, UnloadingShrinksTheShearForceWithTheStiffness) {
  // Load tangentially at Un0, then let the contact unload in steps at a fixed tangential
  // position: Ft / Ks (the elastic shear displacement) stays, so the stored energy
  // Ft^2 / (2 Ks) falls with the contact radius instead of growing. Reloading keeps Ft.
  const LawParameters p = LawParameters::from(hertz_mindlin());
  const double ra = 0.1, rb = 0.1, un0 = 1e-4;
  ContactHistory h;
  ContactKinematics k = at_rest(un0);
  k.dus = Vec3(0, 1e-7, 0);
  evaluate_contact(p, like_pair(p, ra, rb, un0), k, h);
  const double us0 = h.ft.y() / like_pair(p, ra, rb, un0).ks;
  ASSERT_NEAR(us0, 1e-7, 1e-18);
  k.dus.setZero();
  double un = un0;
  for (int step = 0; step < 50; ++step) {
    const double next = un * 0.98;
    k.overlap = next;
    k.dovl = next - un;
    evaluate_contact(p, like_pair(p, ra, rb, next), k, h);
    un = next;
  }
  const PairStiffness s = like_pair(p, ra, rb, un);
  EXPECT_NEAR(h.ft.y() / s.ks, us0, 1e-12 * us0);
  EXPECT_NEAR(h.ft.y() / (like_pair(p, ra, rb, un0).ks * us0), std::sqrt(un / un0), 1e-12);
  const double ft_unloaded = h.ft.y();
  k.overlap = un * 1.5;
  k.dovl = 0.5 * un;
  evaluate_contact(p, like_pair(p, ra, rb, un * 1.5), k, h);
  EXPECT_EQ(h.ft.y(), ft_unloaded);  // loading: no rescale, no increment without motion
}

TEST(HertzMindlin, SnapshotOfAPairThatJustSeparatedIsFinite) {
  // The force pass saw the pair touching; the step's integration moved it apart. The
  // snapshot's moment uses kr at the overlap now: none, not the square root of a negative.
  World w = pressed_pair(0.1, 0.1, 1e-7, hertz_mindlin());
  w.set_dt(1e-6);
  w.set_velocity(0, Vec3(-1, 0, 0), Vec3(0, 0, 5));
  w.set_velocity(1, Vec3(1, 0, 0), Vec3(0, 0, -5));
  w.step();
  ASSERT_LT(2 * 0.1 - (w.position(1) - w.position(0)).norm(), 0.0);
  const Snapshot snap = w.snapshot();
  ASSERT_EQ(snap.contacts.size(), 1u);
  EXPECT_TRUE(snap.contacts[0].moment.allFinite());
  EXPECT_TRUE(std::isfinite(snap.contacts[0].rolling_ratio));
}

TEST(HertzMindlin, RollingStiffnessFollowsTheCurrentKsAndCapsAtEtaRFn) {
  Material m = hertz_mindlin();
  m.beta = 0.12;
  m.eta = 0.8;
  const LawParameters p = LawParameters::from(m);
  const double ra = 0.08, rb = 0.12, r_mean = 0.1, un = 3e-5;
  const PairStiffness s = like_pair(p, ra, rb, un);
  EXPECT_NEAR(s.kr / (0.12 * s.ks * r_mean * r_mean), 1.0, 1e-14);
  // kr grows with the contact as Ks does: sqrt(Un).
  EXPECT_NEAR(like_pair(p, ra, rb, 4 * un).kr / s.kr, 2.0, 1e-12);
  const double fn = hertz_force(ra * rb / (ra + rb), un), m_pl = 0.8 * r_mean * fn;
  ContactKinematics k = at_rest(un);
  const double dth = 2e-6;
  k.dtheta = Vec3(0, 0, dth);
  ContactHistory h;
  double theta = 0;
  bool plastic = false;
  for (int i = 0; i < 4000; ++i) {
    const ContactOutcome o = evaluate_contact(p, s, k, h);
    theta += dth;
    if (s.kr * theta < m_pl * (1 - 1e-9)) {
      EXPECT_FALSE(o.rolling_plastic);
      EXPECT_NEAR(o.moment_on_a.z(), s.kr * theta, 1e-9 * m_pl);
    } else {
      EXPECT_NEAR(o.moment_on_a.z(), m_pl, 1e-9 * m_pl);
      EXPECT_NEAR(h.theta.z(), m_pl / s.kr, 1e-12 * m_pl / s.kr);
      plastic = true;
    }
  }
  EXPECT_TRUE(plastic);
}

namespace {

// Head-on impact of two spheres (or a sphere on the floor), frictionless and undamped.
struct Impact {
  double duration = 0, max_overlap = 0, restitution = 0, energy_drift = 0;
};

Impact head_on(double ra, double rb, double v_rel, bool wall) {
  Material m = hertz_mindlin(0.0);
  m.mu_deg = 0;
  m.beta = 0;
  World w(m);
  if (wall) {
    w.add_particle(Vec3(0.5, ra + 1e-6, 0.5), ra);
    w.set_box(Vec3(0, 0, 0), Vec3(1, 1, 1));
    w.set_velocity(0, Vec3(0, -v_rel, 0), Vec3::Zero());
  } else {
    w.add_particle(Vec3(0, 0, 0), ra);
    w.add_particle(Vec3(ra + rb + 1e-6, 0, 0), rb);
    w.set_velocity(0, Vec3(0.6 * v_rel, 0, 0), Vec3::Zero());
    w.set_velocity(1, Vec3(-0.4 * v_rel, 0, 0), Vec3::Zero());
  }
  auto ke = [&] {
    double e = 0;
    for (uint32_t id = 0; id < w.particle_count(); ++id)
      e += 0.5 * w.mass(id) * w.velocity(id).squaredNorm();
    return e;
  };
  const double r_star = wall ? ra : ra * rb / (ra + rb);
  const double m_star = wall ? w.mass(0) : w.mass(0) * w.mass(1) / (w.mass(0) + w.mass(1));
  // Hertz: t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5); a few thousand steps per contact.
  const double tc = 2.87 * std::pow(m_star * m_star / (r_star * e_star() * e_star() * v_rel), 0.2);
  w.set_dt(tc / 4000);
  const double e0 = ke();
  auto overlap = [&] {
    if (wall) return ra - w.position(0).y();
    return ra + rb - (w.position(1) - w.position(0)).norm();
  };
  Impact out;
  int64_t in_contact = 0;
  bool touched = false;
  double worst = 0;
  for (int k = 0; k < 200000; ++k) {
    w.step();
    const double un = overlap();
    const bool touching = un > 0;
    if (touching) {
      touched = true;
      ++in_contact;
      out.max_overlap = std::max(out.max_overlap, un);
      // kinetic + Hertz elastic energy 8/15 E* sqrt(R*) Un^5/2 (velocities half a step off)
      const double u = 8.0 / 15.0 * e_star() * std::sqrt(r_star) * std::pow(un, 2.5);
      worst = std::max(worst, std::abs(ke() + u - e0) / e0);
    } else if (touched) {
      break;
    }
  }
  out.duration = in_contact * w.dt();
  out.restitution = std::sqrt(ke() / e0);
  out.energy_drift = worst;
  // The coefficient to more figures: 2 (15/16)^(2/5) Int_0^1 (1 - x^(5/2))^(-1/2) dx.
  out.duration /= tc / 2.87 * 2.8682657;
  // Hertz's largest overlap: (15 m* v^2 / (16 E* sqrt(R*)))^(2/5).
  out.max_overlap /=
      std::pow(15 * m_star * v_rel * v_rel / (16 * e_star() * std::sqrt(r_star)), 0.4);
  return out;
}

}  // namespace

TEST(HertzMindlin, ElasticImpactConservesEnergyAndLastsHertzsTime) {
  for (bool wall : {false, true}) {
    const Impact i = head_on(0.1, 0.07, 0.5, wall);
    EXPECT_NEAR(i.restitution, 1.0, 1e-5) << (wall ? "wall" : "pair");
    EXPECT_LT(i.energy_drift, 2e-3) << (wall ? "wall" : "pair");
    EXPECT_NEAR(i.duration, 1.0, 2e-3) << (wall ? "wall" : "pair");
    EXPECT_NEAR(i.max_overlap, 1.0, 1e-3) << (wall ? "wall" : "pair");
  }
  // t_c ~ v^(-1/5): a faster impact is shorter, by Hertz's law.
  const Impact slow = head_on(0.1, 0.1, 0.1, false), fast = head_on(0.1, 0.1, 3.2, false);
  EXPECT_NEAR(slow.duration, 1.0, 2e-3);
  EXPECT_NEAR(fast.duration, 1.0, 2e-3);
}

TEST(HertzMindlin, CriticalTimeStepFollowsTheOverlap) {
  // One pair of like spheres: dt = sqrt(m / kn) with kn = 2 E* sqrt(R* 2 Un) at twice the
  // overlap; below the reference overlap it stays at the reference's.
  const double r = 0.1, r_star = 0.05;
  auto dt_at = [&](double un) {
    World w = pressed_pair(r, r, un, hertz_mindlin());
    w.step();
    return w.critical_time_step();
  };
  const double m = 2650.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double un = 1e-3 * r_star * 8;
  const double kn = 2 * e_star() * std::sqrt(r_star * 2 * un);
  const double ks = 8 * g_star() * std::sqrt(r_star * 2 * un);
  const double i = 0.4 * m * r * r;
  const double expect =
      std::min(std::sqrt(m / kn), std::sqrt(i / (ks * r * r + 0.12 * ks * r * r)));
  EXPECT_NEAR(dt_at(un) / expect, 1.0, 1e-9);
  EXPECT_NEAR(dt_at(4 * un) / dt_at(un), std::pow(0.25, 0.25), 1e-6);  // K ~ sqrt(Un)
  const double floor = dt_at(0.5 * World::kHertzReferenceOverlap * r_star);
  EXPECT_EQ(dt_at(0.1 * World::kHertzReferenceOverlap * r_star), floor);
  World lone(hertz_mindlin());
  lone.add_particle(Vec3::Zero(), r);
  // isolated: one like contact at the reference overlap
  EXPECT_NEAR(lone.critical_time_step() / floor, 1.0, 1e-12);
}

// Soft grains from a packing (overlaps near zero, the step on the reference overlap): walls
// closing at their speed limit pressed the first contacts past the bound within a few dozen
// steps, and 5 of these 6 tests blew up (steps 19-38) while the step was refreshed every 50.
// The step must stay within the bound of the current overlaps from the first step on.
TEST(HertzMindlin, SoftGrainsFromAPackingKeepTheStepWithinItsBound) {
  for (double young : {1.5e9, 3e9, 7e9})
    for (double sigma3 : {100e3, 300e3}) {
      TriaxConfig c;
      c.material.contact_law = ContactLaw::HertzMindlin;
      c.material.young = young;
      c.material.poisson = 0.2;
      c.sample.packing_file =
          std::string(TRIAX_ASSETS_DIR) + "/../tests/cli/data/tiny_packing_300.txt";
      c.test.sigma3 = sigma3;
      c.test.threads = 1;
      TriaxialTest t(c);
      while (t.stage() == Stage::Generation) t.advance(1000);
      double worst = 0;
      for (int k = 0; k < 200 && t.stage() == Stage::Isotropic; ++k) {
        ASSERT_NO_THROW(t.advance(1)) << "E " << young << " sigma3 " << sigma3 << " step " << k;
        worst = std::max(worst, t.world().dt() / t.world().critical_time_step());
      }
      while (t.stage() == Stage::Isotropic && t.advance(1000)) {
      }
      EXPECT_EQ(t.stage(), Stage::Shear)
          << "E " << young << " sigma3 " << sigma3 << ": " << t.progress().message;
      EXPECT_LT(worst, 1.0) << "E " << young << " sigma3 " << sigma3;
    }
}

TEST(HertzMindlin, ThreadCountsAndInstructionSetsGiveBitwiseEqualStates) {
  auto run = [](int threads, Isa isa) {
    Material m = hertz_mindlin();
    m.mu_deg = 30;
    Rng rng(11);
    SampleConfig sc;
    sc.count = 400;
    sc.r_min = 0.05;
    sc.r_max = 0.1;
    sc.weibull_shape = 2;
    sc.weibull_scale = 0.07;
    const std::vector<double> radii = weibull_radii(sc, rng);
    const Packing pk = place_without_overlap(radii, Vec3::Zero(), Vec3::Constant(1.5), rng);
    World w(m, WallMaterial{20.0, true});  // rough walls with rolling: every wall sub-model
    for (size_t k = 0; k < pk.centers.size(); ++k) {
      const uint32_t id = w.add_particle(pk.centers[k], pk.radii[k]);
      w.set_velocity(id, Vec3(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5),
                     Vec3(rng.uniform() - 0.5, 0, rng.uniform() - 0.5) * 10);
    }
    w.set_box(Vec3(0, 0, 0), Vec3(1.5, 1.5, 1.5));
    w.set_gravity(Vec3(0, -9.81, 0));
    w.set_threads(threads);
    w.set_isa(isa);
    w.set_parallel_grain(1);
    w.walls()[3].velocity = -0.05;
    w.scale_radii(1.25);
    w.step();
    for (int k = 0; k < 4; ++k) {  // the time step follows the overlaps, as in a test
      w.set_dt(0.5 * w.critical_time_step());
      w.steps(30);
    }
    EXPECT_GT(w.observables().contacts, 30);
    EXPECT_GT(w.observables().sliding, 0);
    return state_hash(w);
  };
  const uint64_t h1 = run(1, Isa::Baseline);
  EXPECT_EQ(h1, run(2, Isa::Baseline));
  EXPECT_EQ(h1, run(3, Isa::Baseline));
  if (best_isa() != Isa::Baseline) {
    EXPECT_EQ(h1, run(2, best_isa())) << isa_name(best_isa());
  }
}
