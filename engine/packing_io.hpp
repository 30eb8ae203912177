// Text packings (shared/data format): '#' comments, one line
// "box xmin xmax ymin ymax zmin zmax" (m, walls' inner faces), then "x y z r" per sphere.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/vec.hpp"

namespace triax {

class PackingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Packing {
  Vec3 box_lo = Vec3::Zero(), box_hi = Vec3::Zero();
  std::vector<Vec3> centers;
  std::vector<double> radii;
};

// Throws PackingError naming the file and line for anything unreadable.
Packing read_packing(const std::string& path);
void write_packing(const std::string& path, const Packing& p, const std::string& comment);

}  // namespace triax
