// Small vector aliases shared by the engine. Eigen fixed-size types, SI units.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace triax {
using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
}  // namespace triax
