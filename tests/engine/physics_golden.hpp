// The golden check of the physics version: the state hash of a fixed run belongs to one
// kPhysicsVersion. A hash that moves without a new version fails (the checkpoints of the
// old physics would be accepted as bitwise and continue with other bits); a new version
// passes once its golden entry holds the new hash. Apart from the run so that a test can
// feed it made-up values.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

namespace triax {

struct PhysicsGolden {
  int64_t physics_version = 0;
  uint64_t state_hash = 0;
  double scalar = 0;  // a stress of the same run, compared bitwise
};

// "" when `measured` (this build's version, hash and scalar) agrees with `golden`, else
// what to do about it.
inline std::string physics_golden_failure(const PhysicsGolden& golden,
                                          const PhysicsGolden& measured) {
  char now[160];
  std::snprintf(now, sizeof now, "{%lld, 0x%016llxull, %.17g}",
                static_cast<long long>(measured.physics_version),
                static_cast<unsigned long long>(measured.state_hash), measured.scalar);
  const bool same_bits =
      measured.state_hash == golden.state_hash && measured.scalar == golden.scalar;
  if (measured.physics_version == golden.physics_version) {
    if (same_bits) return "";
    return "the fixed run's state changed but kPhysicsVersion is still " +
           std::to_string(golden.physics_version) +
           ": this change alters the bits a step computes, so checkpoints of the old physics "
           "would continue with other bits. Bump kPhysicsVersion (engine/physics_version.hpp) "
           "and set the golden entry to " +
           std::to_string(measured.physics_version + 1) +
           "'s values (run with "
           "TRIAX_UPDATE_GOLDEN=1 after the bump to print them); now: " +
           now;
  }
  return "kPhysicsVersion is " + std::to_string(measured.physics_version) +
         " but the golden entry belongs to version " + std::to_string(golden.physics_version) +
         ": update the golden entry to " + now;
}

}  // namespace triax
