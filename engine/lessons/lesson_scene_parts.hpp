// The pieces the lessons build their pictures from (lesson_scene.hpp): a body's painted spot,
// the gravity arrow, a moment's curl, a floor, a value with its unit, a thinned path.
#pragma once
#include <string>
#include <vector>

#include "engine/lessons/lesson_scene.hpp"

namespace triax {

// "name = value unit" with `digits` significant digits ("Fn = 1000 N").
std::string scene_value(const std::string& name, double value, const std::string& unit,
                        int digits = 3);

// A spot on the surface of a sphere of radius R at `centre`, turned with its orientation.
LessonMarker body_spot(const Vec3& centre, const Quat& orientation, double radius);

// Gravity g (m/s^2, the full vector) drawn `length` long from `origin`.
LessonArrow gravity_arrow(const Vec3& origin, const Vec3& g, double length);

// A rolling moment (N m, the vector) at `origin` as a curl of `radius` whose sweep is
// 0.85 of a turn at the plastic cap m_pl (at least a tenth, so a small one still shows).
LessonArrow moment_arrow(const Vec3& origin, const Vec3& moment, double m_pl, double radius,
                         const std::string& name);

// A horizontal board or floor (the y = `y` plane) over [x0, x1] x [z0, z1].
LessonSurface floor_surface(double x0, double x1, double z0, double z1, double y,
                            const std::string& label);

// At most `n` points of `pts`, the first and the last kept.
std::vector<Vec3> thin_path(const std::vector<Vec3>& pts, size_t n);

}  // namespace triax
