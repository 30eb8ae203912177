// Fabric histograms (paper Figs. 8-9). All counts are raw numbers (not densities).
//
// - elevation ("elevation_deg", [0, 90]): asin(|n_y|) of each contact normal, the angle from
//   the x-z plane (y is the axial direction); 90 = aligned with the loading axis. For an
//   isotropic fabric the counts follow cos(elevation).
// - azimuth ("azimuth_deg", [0, 180)): atan2(n_z, n_x) folded by 180 deg because contact
//   normals are unoriented (n and -n are the same contact). Normals with no x-z component
//   (|n_x|, |n_z| ~ 0) have no azimuth and are left out, so this histogram may hold fewer
//   counts than the elevation one.
// - radius ("radius_m", [min r, max r]): particle radii. If all radii are equal the range is
//   widened by +-0.5 % (or +-0.5 m around 0) so the bins have a width.
// - normal_force ("normal_force_ratio", [0, max fn / mean fn]): fn / mean(fn) over the
//   contacts, uncapped so every contact is counted. With no contacts or mean fn == 0 the
//   range is [0, 1] with zero counts.
// Values on the upper edge go into the last bin. Zero-length normals are skipped. An empty
// snapshot gives the same ranges ([0, 0] for radius) with zero counts.
#include "engine/fabric.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace triax {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

Histogram make(std::string quantity, double lo, double hi, int bins) {
  Histogram h;
  h.quantity = std::move(quantity);
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(std::size_t(bins), 0.0);
  return h;
}

void add(Histogram& h, double v) {
  const int n = int(h.counts.size());
  const double w = (h.hi - h.lo) / n;
  if (!(w > 0) || !std::isfinite(v)) return;
  const int k = std::clamp(int(std::floor((v - h.lo) / w)), 0, n - 1);
  h.counts[std::size_t(k)] += 1;
}

}  // namespace

Fabric compute_fabric(const Snapshot& s, int bins) {
  if (bins < 1) throw std::invalid_argument("compute_fabric: bins must be >= 1");
  Fabric f;
  f.elevation = make("elevation_deg", 0, 90, bins);
  f.azimuth = make("azimuth_deg", 0, 180, bins);

  for (const auto& c : s.contacts) {
    const double len = c.normal.norm();
    if (!(len > 0)) continue;
    const Vec3 n = c.normal / len;
    add(f.elevation, std::asin(std::min(1.0, std::abs(n.y()))) * kDeg);
    if (std::hypot(n.x(), n.z()) < 1e-12) continue;  // along y: azimuth undefined
    double az = std::atan2(n.z(), n.x()) * kDeg;
    if (az < 0) az += 180;
    if (az >= 180) az -= 180;
    add(f.azimuth, az);
  }

  double rlo = 0, rhi = 0;
  if (!s.radii.empty()) {
    const auto [mn, mx] = std::minmax_element(s.radii.begin(), s.radii.end());
    rlo = *mn;
    rhi = *mx;
    if (!(rhi > rlo)) {
      const double pad = rlo != 0 ? 0.005 * std::abs(rlo) : 0.5;
      rlo -= pad;
      rhi += pad;
    }
  }
  f.radius = make("radius_m", rlo, rhi, bins);
  for (double r : s.radii) add(f.radius, r);

  double mean = 0, mx = 0;
  for (const auto& c : s.contacts) {
    mean += c.fn;
    mx = std::max(mx, c.fn);
  }
  if (!s.contacts.empty()) mean /= double(s.contacts.size());
  if (mean > 0) {
    f.normal_force = make("normal_force_ratio", 0, mx / mean, bins);
    for (const auto& c : s.contacts) add(f.normal_force, c.fn / mean);
  } else {
    f.normal_force = make("normal_force_ratio", 0, 1, bins);
  }
  return f;
}

}  // namespace triax
