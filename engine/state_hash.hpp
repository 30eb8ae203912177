// A 64-bit FNV-1a hash over the whole dynamic state of a World (particles in id order,
// contact history, walls, step count): equal hashes mean bitwise equal states.
#pragma once
#include <cstdint>

namespace triax {
class World;
uint64_t state_hash(const World& w);
}  // namespace triax
