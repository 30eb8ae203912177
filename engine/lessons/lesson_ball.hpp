// A sphere on a floor (the y- wall, the only active one; y is up as in the renderer) under gravity:
// the scene of the rolling-ball and incline lessons. Placed at the static overlap of its weight's
// normal component, so it starts without a normal oscillation (the law has no normal damping).
#pragma once
#include <memory>

#include "engine/contact_law.hpp"
#include "engine/world.hpp"

namespace triax {

struct FloorBall {
  std::unique_ptr<World> world;
  uint32_t id = 0;
  double radius = 0, mass = 0, inertia = 0;
  PairStiffness wall;  // the sphere-wall pair (eqs. 2, 6, 9 with a like sphere)
  double d0 = 0;       // centre height at rest: R - m g_n / Kn

  // State of its floor contact in the last step.
  struct Contact {
    bool touching = false, plastic = false, sliding = false;
    double fn = 0, moment = 0, ratio = 0;  // |M| (N m), |M| / (eta R |Fn|)
    Vec3 moment_on_ball = Vec3::Zero();    // the rolling moment vector (N m), for the picture
  };
  Contact floor_contact() const;
};

// gravity: the full vector (tilted for an incline; the floor normal is +y). The ball sits at
// (x0, d0, z0); the picture's box spans x in [x0 - 4R, x1 + 4R]. dt_safety times
// the critical time step of the resting ball.
FloorBall make_floor_ball(const Material& m, const WallMaterial& wm, double radius,
                          const Vec3& gravity, double x0, double z0, double x1, double dt_safety);

}  // namespace triax
