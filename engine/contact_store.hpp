// Candidate pairs of the Verlet list with their contact history and per-step results,
// as parallel arrays indexed by pair. Pairs are sorted by (i, j), i < j (slots).
// Detection (pair_search) fills i, j; force evaluation (World) fills the rest.
#pragma once
#include <cstdint>
#include <vector>

#include "engine/contact_flags.hpp"
#include "engine/contact_kernel.hpp"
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
  std::vector<uint32_t> row;   // pairs with i == s: [row[s], row[s + 1])
  // The buffers of the next rebuild's history (it reads the old while it writes the new):
  // fresh pages each rebuild cost more than the memory (a third of a 10,648-sphere one).
  std::vector<Vec3> spare_ft, spare_theta;

  // What the contacts give the particles. The step is one pass over the slots, split into
  // `parts` static chunks (slots [n b / parts, n (b + 1) / parts) to thread b): the force
  // pass evaluates a tile of rows, then the particles of the tile are integrated, since
  // a slot's pairs are all in its own row or in earlier rows (i < j). The force on slot s
  // is its pairs as j in pair order, then its row: the same sum in the same order for any
  // thread count. Its pairs as j are summed by the thread in a small ring buffer while
  // the rows pass over it, unless s is deferred: s has a pair as j with an i of an earlier
  // chunk (another thread, which reads s's state while this one would move it), or an i
  // farther back than a ring spans. A deferred slot's pairs as j write entries of their
  // own (`side`), and its row sum is kept (`side_row`). A few percent of the slots at two
  // threads, none at one. Most lie just past a chunk's start with their other i in the
  // chunk before: that chunk's thread integrates them when it is done with its own (the
  // next thread has passed them by then, or it waits until it has). The rest, `late`,
  // are integrated after the pass: partners more than a ring back (none in the million-
  // sphere sample) or in a chunk before the previous one (tiny chunks).
  struct Contribution {
    Vec3 f, t;  // force and torque on that particle
  };
  int plan_parts = 0;                   // the split the plan is for (0: none yet)
  uint32_t ring_span = 0;               // the farthest j - i of a pair summed in a ring
  std::vector<uint32_t> deferred;       // deferred slots, ascending
  std::vector<uint32_t> late;           // the d of deferred[d] integrated after the pass
  std::vector<uint32_t> handoff;        // the others, ascending, by chunk:
  std::vector<uint32_t> handoff_start;  //   chunk b's: [handoff_start[b], handoff_start[b+1])
  std::vector<uint32_t> side_start;     // entries of deferred[d]: [side_start[d], side_start[d+1])
  std::vector<uint32_t> at_j;           // per pair: kInRing or its j's entry in `side`
  std::vector<Contribution> side;       // in pair order per deferred slot; zero if apart
  std::vector<Contribution> side_row;   // the row sum of deferred[d], of the current step

  size_t size() const { return i.size(); }
  void resize(size_t n);
  // The deferred slots and at_j for `parts` chunks of `particles` slots (see above), and
  // the ring span; pairs whose j - i exceeds max_span defer their j. Blocks of `grain`
  // pairs or more run on the pool; the plan does not depend on it.
  void plan(size_t particles, int parts, uint32_t max_span, ThreadPool& pool, int64_t grain);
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
