#include "engine/state_hash.hpp"

#include <cstdio>
#include <cstring>

#include "engine/world.hpp"

namespace triax {

void Fnv1a::bytes(const void* p, size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  for (size_t k = 0; k < n; ++k) h_ = (h_ ^ b[k]) * 1099511628211ull;
}

std::string hex_digest(uint64_t h) {
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(h));
  return s;
}

namespace {
struct Fnv : Fnv1a {
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof(T));
  }
  void vec(const Vec3& v) { bytes(v.data(), 3 * sizeof(double)); }
};
}  // namespace

uint64_t state_hash(const World& w) {
  Fnv f;
  const Particles& p = w.particles();
  f.value(w.step_count());
  for (uint32_t slot : w.slot_of_id()) {
    f.vec(p.x[slot]);
    f.vec(p.v[slot]);
    f.vec(p.w[slot]);
    f.bytes(p.q[slot].coeffs().data(), 4 * sizeof(double));
    f.value(p.r[slot]);
  }
  // Contact history, keyed by ids so the slot order does not matter.
  const ContactStore& c = w.contacts();
  for (size_t k = 0; k < c.size(); ++k) {
    if (!(c.flags[k] & kTouching)) continue;
    f.value(p.id[c.i[k]]);
    f.value(p.id[c.j[k]]);
    f.vec(c.ft[k]);
    f.vec(c.theta[k]);
  }
  for (int k = 0; k < 6; ++k) {
    f.value(w.walls()[k].position);
    f.value(w.walls()[k].velocity);
    f.value(w.walls()[k].force);
  }
  return f.digest();
}

}  // namespace triax
