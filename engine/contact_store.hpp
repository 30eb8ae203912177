// Candidate pairs of the Verlet list with their contact history and per-step results,
// as parallel arrays indexed by pair. Pairs are sorted by (i, j), i < j (slots).
// Detection (pair_search) fills i, j; force evaluation (World) fills the rest.
#pragma once
#include <cstdint>
#include <vector>

#include "engine/contact_flags.hpp"
#include "engine/contact_law.hpp"
#include "engine/vec.hpp"

namespace triax {

class ThreadPool;

struct ContactStore {
  std::vector<uint32_t> i, j;  // slots of the pair, i < j
  // history, carried across steps and rebuilds while the pair touches
  std::vector<Vec3> ft;     // shear force on i (N)
  std::vector<Vec3> theta;  // rolling rotation (rad)
  // results of the last step
  std::vector<double> fn;      // normal force magnitude (N)
  std::vector<uint8_t> flags;  // ContactFlags
  // What the contacts give the particles, each step, for a sum in a fixed order whatever
  // the thread count. On i: the force pass walks each particle's row (its pairs as i,
  // consecutive, never split between threads) and writes their sum, row_sum[s]. On j:
  // an entry per pair in per-particle order, the entries of slot s at
  // contrib[j_start[s] .. j_start[s+1]), in pair order, pair k's at at_j[k] (the force
  // pass scatters these: stores wait for nothing; loads in the particle pass would).
  // Particle s adds its j entries, then its row sum.
  struct Contribution {
    Vec3 f, t;  // force and torque on that particle
  };
  std::vector<Contribution> contrib, row_sum;
  std::vector<uint32_t> row;  // pairs with i == s: [row[s], row[s + 1])
  std::vector<uint32_t> j_start, at_j;

  Vec3 force_on_i(size_t k) const { return -contrib[at_j[k]].f; }
  Vec3 torque_on_j(size_t k) const { return contrib[at_j[k]].t; }
  size_t size() const { return i.size(); }
  void resize(size_t n);
  // row (taken from `rows`, as pair_rows gives it; `rows` gets the old buffer), j_start and
  // at_j from i and j, contrib zeroed, row_sum sized. Blocks of `grain` pairs or more run
  // on the pool; the arrays do not depend on it.
  void build_adjacency(size_t particles, std::vector<uint32_t>& rows, ThreadPool& pool,
                       int64_t grain);
};

// First pair of each slot s < particles in a pair list sorted by i (so the pairs with
// i == s are [rows[s], rows[s + 1])), for `particles` + 1 entries.
void pair_rows(const std::vector<uint32_t>& i, size_t particles, ThreadPool& pool, int64_t grain,
               std::vector<uint32_t>& rows);

// Sphere-wall contact candidates (particles within the skin of an active wall), sorted by
// particle slot with a CSR index, so each particle's wall contacts are evaluated together
// with the rest of its update.
struct WallContacts {
  std::vector<uint32_t> slot;   // particle slot
  std::vector<uint8_t> wall;    // wall index 0..5
  std::vector<Vec3> ft, theta;  // history
  std::vector<double> fn, kn;   // normal force (N) and contact stiffness (N/m), last step
  std::vector<uint8_t> flags;
  std::vector<uint32_t> start;  // entries of slot s: [start[s], start[s + 1])
  size_t size() const { return slot.size(); }
  void resize(size_t n);
};

}  // namespace triax
