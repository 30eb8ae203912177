// What is read off a World without stepping it: memory use, energies and volumes, the
// observables of a snapshot and the snapshot itself.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/world.hpp"

namespace triax {

namespace {
template <class T>
size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
}  // namespace

MemoryUse World::memory_use() const {
  MemoryUse m;
  m.particles = bytes(p_.x) + bytes(p_.v) + bytes(p_.w) + bytes(p_.f) + bytes(p_.t) + bytes(p_.q) +
                bytes(p_.r) + bytes(p_.inv_m) + bytes(p_.inv_i) + bytes(p_.kn) + bytes(p_.ks) +
                bytes(p_.id) + bytes(p_.x_rebuild) + bytes(slot_of_id_) + bytes(c_.row) +
                bytes(c_.deferred) + bytes(c_.side_start) + bytes(c_.side_row);
  for (const PassScratch& ps : scratch_) m.particles += bytes(ps.ring) + bytes(ps.row_sum);
  m.contacts = bytes(c_.i) + bytes(c_.j) + bytes(c_.ft) + bytes(c_.theta) + bytes(c_.fn) +
               bytes(c_.flags) + bytes(c_.at_j) + bytes(c_.side) + bytes(c_.spare_ft) +
               bytes(c_.spare_theta);
  m.walls = bytes(wc_.slot) + bytes(wc_.wall) + bytes(wc_.ft) + bytes(wc_.theta) + bytes(wc_.fn) +
            bytes(wc_.kn) + bytes(wc_.flags) + bytes(wc_.start);
  m.grid = search_.memory_bytes();
  return m;
}

double World::kinetic_energy() const {
  double e = 0;
  for (size_t s = 0; s < p_.size(); ++s)
    if (p_.inv_m[s] > 0)  // kinematic particles (infinite mass) are not counted
      e += 0.5 * (p_.v[s].squaredNorm() / p_.inv_m[s] + p_.w[s].squaredNorm() / p_.inv_i[s]);
  return e;
}

double World::solid_volume() const {
  double v = 0;
  for (double r : p_.r) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v;
}

double World::max_overlap_ratio() const {
  double m = 0;
  for (size_t k = 0; k < c_.size(); ++k) {
    const uint32_t i = c_.i[k], j = c_.j[k];
    const double un = p_.r[i] + p_.r[j] - (p_.x[j] - p_.x[i]).norm();
    if (un > 0) m = std::max(m, un / std::min(p_.r[i], p_.r[j]));
  }
  return m;
}

SnapshotObservables World::observables() const {
  SnapshotObservables o;
  o.kinetic_energy = kinetic_energy();
  double sum_f = 0, sum_c = 0;
  int64_t nc = 0;
  for (size_t k = 0; k < c_.size(); ++k) {
    if (!(c_.flags[k] & kTouching)) continue;
    ++o.contacts;
    if (c_.flags[k] & kSliding) ++o.sliding;
    if (c_.flags[k] & kRollingPlastic) ++o.rolling_plastic;
    sum_c += std::hypot(c_.fn[k], c_.ft[k].norm());  // ft is in the contact plane
  }
  nc = o.contacts;
  for (size_t e = 0; e < wc_.size(); ++e)
    if (wc_.flags[e] & kTouching) {
      sum_c += std::hypot(wc_.fn[e], wc_.ft[e].norm());
      ++nc;
    }
  for (size_t s = 0; s < p_.size(); ++s)
    sum_f += p_.inv_m[s] > 0 ? (p_.f[s] + gravity_ / p_.inv_m[s]).norm() : 0.0;
  const double n = static_cast<double>(std::max<size_t>(p_.size(), 1));
  o.unbalanced_ratio = nc > 0 ? (sum_f / n) / (sum_c / nc) : (sum_f > 0 ? 1.0 : 0.0);
  o.coordination = 2.0 * o.contacts / n;
  return o;
}

Snapshot World::snapshot() const {
  Snapshot s;
  s.step = step_;
  s.time = time_;
  const size_t n = p_.size();
  s.positions.resize(n);
  s.radii.resize(n);
  s.orientations.resize(n);
  s.velocities.resize(n);
  s.angular_velocities.resize(n);
  for (size_t id = 0; id < n; ++id) {
    const uint32_t k = slot_of_id_[id];
    s.positions[id] = p_.x[k];
    s.radii[id] = p_.r[k];
    s.orientations[id] = p_.q[k];
    s.velocities[id] = p_.v[k];
    s.angular_velocities[id] = p_.w[k];
  }
  for (size_t k = 0; k < c_.size(); ++k) {
    if (!(c_.flags[k] & kTouching)) continue;
    const uint32_t i = c_.i[k], j = c_.j[k];
    SnapshotContact c;
    c.a = p_.id[i];
    c.b = p_.id[j];
    c.normal = (p_.x[j] - p_.x[i]).normalized();
    c.fn = c_.fn[k];
    c.ft = c_.ft[k];
    // (Hertz-Mindlin's kr at the overlap now; a pair the last step moved apart has none)
    const double overlap = std::max(0.0, p_.r[i] + p_.r[j] - (p_.x[j] - p_.x[i]).norm());
    const PairStiffness st =
        contact_stiffness(law_, p_.kn[i], p_.kn[j], p_.ks[i], p_.ks[j], p_.r[i], p_.r[j], overlap);
    c.moment = st.kr * c_.theta[k];
    const double m_pl = law_.eta * st.r_mean * c.fn;
    c.rolling_ratio = m_pl > 0 ? std::min(1.0, c.moment.norm() / m_pl) : 0.0;
    c.sliding = c_.flags[k] & kSliding;
    s.contacts.push_back(c);
  }
  for (int w = 0; w < 6; ++w) {
    SnapshotWall& sw = s.walls[w];
    sw.axis = walls_[w].axis;
    sw.side = walls_[w].side;
    sw.position = walls_[w].position;
    sw.force = walls_[w].force;
    sw.stress = walls_[w].active ? walls_.stress(w) : 0.0;
  }
  s.observables = observables();
  return s;
}

}  // namespace triax
