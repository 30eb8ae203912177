#include "engine/lessons/lesson_ball.hpp"

#include <algorithm>
#include <cmath>

namespace triax {

FloorBall make_floor_ball(const Material& m, const WallMaterial& wm, double radius,
                          const Vec3& gravity, double x0, double z0, double x1, double dt_safety) {
  FloorBall b;
  b.world = std::make_unique<World>(m, wm);
  World& w = *b.world;
  b.radius = radius;
  b.wall = pair_stiffness(LawParameters::for_walls(m, wm), m.kn, m.kn, m.alpha * m.kn,
                          m.alpha * m.kn, radius, radius);
  b.id = w.add_particle(Vec3(x0, radius, z0), radius);
  b.mass = w.mass(b.id);
  b.inertia = w.inertia(b.id);
  b.d0 = radius - b.mass * std::max(0.0, -gravity.y()) / b.wall.kn;
  w.set_position(b.id, Vec3(x0, b.d0, z0));
  // A box for the picture; only the floor (y-) touches anything.
  w.set_box(Vec3(x0 - 4 * radius, 0, z0 - 4 * radius),
            Vec3(std::max(x0, x1) + 4 * radius, 4 * radius, z0 + 4 * radius));
  for (int k = 0; k < 6; ++k) w.walls()[k].active = k == 2;
  w.set_gravity(gravity);
  w.set_threads(1);
  w.set_dt(dt_safety * w.critical_time_step());
  return b;
}

FloorBall::Contact FloorBall::floor_contact() const {
  Contact c;
  const WallContacts& wc = world->wall_contact_list();
  for (size_t e = 0; e < wc.size(); ++e) {
    if (wc.wall[e] != 2 || !(wc.flags[e] & kTouching)) continue;
    c.touching = true;
    c.plastic = wc.flags[e] & kRollingPlastic;
    c.sliding = wc.flags[e] & kSliding;
    c.fn = wc.fn[e];
    c.moment = wall.kr * wc.theta[e].norm();
    c.moment_on_ball = wall.kr * wc.theta[e];  // M = kr theta_r on the particle (world.cpp)
    const double m_pl = world->material().eta * wall.r_mean * c.fn;
    c.ratio = m_pl > 0 ? c.moment / m_pl : 0.0;
  }
  return c;
}

}  // namespace triax
