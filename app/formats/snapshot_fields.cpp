#include "app/formats/snapshot_fields.hpp"

#include <algorithm>
#include <cmath>

namespace triax {

void ShearReference::observe(const Snapshot& s) {
  if (positions_ || (s.test.stage != "shear" && s.test.stage != "done")) return;
  positions_ = s.positions;
  orientations_ = s.orientations;
}

SnapshotFields SnapshotFields::of(const Snapshot& s, const ShearReference& ref) {
  SnapshotFields f;
  const size_t n = s.positions.size();
  f.displacement.assign(3 * n, 0.0);
  f.rotation.assign(n, 0.0);
  f.rolling_mobilisation.assign(n, 0.0);
  if (ref.positions_ && ref.positions_->size() == n) {
    for (size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k)
        f.displacement[3 * i + k] = s.positions[i][k] - (*ref.positions_)[i][k];
  }
  if (ref.orientations_ && ref.orientations_->size() == n && s.orientations.size() == n) {
    for (size_t i = 0; i < n; ++i) {
      const Quat d = (*ref.orientations_)[i].conjugate() * s.orientations[i];
      f.rotation[i] = 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));  // the shorter way
    }
  }
  std::vector<int> count(n, 0);
  f.pairs.resize(2 * s.contacts.size());
  for (size_t k = 0; k < s.contacts.size(); ++k) {
    const SnapshotContact& c = s.contacts[k];
    f.pairs[2 * k] = c.a;
    f.pairs[2 * k + 1] = c.b;
    if (c.a >= n || c.b >= n) continue;
    const double r = std::clamp(c.rolling_ratio, 0.0, 1.0);
    f.rolling_mobilisation[c.a] += r;
    f.rolling_mobilisation[c.b] += r;
    ++count[c.a];
    ++count[c.b];
  }
  for (size_t i = 0; i < n; ++i)
    if (count[i] > 0) f.rolling_mobilisation[i] /= count[i];
  return f;
}

}  // namespace triax
