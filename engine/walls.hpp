// Six axis-aligned rigid planar walls bounding the sample (order x-, x+, y-, y+, z-, z+).
// Each wall is position- or velocity-controlled by its owner (the triaxial driver's servo)
// and reports the total normal force the particles exert on it.
#pragma once
#include <array>
#include <cstdint>

#include "engine/vec.hpp"

namespace triax {

struct Wall {
  int axis = 0;         // 0 = x, 1 = y, 2 = z
  int side = 0;         // 0: min face (inward normal +e), 1: max face (inward normal -e)
  bool active = true;   // inactive walls touch nothing
  double position = 0;  // m, plane x[axis] = position
  double velocity = 0;  // m/s along +e_axis, applied every step
  // measured in the last step
  double force = 0;      // N, total normal force, compression positive
  double stiffness = 0;  // N/m, sum of the normal stiffness of its contacts
  int64_t contacts = 0;
  double inward() const { return side == 0 ? 1.0 : -1.0; }
};

struct WallSet {
  std::array<Wall, 6> w;
  WallSet() {
    for (int k = 0; k < 6; ++k) {
      w[k].axis = k / 2;
      w[k].side = k % 2;
    }
  }
  Wall& operator[](int k) { return w[k]; }
  const Wall& operator[](int k) const { return w[k]; }
  // Distance between the two walls of an axis (m).
  double length(int axis) const { return w[2 * axis + 1].position - w[2 * axis].position; }
  // Current area of the faces normal to `axis` (m^2).
  double area(int axis) const { return length((axis + 1) % 3) * length((axis + 2) % 3); }
  double volume() const { return length(0) * length(1) * length(2); }
  double stress(int k) const { return w[k].force / area(w[k].axis); }
  void set_box(const Vec3& lo, const Vec3& hi) {
    for (int a = 0; a < 3; ++a) {
      w[2 * a].position = lo[a];
      w[2 * a + 1].position = hi[a];
    }
  }
};

}  // namespace triax
