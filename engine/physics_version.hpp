// The physics version: which bits a step computes from a given state. A checkpoint
// records it, and `triax resume` continues a checkpoint bitwise only in an engine of the
// same physics version (another one is refused unless --allow-other-engine says so).
#pragma once
#include <cstdint>

namespace triax {

// Bump it in the commit that makes any step give other bits from the same state: a contact
// law or its constants, the integration, the order of a sum, the servo, the neighbour list
// policy, a default a config does not store. Comments, lessons, I/O, refactors that keep
// the bits and speed-ups that keep them do not bump it. tests/engine/test_physics_version.cpp
// holds the state hash of a fixed run with the version it belongs to: it fails when the hash
// moves and this number does not (it then says what to update).
inline constexpr int64_t kPhysicsVersion = 1;

}  // namespace triax
