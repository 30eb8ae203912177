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
  // What each contact gives each of its two particles, stored in per-particle order:
  // the entries of slot s are contrib[adj_start[s] .. adj_start[s+1]), in pair order:
  // first the pairs where s is j (their i is smaller, so they come earlier), then its own
  // row. The force pass scatters into it (stores wait for nothing; loads would), the
  // particle pass sums it contiguously, in a fixed order whatever the thread count.
  // Pair k's entry on its j is at_j[k]; on its i it is k + i_offset[i] (the row is
  // contiguous), which costs no per-pair index.
  struct Contribution {
    Vec3 f, t;  // force and torque on that particle
  };
  std::vector<Contribution> contrib;
  std::vector<uint32_t> adj_start;
  std::vector<uint32_t> i_offset;  // per slot s: adj_start[s + 1] - (end of s's row)
  std::vector<uint32_t> at_j;

  size_t at_i(size_t k) const { return k + i_offset[i[k]]; }
  Vec3 force_on_i(size_t k) const { return contrib[at_i(k)].f; }
  Vec3 torque_on_i(size_t k) const { return contrib[at_i(k)].t; }
  Vec3 torque_on_j(size_t k) const { return contrib[at_j[k]].t; }
  size_t size() const { return i.size(); }
  void resize(size_t n);
  // adj_start, i_offset and at_j from i and j, and contrib zeroed; `rows` as from
  // pair_rows. Blocks of `grain` pairs or more run on the pool; the arrays do not depend
  // on it.
  void build_adjacency(size_t particles, const std::vector<uint32_t>& rows, ThreadPool& pool,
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
