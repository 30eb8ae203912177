// Per-snapshot fields derived for ParaView (results.xdmf) and Python readers, stored in
// results.h5 beside each snapshot's raw state: what the studio colours by, so other tools
// need not recompute it.
//   displacement          N x 3, m: position minus the position at the start of shear
//   rotation_rad          N, rad: rotation angle since the start of shear
//   rolling_mobilisation  N: mean over the sphere's contacts of |M| / (eta r |Fn|) (0..1)
//   contacts/pairs        Nc x 2 (a, b): the contacts as lines between sphere centres
// Before the start of shear (generation, isotropic) displacement and rotation are zero.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/snapshot.hpp"

namespace triax {

// Holds the first snapshot of the shear stage ("shear" or "done") once one is seen.
class ShearReference {
 public:
  void observe(const Snapshot& s);
  bool has() const { return positions_.has_value(); }

 private:
  friend struct SnapshotFields;
  std::optional<std::vector<Vec3>> positions_;
  std::optional<std::vector<Quat>> orientations_;
};

struct SnapshotFields {
  std::vector<double> displacement;  // 3 per sphere
  std::vector<double> rotation;      // rad
  std::vector<double> rolling_mobilisation;
  std::vector<uint32_t> pairs;  // 2 per contact

  static SnapshotFields of(const Snapshot& s, const ShearReference& ref);
};

}  // namespace triax
