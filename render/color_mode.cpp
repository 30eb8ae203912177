#include "render/color_mode.hpp"

#include <algorithm>
#include <cmath>

namespace triax::render {

std::string_view to_string(ColorMode m) {
  switch (m) {
    case ColorMode::Displacement:
      return "displacement";
    case ColorMode::Rotation:
      return "rotation";
    case ColorMode::Rolling:
      return "rolling";
    case ColorMode::Radius:
      break;
  }
  return "radius";
}

std::optional<ColorMode> parse_color_mode(std::string_view s) {
  for (ColorMode m :
       {ColorMode::Radius, ColorMode::Displacement, ColorMode::Rotation, ColorMode::Rolling}) {
    if (s == to_string(m)) return m;
  }
  return std::nullopt;
}

std::vector<std::string> color_mode_names() {
  return {"radius", "displacement", "rotation", "rolling"};
}

double rotation_angle(const Quat& q_ref, const Quat& q) {
  const Quat d = q_ref.conjugate() * q;  // unit quaternions: inverse == conjugate
  // |w| picks the shorter of the two equivalent rotations (q and -q).
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

std::vector<double> sphere_scalars(const Snapshot& s, const Snapshot* ref, ColorMode mode) {
  const size_t n = s.positions.size();
  std::vector<double> out(n, 0.0);
  switch (mode) {
    case ColorMode::Radius:
      for (size_t i = 0; i < n && i < s.radii.size(); ++i) out[i] = s.radii[i] * 1e3;
      break;
    case ColorMode::Displacement:
      if (ref && ref->positions.size() == n) {
        for (size_t i = 0; i < n; ++i) out[i] = (s.positions[i] - ref->positions[i]).norm() * 1e3;
      }
      break;
    case ColorMode::Rotation:
      if (ref && ref->orientations.size() == n && s.orientations.size() == n) {
        for (size_t i = 0; i < n; ++i) {
          out[i] = rotation_angle(ref->orientations[i], s.orientations[i]) * 180.0 / M_PI;
        }
      }
      break;
    case ColorMode::Rolling: {
      // Each contact counts for both its spheres; spheres without contacts stay at 0.
      std::vector<int> count(n, 0);
      for (const SnapshotContact& c : s.contacts) {
        if (c.a >= n || c.b >= n) continue;
        const double r = std::clamp(c.rolling_ratio, 0.0, 1.0);
        out[c.a] += r;
        out[c.b] += r;
        ++count[c.a];
        ++count[c.b];
      }
      for (size_t i = 0; i < n; ++i) {
        if (count[i] > 0) out[i] /= count[i];
      }
      break;
    }
  }
  return out;
}

}  // namespace triax::render
