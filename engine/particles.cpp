#include "engine/particles.hpp"

namespace triax {

namespace {
template <class T>
void apply(std::vector<T>& a, const std::vector<uint32_t>& order) {
  std::vector<T> out(order.size());
  for (size_t s = 0; s < order.size(); ++s) out[s] = a[order[s]];
  a.swap(out);
}
}  // namespace

void Particles::resize(size_t n) {
  x.resize(n, Vec3::Zero());
  v.resize(n, Vec3::Zero());
  w.resize(n, Vec3::Zero());
  f.resize(n, Vec3::Zero());
  t.resize(n, Vec3::Zero());
  q.resize(n, Quat::Identity());
  r.resize(n, 0.0);
  inv_m.resize(n, 0.0);
  inv_i.resize(n, 0.0);
  kn.resize(n, 0.0);
  ks.resize(n, 0.0);
  id.resize(n, 0);
  x_rebuild.resize(n, Vec3::Zero());
}

void Particles::permute(const std::vector<uint32_t>& order) {
  apply(x, order);
  apply(v, order);
  apply(w, order);
  apply(f, order);
  apply(t, order);
  apply(q, order);
  apply(r, order);
  apply(inv_m, order);
  apply(inv_i, order);
  apply(kn, order);
  apply(ks, order);
  apply(id, order);
  apply(x_rebuild, order);
}

}  // namespace triax
