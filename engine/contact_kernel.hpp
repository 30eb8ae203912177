// The sphere-sphere force pass over a range of candidate pairs, in blocks: pack the
// touching pairs of a block into lane arrays, evaluate the law (contact_law.hpp, the same
// arithmetic written lane by lane) over all lanes at once, write the results back. The pair
// stiffnesses are computed in the lanes from the particles' moduli (pair_stiffness): a
// cache of them cost 32 bytes per pair of memory and of traffic each step. The lane
// loop is what the compiler vectorises; it is compiled once per instruction set (isa.hpp).
//
// Every lane is computed with the same IEEE operations in the same order whatever the
// vector width, and there is no fused multiply-add (-ffp-contract=off): every instruction
// set gives bitwise the same results, as every thread count does.
//
// The interface is plain arrays of doubles (no Eigen): the instruction-set builds must not
// emit inline library code that the linker could share with the portable build.
#pragma once
#include <cstdint>

#include "engine/isa.hpp"
#include "engine/material.hpp"

namespace triax {

// at_j of a pair whose j sums its contributions in the caller's ring (contact_kernel_body).
inline constexpr uint32_t kInRing = 0xffffffffu;

// What the force pass reads and writes. Vectors are 3 consecutive doubles per slot or pair.
struct ContactKernelArgs {
  const double* x;     // positions, per slot
  const double* v;     // velocities
  const double* w;     // angular velocities
  const double* r;     // radii
  const uint32_t* pi;  // pair k: slots pi[k] < pj[k]
  const uint32_t* pj;
  const double* kn;  // per slot: normal and shear stiffness moduli (Pa), or null:
  const double* ks;  //   every particle has kn_all and ks_all
  double kn_all, ks_all;
  double* ft;            // per pair: shear force history
  double* theta;         // per pair: rolling rotation history
  const uint32_t* row;   // pairs of slot s as i: [row[s], row[s + 1])
  const uint32_t* at_j;  // per pair: kInRing, or the entry of j's deferred list in `side`
  double* side;          // per deferred entry: force (3), torque (3) on j
  double* fn;            // per pair: normal force magnitude
  uint8_t* flags;        // per pair: ContactFlags
  double tan_mu, eta, dt;
  double series_factor, beta;  // LawParameters: the pair stiffnesses (eqs. 6, 9) per lane
  // (Hertz-Mindlin: kn, ks hold the moduli whose series combinations are E*, G*, and
  // series_factor is unused; contact_kernel picks the law)
};

// Where one call (one thread) puts what its pairs give the particles, tile by tile.
struct ContactKernelSink {
  // Per slot of the current tile, from its first: force (3), torque (3) of its row (its
  // pairs as i), summed in pair order; written whole for each tile.
  double* row_sum;
  // Per slot j, at (j & ring_mask): force (3), torque (3) of j's pairs as j whose at_j is
  // kInRing, added in pair order to what is there. The caller zeroes a slot after use;
  // the ring must span the slots of a tile plus the farthest j - i of such pairs.
  double* ring;
  uint64_t ring_mask;
  int64_t tile;  // slots per tile (the last may be shorter)
  // Called after each tile [t0, t1): its row sums are complete, and so are the ring sums
  // of its slots if the calls cover the slots in order from the first j's first i.
  void (*done)(void* ctx, int64_t t0, int64_t t1);
  void* ctx;
};

// Evaluates the rows of slots [s0, s1) (their pairs), tile by tile.
using ContactKernel = void (*)(const ContactKernelArgs& a, const ContactKernelSink& out, int64_t s0,
                               int64_t s1);
// The pass of one contact law (its own instantiation) for one instruction set; falls back
// to the baseline if isa is unsupported.
ContactKernel contact_kernel(Isa isa, ContactLaw law = ContactLaw::Linear);

}  // namespace triax
