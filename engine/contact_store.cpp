#include "engine/contact_store.hpp"

namespace triax {

void ContactStore::resize(size_t n) {
  i.resize(n);
  j.resize(n);
  ft.assign(n, Vec3::Zero());
  theta.assign(n, Vec3::Zero());
  stiffness.assign(n, PairStiffness{});
  fn.assign(n, 0.0);
  flags.assign(n, 0);
}

void ContactStore::build_adjacency(size_t particles) {
  adj_start.assign(particles + 1, 0);
  for (size_t k = 0; k < size(); ++k) {
    ++adj_start[i[k] + 1];
    ++adj_start[j[k] + 1];
  }
  for (size_t s = 0; s < particles; ++s) adj_start[s + 1] += adj_start[s];
  at_i.resize(size());
  at_j.resize(size());
  std::vector<uint32_t> fill(adj_start.begin(), adj_start.end() - 1);
  // Pairs are visited in order, so each particle's entries are in pair order.
  for (size_t k = 0; k < size(); ++k) {
    at_i[k] = fill[i[k]]++;
    at_j[k] = fill[j[k]]++;
  }
  contrib.assign(2 * size(), Contribution{Vec3::Zero(), Vec3::Zero()});
}

void WallContacts::resize(size_t n) {
  slot.resize(n);
  wall.resize(n);
  ft.assign(n, Vec3::Zero());
  theta.assign(n, Vec3::Zero());
  fn.assign(n, 0.0);
  kn.assign(n, 0.0);
  flags.assign(n, 0);
}

}  // namespace triax
