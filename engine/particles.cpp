#include "engine/particles.hpp"

#include <algorithm>

#include "engine/huge_pages.hpp"
#include "engine/thread_pool.hpp"

namespace triax {

namespace {
// Gathers a into scratch, then swaps them: scratch comes back holding a's old buffer, of
// the same size, for the next array of that type (one allocation per type, not per array).
template <class T>
void apply(std::vector<T>& a, std::vector<T>& scratch, const std::vector<uint32_t>& order,
           ThreadPool& pool, int64_t grain) {
  if (scratch.capacity() != order.size()) {  // exact
    std::vector<T>().swap(scratch);
    reserve_huge(scratch, order.size());
  }
  scratch.resize(order.size());
  const T* __restrict in = a.data();
  T* __restrict out = scratch.data();
  const uint32_t* __restrict o = order.data();
  pool.for_range(
      static_cast<int64_t>(order.size()),
      [&](int64_t s0, int64_t s1) {
        for (int64_t s = s0; s < s1; ++s) out[s] = in[o[s]];
      },
      grain);
  a.swap(scratch);
}
}  // namespace

void Particles::resize(size_t n) {
  if (n > x.capacity()) {  // grow geometrically (one sphere at a time while a sample loads)
    const size_t cap = std::max(n, 2 * x.capacity());
    for (auto* a : {&x, &v, &w, &f, &t, &x_rebuild}) reserve_huge(*a, cap);
    reserve_huge(q, cap);
    for (auto* a : {&r, &inv_m, &inv_i, &kn, &ks}) reserve_huge(*a, cap);
    reserve_huge(id, cap);
  }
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

void Particles::permute_for_rebuild(const std::vector<uint32_t>& order, ThreadPool& pool,
                                    int64_t grain) {
  const int64_t n = static_cast<int64_t>(order.size());
  for (auto* a : {&x, &v, &w, &f, &t}) apply(*a, x_rebuild, order, pool, grain);
  std::vector<double> scratch;
  for (auto* a : {&r, &inv_m, &inv_i, &kn, &ks}) apply(*a, scratch, order, pool, grain);
  // q through the same scratch buffers (vector part, scalar part) rather than a third;
  // it keeps its own buffer, so drop what it took while growing.
  q.shrink_to_fit();
  x_rebuild.resize(n);
  scratch.resize(n);
  pool.for_range(
      n,
      [&](int64_t s0, int64_t s1) {
        for (int64_t s = s0; s < s1; ++s) {
          x_rebuild[s] = q[order[s]].vec();
          scratch[s] = q[order[s]].w();
        }
      },
      grain);
  pool.for_range(
      n,
      [&](int64_t s0, int64_t s1) {
        for (int64_t s = s0; s < s1; ++s) {
          q[s].vec() = x_rebuild[s];
          q[s].w() = scratch[s];
        }
      },
      grain);
  std::vector<double>().swap(scratch);
  std::vector<uint32_t> ids;
  apply(id, ids, order, pool, grain);
}

}  // namespace triax
