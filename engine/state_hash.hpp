// A 64-bit FNV-1a hash over the whole dynamic state of a World (particles in id order,
// contact history, walls, step count): equal hashes mean bitwise equal states.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace triax {
class World;
uint64_t state_hash(const World& w);

// The 64-bit FNV-1a digest that state_hash uses, fed bytes in pieces; the app's files
// checksum their attributes with it too. Its offset basis (1469598103934665603) is not the
// published one: kept, since the state hash and every stored digest depend on it.
class Fnv1a {
 public:
  void bytes(const void* p, size_t n);
  uint64_t digest() const { return h_; }

 private:
  uint64_t h_ = 1469598103934665603ull;
};

// A digest as it is printed and stored: 16 lowercase hex digits.
std::string hex_digest(uint64_t h);
}  // namespace triax
