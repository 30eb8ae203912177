// What a saved state is made of (World::save_state and TriaxialTest::save_state, as named
// arrays: state_archive.hpp), and the version and fingerprint a checkpoint records of it.
// A state of another layout cannot be read at all; one of the same layout can.
#pragma once
#include <cstddef>
#include <cstdint>

#include "engine/material_state.hpp"
#include "engine/vec.hpp"

namespace triax {

// One named entry per change of the set, names, lengths or meaning of the state arrays,
// added just above Count: two changes made apart then collide here instead of silently
// taking the same number.
enum class StateLayoutVersion : int64_t {
  Initial = 1,             // world and test arrays
  ContactLawAndHertz = 2,  // contact law, Hertz moduli, kinematic particles
  CompactionFriction = 3,  // test.compaction_mu_deg
  Count,
  Current = Count - 1,
};
inline constexpr int64_t kStateLayoutVersion = static_cast<int64_t>(StateLayoutVersion::Current);

// The counts the arrays are made of. The tests check that save_state writes exactly these
// many arrays, so adding one without touching this file fails there.
inline constexpr size_t kWorldStateArrays = 52;   // World::save_state
inline constexpr size_t kTestStateArrays = 19;    // TriaxialTest::save_state, beside the world's
inline constexpr size_t kTestConfigDoubles = 13;  // "test/config_test"
inline constexpr size_t kCurvePointDoubles = 13;  // "test/curve/values", per point
inline constexpr size_t kStateWalls = 6;          // "world/walls/*"

// FNV-1a over the element sizes and the counts above, at compile time (as Box2D's
// b2ComputeLayoutHash). It catches a size or count that changed without a new
// StateLayoutVersion entry; a renamed array or a new meaning needs the entry.
constexpr uint64_t state_layout_fingerprint() {
  const uint64_t parts[] = {sizeof(double),        sizeof(int64_t),    sizeof(uint32_t),
                            sizeof(uint8_t),       sizeof(Vec3),       sizeof(Quat),
                            kMaterialStateDoubles, kWorldStateArrays,  kTestStateArrays,
                            kTestConfigDoubles,    kCurvePointDoubles, kStateWalls};
  uint64_t h = 14695981039346656037ull;
  for (const uint64_t p : parts)
    for (int byte = 0; byte < 8; ++byte) {
      h ^= (p >> (8 * byte)) & 0xff;
      h *= 1099511628211ull;
    }
  return h;
}

}  // namespace triax
