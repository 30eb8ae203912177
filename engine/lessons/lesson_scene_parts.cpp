#include "engine/lessons/lesson_scene_parts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace triax {

std::string scene_value(const std::string& name, double value, const std::string& unit,
                        int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, value);
  std::string s = name.empty() ? buf : name + " = " + buf;
  if (!unit.empty()) s += " " + unit;
  return s;
}

LessonMarker body_spot(const Vec3& centre, const Quat& orientation, double radius) {
  LessonMarker m;
  // Painted where the body's own +y points: on top at the start.
  m.centre = centre + 0.82 * radius * (orientation * Vec3::UnitY());
  m.radius = 0.28 * radius;
  m.color = kSceneMarker;
  return m;
}

LessonArrow gravity_arrow(const Vec3& origin, const Vec3& g, double length) {
  LessonArrow a;
  a.origin = origin;
  const double n = g.norm();
  a.vector = n > 0 ? Vec3(g / n * length) : Vec3(Vec3::Zero());
  a.value = n;
  a.unit = "m/s^2";
  a.label = scene_value("g", n, "m/s^2");
  a.color = kSceneGravity;
  a.role = SceneRole::Gravity;
  return a;
}

LessonArrow moment_arrow(const Vec3& origin, const Vec3& moment, double m_pl, double radius,
                         const std::string& name) {
  LessonArrow a;
  a.origin = origin;
  const double m = moment.norm();
  a.vector = m > 0 ? Vec3(moment / m) : Vec3(Vec3::UnitZ());
  a.value = m;
  a.unit = "N m";
  a.curl = true;
  a.curl_radius = radius;
  a.curl_fraction = std::clamp(m_pl > 0 ? 0.85 * m / m_pl : 0.0, 0.1, 0.85);
  char ratio[48];
  std::snprintf(ratio, sizeof ratio, " (%.0f %% of Mpl)", m_pl > 0 ? 100 * m / m_pl : 0.0);
  a.label = scene_value(name, m, "N m") + ratio;
  a.color = kSceneMoment;
  a.role = SceneRole::Moment;
  return a;
}

LessonSurface floor_surface(double x0, double x1, double z0, double z1, double y,
                            const std::string& label) {
  LessonSurface s;
  s.centre = Vec3(0.5 * (x0 + x1), y, 0.5 * (z0 + z1));
  // u x v = +y: the lit side is up.
  s.u = Vec3(0, 0, 0.5 * (z1 - z0));
  s.v = Vec3(0.5 * (x1 - x0), 0, 0);
  s.color = kSceneBoard;
  s.role = SceneRole::Board;
  s.label = label;
  return s;
}

std::vector<Vec3> thin_path(const std::vector<Vec3>& pts, size_t n) {
  if (pts.size() <= n || n < 2) return pts;
  std::vector<Vec3> out;
  out.reserve(n);
  for (size_t k = 0; k < n; ++k) out.push_back(pts[k * (pts.size() - 1) / (n - 1)]);
  return out;
}

}  // namespace triax
