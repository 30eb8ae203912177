// The blocked force pass (contact_kernel) against the composed law of contact_law.hpp, and
// its instruction-set builds against each other.
#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <vector>

#include "engine/contact_kernel.hpp"
#include "engine/contact_law.hpp"
#include "engine/contact_store.hpp"
#include "engine/state_hash.hpp"
#include "engine/thread_pool.hpp"
#include "engine/world.hpp"

using namespace triax;

namespace {

// Random pairs: some apart, some touching with random velocities and histories, some at
// the Coulomb cap or the rolling cap (beta = 0: no rolling stiffness); the particles'
// moduli vary, so every pair has its own stiffnesses. Under Hertz-Mindlin the moduli are
// the particles' E/(1 - nu^2) and G/(2 - nu) and the stiffnesses depend on the overlap;
// about half the contacts unload (their shear force shrinks with the contact first).
struct PairSet {
  std::vector<Vec3> x, v, w;
  std::vector<double> r, kn, ks;
  ContactStore c;
  LawParameters law;
  double dt = 1e-5;

  PairSet(int pairs, uint32_t seed, double beta = 0.12,
          ContactLaw contact_law = ContactLaw::Linear) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1), pos(0, 1);
    law.law = contact_law;
    law.tan_mu = std::tan(0.5);
    law.beta = beta;
    law.eta = 0.3;
    c.resize(pairs);
    for (int k = 0; k < pairs; ++k) {
      const double ri = 1e-3 * (1 + pos(rng)), rj = 1e-3 * (1 + pos(rng));
      const Vec3 n = Vec3(u(rng), u(rng), u(rng)).normalized();
      // 20 % apart, the rest overlapping by up to 2 % of the radii
      const double gap = pos(rng) < 0.2 ? 1e-5 * pos(rng) : -0.02 * pos(rng) * (ri + rj);
      const Vec3 xi(u(rng), u(rng), u(rng));
      x.push_back(xi);
      x.push_back(xi + (ri + rj + gap) * n);
      r.push_back(ri);
      r.push_back(rj);
      for (int s = 0; s < 2; ++s) {
        v.push_back(0.1 * Vec3(u(rng), u(rng), u(rng)));
        w.push_back(50.0 * Vec3(u(rng), u(rng), u(rng)));
      }
      c.i[k] = 2 * k;
      c.j[k] = 2 * k + 1;
      for (int s = 0; s < 2; ++s) {
        kn.push_back(1e8 * (1 + pos(rng)));
        ks.push_back(0.3 * kn.back());
      }
      const double scale = std::pow(10.0, 4 * pos(rng) - 2);  // from below to above the caps
      c.ft[k] = scale * Vec3(u(rng), u(rng), u(rng));
      c.theta[k] = 3e-2 * scale * Vec3(u(rng), u(rng), u(rng));
      c.flags[k] = pos(rng) < 0.7 ? kTouching : 0;
    }
    ThreadPool pool(1);
    std::vector<uint32_t> rows;
    pair_rows(c.i, 2 * pairs, pool, 1, rows);
    c.row.swap(rows);
    // Slot 2k is pair k's i (row sum 2k), 2k + 1 its j: every third j deferred (its
    // entry k / 3 in `side`, stale until written), the others summed in a ring that maps
    // every slot to its own place.
    c.at_j.resize(pairs);
    for (int k = 0; k < pairs; ++k) c.at_j[k] = k % 3 == 0 ? k / 3 : kInRing;
    c.side.assign((pairs + 2) / 3, {Vec3::Constant(7), Vec3::Constant(7)});
    ring.assign(std::bit_ceil(size_t(2 * pairs)), {Vec3::Zero(), Vec3::Zero()});
    row_sum.assign(2 * pairs, {Vec3::Constant(7), Vec3::Constant(7)});
  }

  std::vector<ContactStore::Contribution> ring, row_sum;  // row_sum: per slot, all tiles
  // What pair k gave its j.
  const ContactStore::Contribution& on_j(int k) const {
    return k % 3 == 0 ? c.side[k / 3] : ring[2 * k + 1];
  }

  // Every particle the moduli of the first (the one-material sample).
  void make_moduli_uniform() {
    std::fill(kn.begin(), kn.end(), kn[0]);
    std::fill(ks.begin(), ks.end(), ks[0]);
  }

  // Pairs [k0, k1), that is the rows of slots [2 k0, 2 k1), in tiles of `tile` slots (0:
  // one). as_scalars: pass uniform moduli as kn_all / ks_all (no per-particle arrays).
  void run(Isa isa, int64_t k0, int64_t k1, bool as_scalars = false, int64_t tile = 0) {
    ContactKernelArgs a;
    a.x = x[0].data();
    a.v = v[0].data();
    a.w = w[0].data();
    a.r = r.data();
    a.pi = c.i.data();
    a.pj = c.j.data();
    a.kn = as_scalars ? nullptr : kn.data();
    a.ks = as_scalars ? nullptr : ks.data();
    a.kn_all = kn[0];
    a.ks_all = ks[0];
    a.ft = c.ft[0].data();
    a.theta = c.theta[0].data();
    a.row = c.row.data();
    a.at_j = c.at_j.data();
    a.side = c.side[0].f.data();
    a.fn = c.fn.data();
    a.flags = c.flags.data();
    a.tan_mu = law.tan_mu;
    a.eta = law.eta;
    a.dt = dt;
    a.series_factor = law.series_factor;
    a.beta = law.beta;
    // Each tile's row sums go to their slots; the callback checks the tiles come in order.
    struct Tiles {
      PairSet* set;
      std::vector<ContactStore::Contribution> buffer;
      int64_t next;
    } tiles{this, std::vector<ContactStore::Contribution>(tile > 0 ? tile : 2 * (k1 - k0)), 2 * k0};
    ContactKernelSink out;
    out.row_sum = tiles.buffer[0].f.data();
    out.ring = ring[0].f.data();
    out.ring_mask = ring.size() - 1;
    out.tile = tile;
    out.done = [](void* ctx, int64_t t0, int64_t t1) {
      Tiles& t = *static_cast<Tiles*>(ctx);
      EXPECT_EQ(t0, t.next);
      t.next = t1;
      std::copy(t.buffer.begin(), t.buffer.begin() + (t1 - t0), t.set->row_sum.begin() + t0);
    };
    out.ctx = &tiles;
    contact_kernel(isa, law.law)(a, out, 2 * k0, 2 * k1);
    EXPECT_EQ(tiles.next, 2 * k1);
  }
};

double rel(const Vec3& a, const Vec3& b) {
  return (a - b).norm() / std::max(1e-300, std::max(a.norm(), b.norm()));
}

}  // namespace

namespace {

void expect_the_composed_law(double beta, ContactLaw law = ContactLaw::Linear) {
  PairSet s(5000, 42, beta, law);
  const PairSet before = s;
  s.run(Isa::Baseline, 0, 5000);
  int touching = 0, sliding = 0, plastic = 0, unloading = 0;
  for (int k = 0; k < 5000; ++k) {
    const uint32_t i = before.c.i[k], j = before.c.j[k];
    const Vec3 d = before.x[j] - before.x[i];
    const double dist = d.norm();
    if (dist >= before.r[i] + before.r[j]) {
      // apart: a contact that touched loses its history and gives nothing
      EXPECT_EQ(s.c.flags[k], 0);
      if (before.c.flags[k]) {
        EXPECT_TRUE(s.c.ft[k].isZero(0));
        EXPECT_TRUE(s.c.theta[k].isZero(0));
        for (const auto& e : {s.row_sum[2 * k], s.row_sum[2 * k + 1], s.on_j(k)}) {
          EXPECT_TRUE(e.f.isZero(0));
          EXPECT_TRUE(e.t.isZero(0));
        }
      } else {
        EXPECT_EQ(s.c.ft[k], before.c.ft[k]);
      }
      continue;
    }
    ++touching;
    // The same kinematics as World::compute_contact_forces had before the kernel.
    ContactKinematics kin;
    kin.n = d / dist;
    kin.overlap = before.r[i] + before.r[j] - dist;
    const double ai = before.r[i] - 0.5 * kin.overlap, aj = before.r[j] - 0.5 * kin.overlap;
    const Vec3 vrel =
        before.v[j] - before.v[i] - (ai * before.w[i] + aj * before.w[j]).cross(kin.n);
    kin.dus = (vrel - vrel.dot(kin.n) * kin.n) * s.dt;
    const Vec3 wrel = before.w[j] - before.w[i];
    kin.dtheta = (wrel - wrel.dot(kin.n) * kin.n) * s.dt;
    kin.twist = 0.5 * s.dt * (before.w[i] + before.w[j]).dot(kin.n);
    kin.dovl = -(vrel.dot(kin.n) * s.dt);
    unloading += kin.dovl < 0;
    ContactHistory h{before.c.ft[k], before.c.theta[k]};
    const PairStiffness st = contact_stiffness(s.law, before.kn[i], before.kn[j], before.ks[i],
                                               before.ks[j], before.r[i], before.r[j], kin.overlap);
    const ContactOutcome out = evaluate_contact(s.law, st, kin, h);
    EXPECT_NEAR(s.c.fn[k], out.fn, 1e-13 * out.fn);
    EXPECT_LT(rel(s.c.ft[k], h.ft), 1e-12) << k;
    EXPECT_LT(rel(s.c.theta[k], h.theta), 1e-12) << k;
    const ContactStore::Contribution &on_i = s.row_sum[2 * k], &on_j = s.on_j(k);
    EXPECT_TRUE(s.row_sum[2 * k + 1].f.isZero(0));  // no pairs as i: its row sum is zero
    EXPECT_LT(rel(on_i.f, out.force_on_a), 1e-12) << k;
    EXPECT_LT(rel(on_j.f, -out.force_on_a), 1e-12) << k;
    EXPECT_LT(rel(on_i.t, ai * kin.n.cross(h.ft) + out.moment_on_a), 1e-12) << k;
    EXPECT_LT(rel(on_j.t, aj * kin.n.cross(h.ft) - out.moment_on_a), 1e-12) << k;
    EXPECT_EQ(bool(s.c.flags[k] & kSliding), out.sliding) << k;
    EXPECT_EQ(bool(s.c.flags[k] & kRollingPlastic), out.rolling_plastic) << k;
    sliding += out.sliding;
    plastic += out.rolling_plastic;
  }
  // the set exercises every branch of the law
  EXPECT_GT(touching, 3500);
  EXPECT_GT(unloading, 1000);
  EXPECT_LT(unloading, touching - 1000);
  EXPECT_GT(sliding, 500);
  EXPECT_LT(sliding, touching - 500);
  if (beta > 0) {
    EXPECT_GT(plastic, 500);
    EXPECT_LT(plastic, touching - 500);
  } else {
    EXPECT_EQ(plastic, 0);  // no rolling stiffness, no rolling moment
  }
}

}  // namespace

TEST(ContactKernel, AgreesWithTheComposedLawPairByPair) {
  expect_the_composed_law(0.12);
}

TEST(ContactKernel, AgreesWithTheComposedLawWithoutRollingStiffness) {
  expect_the_composed_law(0.0);
}

TEST(ContactKernel, HertzMindlinAgreesWithTheComposedLawPairByPair) {
  expect_the_composed_law(0.12, ContactLaw::HertzMindlin);
}

TEST(ContactKernel, HertzMindlinAgreesWithTheComposedLawWithoutRollingStiffness) {
  expect_the_composed_law(0.0, ContactLaw::HertzMindlin);
}

namespace {
void expect_the_same_bits_everywhere(ContactLaw law) {
  PairSet ref(3001, 7, 0.12, law);
  ref.run(Isa::Baseline, 0, 3001);
  for (Isa isa : {Isa::Baseline, Isa::V3, Isa::V4}) {
    if (!isa_supported(isa)) {
      std::printf("  %s: not run by this CPU or build\n", isa_name(isa));
      continue;
    }
    PairSet s(3001, 7, 0.12, law);
    // calls of 333 pairs, in tiles of 100 slots (50 pairs)
    for (int64_t k0 = 0; k0 < 3001; k0 += 333)
      s.run(isa, k0, std::min<int64_t>(k0 + 333, 3001), false, 100);
    for (int k = 0; k < 3001; ++k) {
      ASSERT_EQ(std::memcmp(s.c.ft[k].data(), ref.c.ft[k].data(), sizeof(Vec3)), 0)
          << isa_name(isa) << " pair " << k;
      ASSERT_EQ(std::memcmp(s.c.theta[k].data(), ref.c.theta[k].data(), sizeof(Vec3)), 0);
      ASSERT_EQ(s.c.fn[k], ref.c.fn[k]);
      ASSERT_EQ(s.c.flags[k], ref.c.flags[k]);
    }
    for (const auto& [mine, theirs] :
         {std::pair{&s.c.side, &ref.c.side}, std::pair{&s.ring, &ref.ring},
          std::pair{&s.row_sum, &ref.row_sum}})
      ASSERT_EQ(std::memcmp(mine->data(), theirs->data(),
                            mine->size() * sizeof(ContactStore::Contribution)),
                0)
          << isa_name(isa);
  }
}
}  // namespace

TEST(ContactKernel, EveryInstructionSetAndEverySplitGivesTheSameBits) {
  expect_the_same_bits_everywhere(ContactLaw::Linear);
}

TEST(ContactKernel, HertzMindlinEveryInstructionSetAndEverySplitGivesTheSameBits) {
  expect_the_same_bits_everywhere(ContactLaw::HertzMindlin);
}

TEST(ContactKernel, TheLawsAreDifferentKernels) {
  // (and the HM pass gives other forces than the linear one on the same pairs)
  for (Isa isa : {Isa::Baseline, Isa::V3, Isa::V4})
    EXPECT_NE(contact_kernel(isa, ContactLaw::Linear),
              contact_kernel(isa, ContactLaw::HertzMindlin));
  PairSet lin(500, 3), hm(500, 3, 0.12, ContactLaw::HertzMindlin);
  lin.run(best_isa(), 0, 500);
  hm.run(best_isa(), 0, 500);
  int differ = 0;
  for (int k = 0; k < 500; ++k) differ += lin.c.fn[k] != hm.c.fn[k];
  EXPECT_GT(differ, 300);
}

TEST(ContactKernel, UniformModuliAsScalarsGiveTheBitsOfThePerParticleOnes) {
  PairSet ref(2000, 11), s(2000, 11);
  ref.make_moduli_uniform();
  s.make_moduli_uniform();
  ref.run(best_isa(), 0, 2000);
  s.run(best_isa(), 0, 2000, true);
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(std::memcmp(s.c.ft[k].data(), ref.c.ft[k].data(), sizeof(Vec3)), 0) << k;
    ASSERT_EQ(std::memcmp(s.c.theta[k].data(), ref.c.theta[k].data(), sizeof(Vec3)), 0) << k;
    ASSERT_EQ(s.c.fn[k], ref.c.fn[k]) << k;
    ASSERT_EQ(s.c.flags[k], ref.c.flags[k]) << k;
  }
  for (const auto& [mine, theirs] :
       {std::pair{&s.c.side, &ref.c.side}, std::pair{&s.ring, &ref.ring},
        std::pair{&s.row_sum, &ref.row_sum}})
    EXPECT_EQ(std::memcmp(mine->data(), theirs->data(),
                          mine->size() * sizeof(ContactStore::Contribution)),
              0);
}

TEST(ContactKernel, ParseAndNameRoundTrip) {
  for (Isa isa : {Isa::Baseline, Isa::V3, Isa::V4}) EXPECT_EQ(parse_isa(isa_name(isa)), isa);
  EXPECT_FALSE(parse_isa("avx9").has_value());
  EXPECT_TRUE(isa_supported(best_isa()));
}
