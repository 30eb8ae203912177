// Kinematic particles (World::set_kinematic): the imposed motion the lessons drive a ball
// or a floor with, kept under contact, gravity and a change of material.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/world.hpp"

namespace triax {
namespace {

TEST(Kinematic, KeepsItsImposedMotionUnderContactAndGravity) {
  Material m;
  m.damping = 0;
  World w(m);
  const uint32_t a = w.add_particle(Vec3(0, 0, 0), 0.1);
  const uint32_t b = w.add_particle(Vec3(0.195, 0, 0), 0.1);  // overlapping: pushed apart
  w.set_gravity(Vec3(0, -9.81, 0));
  w.set_kinematic(a, Vec3(0.01, 0, 0), Vec3(0, 0, 2.0));
  w.set_dt(0.1 * w.critical_time_step());
  w.steps(200);
  EXPECT_TRUE(w.is_kinematic(a));
  EXPECT_FALSE(w.is_kinematic(b));
  EXPECT_EQ(w.velocity(a), Vec3(0.01, 0, 0));
  EXPECT_EQ(w.angular_velocity(a), Vec3(0, 0, 2.0));
  EXPECT_NEAR(w.position(a).x(), 200 * w.dt() * 0.01, 1e-12);
  EXPECT_GT(w.velocity(b).x(), 0.01);  // the contact acts on the free one
  EXPECT_LT(w.velocity(b).y(), 0.0);   // and gravity
  EXPECT_TRUE(std::isfinite(w.kinetic_energy()));
  EXPECT_TRUE(std::isfinite(w.observables().unbalanced_ratio));
  // A change of density keeps it kinematic.
  Material heavy = m;
  heavy.density = 5000;
  w.set_material(heavy);
  w.step();
  EXPECT_EQ(w.velocity(a), Vec3(0.01, 0, 0));
}

}  // namespace
}  // namespace triax
