// What decides whether a saved state continues bitwise in this engine: its state layout
// (state_layout.hpp) and its physics version (physics_version.hpp). Nothing here comes
// from the source text: a rebuild that keeps both keeps every checkpoint usable.
#pragma once
#include <cstdint>
#include <string>

#include "engine/physics_version.hpp"
#include "engine/state_layout.hpp"

namespace triax {

struct EngineVersion {
  int64_t state_layout = kStateLayoutVersion;
  uint64_t layout_fingerprint = state_layout_fingerprint();
  int64_t physics = kPhysicsVersion;
};

// "triax-engine physics 1 layout 3", for people (checkpoint files, messages).
inline std::string engine_version_text(const EngineVersion& v) {
  return "triax-engine physics " + std::to_string(v.physics) + " layout " +
         std::to_string(v.state_layout);
}
// This engine's.
inline std::string engine_version() {
  return engine_version_text(EngineVersion{});
}

}  // namespace triax
