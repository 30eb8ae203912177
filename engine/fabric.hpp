// Fabric statistics (paper Figs. 8-9): contact-normal orientation, particle sizes and
// normal-force distribution, as histograms.
#pragma once
#include <string>
#include <vector>

#include "engine/snapshot.hpp"

namespace triax {

struct Histogram {
  std::string quantity;        // what the bins are of, with unit
  double lo = 0, hi = 0;       // bin edges span [lo, hi], equal widths
  std::vector<double> counts;  // one per bin
};

struct Fabric {
  Histogram elevation;     // angle of contact normals from the x-z plane (deg, 0..90)
  Histogram azimuth;       // angle of the normal's x-z projection (deg, 0..180)
  Histogram radius;        // particle radii (m), counts
  Histogram normal_force;  // fn / mean fn
};

Fabric compute_fabric(const Snapshot& s, int bins = 18);

}  // namespace triax
