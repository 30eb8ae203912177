// What the spheres are coloured by, and the per-sphere scalar each mode maps to colour.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/snapshot.hpp"

namespace triax::render {

enum class ColorMode {
  Radius,        // r (shown in mm)
  Displacement,  // |x - x_ref| since the reference snapshot (mm)
  Rotation,      // angle of q_ref^-1 q (degrees)
  Rolling,       // mean over the sphere's contacts of |M| / (eta r |Fn|), 1 = rolling-plastic
};

std::string_view to_string(ColorMode m);
std::optional<ColorMode> parse_color_mode(
    std::string_view s);  // "radius", ... ; nullopt if unknown
std::vector<std::string> color_mode_names();

// One value per sphere id, in the display unit of the mode (mm, degrees, ratio). Modes
// that need a reference give 0 where the reference is missing or has another sphere count.
std::vector<double> sphere_scalars(const Snapshot& s, const Snapshot* reference, ColorMode mode);

// Rotation angle (radians, in [0, pi]) of q_ref^-1 q.
double rotation_angle(const Quat& q_ref, const Quat& q);

}  // namespace triax::render
