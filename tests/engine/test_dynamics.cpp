// Conservation laws, damping, rolling resistance and blow-up detection of the integrator.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/error.hpp"
#include "engine/sample_generation.hpp"
#include "engine/state_hash.hpp"
#include "engine/world.hpp"

using namespace triax;

namespace {
Material undamped() {
  Material m;
  m.damping = 0;
  return m;
}

double linear_ke(const World& w) {
  double e = 0;
  for (uint32_t id = 0; id < w.particle_count(); ++id)
    e += 0.5 * w.mass(id) * w.velocity(id).squaredNorm();
  return e;
}

// A loose cloud of spheres with random velocities and spins, no walls.
World cloud(int n, uint64_t seed, const Material& m, double box = 1.0) {
  Rng rng(seed);
  SampleConfig sc;
  sc.count = n;
  sc.r_min = 0.05;
  sc.r_max = 0.1;
  sc.weibull_shape = 2;
  sc.weibull_scale = 0.07;
  const std::vector<double> radii = weibull_radii(sc, rng);
  const Packing pk = place_without_overlap(radii, Vec3::Zero(), Vec3::Constant(box), rng);
  World w(m);
  for (size_t k = 0; k < pk.centers.size(); ++k) {
    const uint32_t id = w.add_particle(pk.centers[k], pk.radii[k]);
    Vec3 v, om;
    for (int a = 0; a < 3; ++a) {
      v[a] = 2 * rng.uniform() - 1;
      om[a] = 20 * rng.uniform() - 10;
    }
    w.set_velocity(id, v, om);
  }
  return w;
}
}  // namespace

TEST(Energy, UndampedElasticCollisionConservesEnergy) {
  Material m = undamped();
  m.mu_deg = 0;  // head-on, frictionless: purely elastic
  m.beta = 0;
  World w(m);
  w.add_particle(Vec3(0, 0, 0), 0.1);
  w.add_particle(Vec3(0.25, 0.01, 0), 0.07);  // unequal radii, slightly off-centre
  w.set_velocity(0, Vec3(1, 0, 0), Vec3::Zero());
  w.set_velocity(1, Vec3(-0.5, 0, 0), Vec3::Zero());
  // isolated spheres: the estimate uses one contact with a like sphere
  const double dt_crit = w.critical_time_step();
  w.set_dt(0.1 * dt_crit);
  const double e0 = linear_ke(w);
  const Vec3 p0 = w.mass(0) * w.velocity(0) + w.mass(1) * w.velocity(1);
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    w.step();
    if (w.observables().contacts > 0) touched = true;
    if (touched && w.observables().contacts == 0) break;
  }
  ASSERT_TRUE(touched);
  EXPECT_EQ(w.observables().contacts, 0);
  EXPECT_NEAR(linear_ke(w) / e0, 1.0, 1e-3);
  const Vec3 p1 = w.mass(0) * w.velocity(0) + w.mass(1) * w.velocity(1);
  EXPECT_NEAR((p1 - p0).norm() / p0.norm(), 0.0, 1e-12);
}

TEST(Momentum, IsolatedClusterConservesLinearAndAngularMomentum) {
  World w = cloud(60, 7, undamped());
  w.step();
  w.set_dt(0.2 * w.critical_time_step());
  auto momenta = [&](Vec3& p, Vec3& l) {
    p.setZero();
    l.setZero();
    for (uint32_t id = 0; id < w.particle_count(); ++id) {
      const Vec3 mv = w.mass(id) * w.velocity(id);
      p += mv;
      l += w.position(id).cross(mv) + w.inertia(id) * w.angular_velocity(id);
    }
  };
  Vec3 p0, l0, p1, l1;
  momenta(p0, l0);
  int64_t contacts_seen = 0;
  for (int k = 0; k < 4000; ++k) {
    w.step();
    contacts_seen += w.observables().contacts;
  }
  momenta(p1, l1);
  ASSERT_GT(contacts_seen, 100);  // the spheres did collide (friction and rolling on)
  EXPECT_LT((p1 - p0).norm() / p0.norm(), 1e-10);
  EXPECT_LT((l1 - l0).norm() / l0.norm(), 1e-6);
}

// A box with no spheres yet (the studio before a sample exists) steps without touching any.
TEST(Walls, AnEmptyBoxSteps) {
  World w{Material{}};
  w.set_box(Vec3::Zero(), Vec3::Constant(1));
  w.walls()[3].velocity = -0.1;
  w.set_dt(1e-3);
  w.steps(3);
  EXPECT_EQ(w.step_count(), 3);
  EXPECT_NEAR(w.walls()[3].position, 1 - 3e-4, 1e-12);
  EXPECT_EQ(w.observables().contacts, 0);
}

// A sphere pressed on a floor while it slides and spins: a frictionless wall (the default)
// gives it Fn = Kn Un along the normal and nothing else; a rough one brakes the sliding.
TEST(Walls, FrictionlessFloorGivesOnlyTheNormalForce) {
  auto slide = [](double wall_mu_deg, Vec3& f, Vec3& t) {
    Material m = undamped();
    WallMaterial wm;
    wm.mu_deg = wall_mu_deg;
    World w(m, wm);
    const double r = 0.1, un = 2e-5;
    w.add_particle(Vec3(0, r - un, 0), r);
    w.set_box(Vec3(-100, 0, -100), Vec3(100, 100, 100));
    for (int k : {0, 1, 3, 4, 5}) w.walls()[k].active = false;
    w.set_dt(1e-7);
    w.set_velocity(0, Vec3(0.5, 0, 0.2), Vec3(3, -2, 1));
    w.step();
    f = w.particles().f[0];
    t = w.particles().t[0];
    // the wall is a sphere of the particle's own modulus and radius (eq. 6)
    const PairStiffness st = pair_stiffness(LawParameters::for_walls(m, wm), m.kn, m.kn,
                                            m.alpha * m.kn, m.alpha * m.kn, r, r);
    return st.kn * un;
  };
  Vec3 f, t;
  const double fn = slide(0, f, t);
  EXPECT_NEAR(f.y(), fn, 1e-9 * fn);
  EXPECT_EQ(f.x(), 0.0);
  EXPECT_EQ(f.z(), 0.0);
  EXPECT_EQ(t.norm(), 0.0);
  Vec3 fr, tr;
  slide(30, fr, tr);
  EXPECT_LT(fr.x(), 0.0);  // against the sliding (+x, and the spin's contact point)
  EXPECT_GT(tr.norm(), 0.0);
}

// A sphere rolling without slip on a rough floor: rolling resistance brakes it, without
// it the sphere keeps rolling.
TEST(RollingResistance, SphereRollingOnAWallSlowsDownOnlyWithIt) {
  auto roll = [](double beta) {
    Material m = undamped();
    m.beta = beta;
    WallMaterial wm;
    wm.mu_deg = 30;
    wm.rolling = true;
    World w(m, wm);
    const double r = 0.1;
    w.add_particle(Vec3(0, r - 1e-5, 0), r);
    w.set_box(Vec3(-100, 0, -100), Vec3(100, 100, 100));
    for (int k : {0, 1, 3, 4, 5}) w.walls()[k].active = false;
    w.set_gravity(Vec3(0, -9.81, 0));
    w.step();
    w.set_dt(0.2 * w.critical_time_step());
    // rest on the floor first
    Material settle = m;
    settle.damping = 0.7;
    w.set_material(settle);
    w.steps(20000);
    w.set_material(m);
    const double v0 = 1.0;
    w.set_velocity(0, Vec3(v0, 0, 0), Vec3(0, 0, -v0 / r));  // rolling without slip
    const int steps = static_cast<int>(0.5 / w.dt());
    w.steps(steps);
    return w.velocity(0).x() / v0;
  };
  const double with = roll(0.12), without = roll(0.0);
  EXPECT_GT(without, 0.99);
  // Braked close to rest (the elastic rolling spring may rock it slightly back).
  EXPECT_LT(std::abs(with), 0.1);
}

TEST(Damping, SmallPackingSettlesUnderGravity) {
  Material m;
  m.damping = 0.3;
  World w = cloud(150, 3, m);
  for (uint32_t id = 0; id < w.particle_count(); ++id)
    w.set_velocity(id, Vec3::Zero(), Vec3::Zero());
  w.set_box(Vec3(0, 0, 0), Vec3(1, 3, 1));
  w.set_gravity(Vec3(0, -9.81, 0));
  w.step();
  w.set_dt(0.5 * w.critical_time_step());
  double unb = 1;
  for (int chunk = 0; chunk < 400 && !(unb < 1e-3); ++chunk) {
    w.steps(500);
    unb = w.observables().unbalanced_ratio;
  }
  EXPECT_LT(unb, 1e-3);
  EXPECT_GT(w.observables().contacts, 150);  // a real packing, not a hovering cloud
}

TEST(BlowUp, TenTimesTheCriticalTimeStepIsDetected) {
  Material m;
  World w = cloud(150, 5, m);
  w.set_box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  w.step();
  w.set_dt(10 * w.critical_time_step());
  try {
    w.steps(100000);
    FAIL() << "a 10x time step went unnoticed";
  } catch (const SimulationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("step"), std::string::npos);
    EXPECT_NE(what.find("particle"), std::string::npos);
    EXPECT_NE(what.find("time step is too large"), std::string::npos);
    EXPECT_GE(e.particle(), 0);
    EXPECT_GT(e.step(), 0);
  }
}

TEST(Determinism, ThreadCountsAndInstructionSetsGiveBitwiseEqualStates) {
  // threads: for the first 300 steps, then for the rest; ring_span: 0 for the default.
  auto run = [](int threads, Isa isa, uint32_t ring_span = 0, int threads_later = 0) {
    Material m;
    World w = cloud(400, 11, m, 1.5);
    w.set_box(Vec3(0, 0, 0), Vec3(1.5, 1.5, 1.5));
    w.set_gravity(Vec3(0, -9.81, 0));
    w.set_threads(threads);
    w.set_isa(isa);
    if (ring_span) w.set_max_ring_span(ring_span);
    w.set_parallel_grain(1);        // split even this small sample across the threads
    w.walls()[3].velocity = -0.05;  // a moving wall squeezes the cloud
    w.scale_radii(1.25);            // overlaps: many contacts from the first step
    w.step();
    w.set_dt(0.5 * w.critical_time_step());
    w.steps(300);
    if (threads_later) w.set_threads(threads_later);
    w.steps(300);
    EXPECT_GT(w.observables().contacts, 0);
    return state_hash(w);
  };
  const uint64_t h1 = run(1, Isa::Baseline);
  EXPECT_EQ(h1, run(2, Isa::Baseline));
  EXPECT_EQ(h1, run(3, Isa::Baseline));
  // Most slots deferred (pairs more than 8 slots apart), and a change of thread count
  // between steps: the same sums in the same order.
  EXPECT_EQ(h1, run(1, Isa::Baseline, 8));
  EXPECT_EQ(h1, run(2, Isa::Baseline, 8));
  EXPECT_EQ(h1, run(1, Isa::Baseline, 0, 3));
  EXPECT_EQ(h1, run(2, Isa::Baseline, 0, 1));
  for (Isa isa : {Isa::V3, Isa::V4}) {
    if (!isa_supported(isa)) continue;
    EXPECT_EQ(h1, run(1, isa)) << isa_name(isa);
    EXPECT_EQ(h1, run(2, isa)) << isa_name(isa);
  }
}

TEST(NeighborList, HistorySurvivesRebuildsAndReordering) {
  auto run = [](bool rebuild_every_step) {
    Material m;
    World w = cloud(200, 13, m);
    w.set_box(Vec3(0, 0, 0), Vec3(1, 1, 1));
    w.set_gravity(Vec3(0, -9.81, 0));
    w.step();
    w.set_dt(0.5 * w.critical_time_step());
    for (int k = 0; k < 300; ++k) {
      if (rebuild_every_step) w.invalidate_neighbors();
      w.step();
    }
    return w.snapshot();
  };
  const Snapshot a = run(false), b = run(true);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  double worst = 0;
  for (size_t k = 0; k < a.positions.size(); ++k)
    worst = std::max(worst, (a.positions[k] - b.positions[k]).norm());
  EXPECT_LT(worst, 1e-9);  // only summation order may differ
  EXPECT_EQ(a.observables.contacts, b.observables.contacts);
}
