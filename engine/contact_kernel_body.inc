// The body of the blocked force pass (contact_kernel.hpp), included once per instruction
// set by contact_kernel*.cpp with TRIAX_KERNEL_NS naming the namespace of that build.
// The lane loop repeats, operation for operation, the sub-models of contact_law.hpp for
// a contact in touch (tests/engine/test_contact_kernel checks the two agree).
#ifndef TRIAX_KERNEL_NS
#error "define TRIAX_KERNEL_NS before including contact_kernel_body.inc"
#endif

#include <cmath>
#include <cstring>

#include "engine/contact_flags.hpp"
#include "engine/contact_kernel.hpp"

namespace triax::TRIAX_KERNEL_NS {

namespace {

constexpr int kBlock = 64;     // candidate pairs gathered per block
constexpr int kLaneRound = 8;  // lanes are evaluated in multiples of the widest vector
// Pairs between a prefetch and its use: one block (32 to 64 measured best at 1.3 M spheres,
// 128 and more lose it again; no cost at 10,648).
constexpr int kAhead = kBlock;

// One block in lane-major arrays (structure of arrays): inputs, then results written over
// the history they came from.
struct alignas(64) Block {
  double dx[kBlock], dy[kBlock], dz[kBlock], d2[kBlock], ri[kBlock], rj[kBlock];
  double dvx[kBlock], dvy[kBlock], dvz[kBlock];  // v_j - v_i
  double wix[kBlock], wiy[kBlock], wiz[kBlock], wjx[kBlock], wjy[kBlock], wjz[kBlock];
  double ftx[kBlock], fty[kBlock], ftz[kBlock];  // shear force history, in and out
  double thx[kBlock], thy[kBlock], thz[kBlock];  // rolling rotation history, in and out
  double kni[kBlock], knj[kBlock], ksi[kBlock], ksj[kBlock];  // moduli
  double fx[kBlock], fy[kBlock], fz[kBlock];                  // force on i
  double tix[kBlock], tiy[kBlock], tiz[kBlock];               // torque on i
  double tjx[kBlock], tjy[kBlock], tjz[kBlock];               // torque on j
  double fn[kBlock], slide[kBlock], plastic[kBlock];
  uint32_t k[kBlock];
};

// A pair that stopped touching loses its history and gives nothing.
inline void separate(const ContactKernelArgs& a, int64_t k) {
  a.flags[k] = 0;
  for (int c = 0; c < 3; ++c) a.ft[3 * k + c] = a.theta[3 * k + c] = 0;
  // (a ring sum just gets nothing; a deferred entry is read whole, so it is cleared)
  if (a.at_j[k] != kInRing)
    for (int c = 0; c < 6; ++c) a.side[6 * size_t(a.at_j[k]) + c] = 0;
  a.fn[k] = 0;
}

// carry_in_plane (contact_law.hpp) for one lane: rotate about n by the twist, project on
// the plane, restore the length to second order.
inline void carry(double& hx, double& hy, double& hz, double nx, double ny, double nz,
                  double twist) {
  const double len2 = hx * hx + hy * hy + hz * hz;
  double cx = ny * hz - nz * hy, cy = nz * hx - nx * hz, cz = nx * hy - ny * hx;
  double ux = hx + twist * cx, uy = hy + twist * cy, uz = hz + twist * cz;
  const double un = ux * nx + uy * ny + uz * nz;
  ux -= un * nx;
  uy -= un * ny;
  uz -= un * nz;
  const double now2 = ux * ux + uy * uy + uz * uz;
  const double x = len2 / (now2 > 0 ? now2 : 1.0);
  const double s = 0.5 * (1.0 + x) - 0.125 * (x - 1.0) * (x - 1.0);
  // A zero history stays zero (the scalar law returns early; here s is finite).
  const double keep = now2 > 0 ? s : 1.0;
  hx = ux * keep;
  hy = uy * keep;
  hz = uz * keep;
}

// The law is a template parameter: each law has its own loop, and the linear one is
// the same code as before Hertz-Mindlin came (no branch on the law in the lanes).
template <ContactLaw Law>
void evaluate_lanes(Block& b, int lanes, const double tan_mu, const double eta, const double dt,
                    const double series_factor, const double beta) {
#pragma GCC ivdep
  for (int l = 0; l < lanes; ++l) {
    const double rm = 0.5 * (b.ri[l] + b.rj[l]);
    double kn = 0, ks = 0, kr = 0;
    if constexpr (Law == ContactLaw::Linear) {
      // pair_stiffness (eqs. 6, 9)
      kn = series_factor * (b.kni[l] * b.knj[l] / (b.kni[l] + b.knj[l])) * rm;
      ks = series_factor * (b.ksi[l] * b.ksj[l] / (b.ksi[l] + b.ksj[l])) * rm;
      kr = beta * ks * rm * rm;
    }
    const double dist = std::sqrt(b.d2[l]);
    const double inv = 1.0 / dist;
    const double nx = b.dx[l] * inv, ny = b.dy[l] * inv, nz = b.dz[l] * inv;
    const double overlap = (b.ri[l] + b.rj[l]) - dist;
    const double ai = b.ri[l] - 0.5 * overlap, aj = b.rj[l] - 0.5 * overlap;
    if constexpr (Law == ContactLaw::HertzMindlin) {
      // hertz_mindlin_stiffness: E*, G*, R* in series, a = sqrt(R* Un); Fn = 4/3 E* a Un
      const double es = b.kni[l] * b.knj[l] / (b.kni[l] + b.knj[l]);
      const double gs = b.ksi[l] * b.ksj[l] / (b.ksi[l] + b.ksj[l]);
      const double rs = b.ri[l] * b.rj[l] / (b.ri[l] + b.rj[l]);
      const double a = std::sqrt(rs * overlap);
      kn = (4.0 / 3.0) * es * a;  // the secant Fn / Un
      ks = 8.0 * gs * a;
      kr = beta * ks * rm * rm;
    }
    // relative velocity of j's contact point w.r.t. i's: dv - (ai wi + aj wj) x n
    const double cx = ai * b.wix[l] + aj * b.wjx[l];
    const double cy = ai * b.wiy[l] + aj * b.wjy[l];
    const double cz = ai * b.wiz[l] + aj * b.wjz[l];
    const double vx = b.dvx[l] - (cy * nz - cz * ny);
    const double vy = b.dvy[l] - (cz * nx - cx * nz);
    const double vz = b.dvz[l] - (cx * ny - cy * nx);
    const double vn = vx * nx + vy * ny + vz * nz;
    const double dusx = (vx - vn * nx) * dt, dusy = (vy - vn * ny) * dt, dusz = (vz - vn * nz) * dt;
    const double rx = b.wjx[l] - b.wix[l], ry = b.wjy[l] - b.wiy[l], rz = b.wjz[l] - b.wiz[l];
    const double rn = rx * nx + ry * ny + rz * nz;
    const double dthx = (rx - rn * nx) * dt, dthy = (ry - rn * ny) * dt, dthz = (rz - rn * nz) * dt;
    const double twist =
        0.5 * dt *
        ((b.wix[l] + b.wjx[l]) * nx + (b.wiy[l] + b.wjy[l]) * ny + (b.wiz[l] + b.wjz[l]) * nz);
    // normal (eq. 5a)
    const double fn = kn * overlap;
    // tangential (eqs. 5b, 7)
    double ftx = b.ftx[l], fty = b.fty[l], ftz = b.ftz[l];
    carry(ftx, fty, ftz, nx, ny, nz, twist);
    if constexpr (Law == ContactLaw::HertzMindlin) {
      // mindlin_unload: the contact shrank over the step (dovl = -vn dt < 0)
      const double vdt = vn * dt;
      const double shrink = vdt > 0 ? std::sqrt(overlap / (overlap + vdt)) : 1.0;
      ftx *= shrink;
      fty *= shrink;
      ftz *= shrink;
    }
    ftx += ks * dusx;
    fty += ks * dusy;
    ftz += ks * dusz;
    const double cap = fn * tan_mu;
    const double f2 = ftx * ftx + fty * fty + ftz * ftz;
    const bool slide = f2 > cap * cap;
    const double fs = slide ? cap / std::sqrt(f2) : 1.0;
    ftx *= fs;
    fty *= fs;
    ftz *= fs;
    // rolling, the Moment Transfer Law (eqs. 8-14)
    double thx = b.thx[l], thy = b.thy[l], thz = b.thz[l];
    carry(thx, thy, thz, nx, ny, nz, twist);
    thx += dthx;
    thy += dthy;
    thz += dthz;
    const double tn = thx * nx + thy * ny + thz * nz;
    thx -= tn * nx;
    thy -= tn * ny;
    thz -= tn * nz;
    const double m_pl = eta * rm * fn;
    const double m_el2 = kr * kr * (thx * thx + thy * thy + thz * thz);
    const bool at_cap = m_el2 >= m_pl * m_pl;
    const bool moving = m_el2 > 0;
    const double ts = kr > 0 ? (at_cap ? (moving ? m_pl / std::sqrt(m_el2) : 0.0) : 1.0) : 0.0;
    thx *= ts;
    thy *= ts;
    thz *= ts;
    const double mx = kr * thx, my = kr * thy, mz = kr * thz;
    // results: force on i, torques (lever arm times n x ft, plus the rolling moment)
    const double qx = ny * ftz - nz * fty, qy = nz * ftx - nx * ftz, qz = nx * fty - ny * ftx;
    b.fx[l] = -fn * nx + ftx;
    b.fy[l] = -fn * ny + fty;
    b.fz[l] = -fn * nz + ftz;
    b.tix[l] = ai * qx + mx;
    b.tiy[l] = ai * qy + my;
    b.tiz[l] = ai * qz + mz;
    b.tjx[l] = aj * qx - mx;
    b.tjy[l] = aj * qy - my;
    b.tjz[l] = aj * qz - mz;
    b.ftx[l] = ftx;
    b.fty[l] = fty;
    b.ftz[l] = ftz;
    b.thx[l] = thx;
    b.thy[l] = thy;
    b.thz[l] = thz;
    b.fn[l] = fn;
    b.slide[l] = slide ? 1.0 : 0.0;
    b.plastic[l] = (kr > 0 && at_cap && moving) ? 1.0 : 0.0;
  }
}

template <ContactLaw Law>
void run(const ContactKernelArgs& a, const ContactKernelSink& out, int64_t s0, int64_t s1) {
  Block b;
  std::memset(static_cast<void*>(&b), 0, sizeof b);  // lanes past the last are finite
  const bool uniform = a.kn == nullptr;
  for (int l = 0; l < kBlock; ++l) {
    b.d2[l] = b.ri[l] = b.rj[l] = 1;
    b.kni[l] = b.knj[l] = uniform ? a.kn_all : 1.0;
    b.ksi[l] = b.ksj[l] = uniform ? a.ks_all : 1.0;
  }
  const double* __restrict x = a.x;
  const double* __restrict v = a.v;
  const double* __restrict w = a.w;
  const double* __restrict r = a.r;
  const double* __restrict kn = a.kn;
  const double* __restrict ks = a.ks;
  const uint32_t* __restrict pi = a.pi;
  const uint32_t* __restrict pj = a.pj;
  double* ring = out.ring;  // not restrict: the tile callback reads both
  const uint64_t mask = out.ring_mask;
  const int64_t k_end = a.row[s1];  // of the whole call: prefetches run across tiles
  const int64_t tile = out.tile > 0 ? out.tile : s1 - s0;
  for (int64_t t0 = s0; t0 < s1; t0 += tile) {
    const int64_t t1 = t0 + tile < s1 ? t0 + tile : s1;
    const int64_t k0 = a.row[t0], k1 = a.row[t1];
    // Row sums, in pair order. All start at zero (rows without a touching pair stay so);
    // each touching pair then adds to its i's sum in memory: no branch on where a row starts
    // (about every other pair, in no predictable pattern), and no dependency from one row to
    // the next (a register sum reset by a select would chain all of them).
    double* row_sum = out.row_sum;
    std::memset(static_cast<void*>(row_sum), 0, 6 * sizeof(double) * size_t(t1 - t0));
    for (int64_t kb = k0; kb < k1; kb += kBlock) {
      const int64_t ke = kb + kBlock < k1 ? kb + kBlock : k1;
      // 1. Distances; the touching pairs are packed to the front of the lanes. No branch on
      //    touching (about half the pairs are not, in no predictable order): separations are
      //    marked in a mask and handled after the loop.
      int n = 0;
      uint64_t separated = 0;
      for (int64_t k = kb; k < ke; ++k) {
        // What the pair one block ahead reads and writes on its j. In slot (cell row) order
        // the partners of consecutive spheres form a dozen streams, one per neighbour row
        // and array: more than the hardware follows once they leave the cache (large
        // samples), so they are asked for here.
        if (k + kAhead < k_end) {
          const size_t jp = pj[k + kAhead];
          __builtin_prefetch(x + 3 * jp, 0, 2);
          __builtin_prefetch(r + jp, 0, 2);
          __builtin_prefetch(v + 3 * jp, 0, 2);
          __builtin_prefetch(w + 3 * jp, 0, 2);
          // j's ring sum: its first pair of the step finds it where the slot of j - ring
          // size left it, long out of the first cache levels.
          __builtin_prefetch(ring + 6 * (jp & mask), 1, 2);
        }
        const uint32_t i = pi[k], j = pj[k];
        const double* xi = x + 3 * size_t(i);
        const double* xj = x + 3 * size_t(j);
        const double dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
        const double d2 = dx * dx + dy * dy + dz * dz;
        const double rs = r[i] + r[j];
        b.dx[n] = dx;
        b.dy[n] = dy;
        b.dz[n] = dz;
        b.d2[n] = d2;
        b.ri[n] = r[i];
        b.rj[n] = r[j];
        b.k[n] = static_cast<uint32_t>(k);
        const bool touch = d2 < rs * rs;
        separated |= uint64_t(!touch & (a.flags[k] != 0)) << (k - kb);
        n += touch;
      }
      for (; separated; separated &= separated - 1) separate(a, kb + __builtin_ctzll(separated));
      // 2. The rest of their inputs.
      for (int l = 0; l < n; ++l) {
        const size_t k = b.k[l];
        const size_t i = pi[k], j = pj[k];
        const double* vi = v + 3 * i;
        const double* vj = v + 3 * j;
        const double* wi = w + 3 * i;
        const double* wj = w + 3 * j;
        b.dvx[l] = vj[0] - vi[0];
        b.dvy[l] = vj[1] - vi[1];
        b.dvz[l] = vj[2] - vi[2];
        b.wix[l] = wi[0];
        b.wiy[l] = wi[1];
        b.wiz[l] = wi[2];
        b.wjx[l] = wj[0];
        b.wjy[l] = wj[1];
        b.wjz[l] = wj[2];
        b.ftx[l] = a.ft[3 * k];
        b.fty[l] = a.ft[3 * k + 1];
        b.ftz[l] = a.ft[3 * k + 2];
        b.thx[l] = a.theta[3 * k];
        b.thy[l] = a.theta[3 * k + 1];
        b.thz[l] = a.theta[3 * k + 2];
      }
      if (!uniform)
        for (int l = 0; l < n; ++l) {
          const size_t i = pi[b.k[l]], j = pj[b.k[l]];
          b.kni[l] = kn[i];
          b.knj[l] = kn[j];
          b.ksi[l] = ks[i];
          b.ksj[l] = ks[j];
        }
      // 3. The law over whole vectors of lanes (stale lanes hold finite values of earlier
      //    pairs and are not written back).
      const int lanes = (n + kLaneRound - 1) / kLaneRound * kLaneRound;
      evaluate_lanes<Law>(b, lanes, a.tan_mu, a.eta, a.dt, a.series_factor, a.beta);
      // 4. Results back to the pairs, into the row sum of i, and into j's ring sum (or its
      //    deferred entry).
      for (int l = 0; l < n; ++l) {
        const size_t k = b.k[l];
        double* ft = a.ft + 3 * k;
        ft[0] = b.ftx[l];
        ft[1] = b.fty[l];
        ft[2] = b.ftz[l];
        double* th = a.theta + 3 * k;
        th[0] = b.thx[l];
        th[1] = b.thy[l];
        th[2] = b.thz[l];
        double* sum = row_sum + 6 * size_t(pi[k] - t0);
        sum[0] += b.fx[l];
        sum[1] += b.fy[l];
        sum[2] += b.fz[l];
        sum[3] += b.tix[l];
        sum[4] += b.tiy[l];
        sum[5] += b.tiz[l];
        const uint32_t e = a.at_j[k];
        if (e == kInRing) {
          double* cj = ring + 6 * (pj[k] & mask);
          cj[0] += -b.fx[l];
          cj[1] += -b.fy[l];
          cj[2] += -b.fz[l];
          cj[3] += b.tjx[l];
          cj[4] += b.tjy[l];
          cj[5] += b.tjz[l];
        } else {
          double* cj = a.side + 6 * size_t(e);
          cj[0] = -b.fx[l];
          cj[1] = -b.fy[l];
          cj[2] = -b.fz[l];
          cj[3] = b.tjx[l];
          cj[4] = b.tjy[l];
          cj[5] = b.tjz[l];
        }
        a.fn[k] = b.fn[l];
        a.flags[k] = static_cast<uint8_t>(kTouching | (b.slide[l] != 0 ? kSliding : 0) |
                                          (b.plastic[l] != 0 ? kRollingPlastic : 0));
      }
    }
    if (out.done) out.done(out.ctx, t0, t1);
  }
}

}  // namespace

ContactKernel contact_kernel_entry(ContactLaw law) {
  return law == ContactLaw::HertzMindlin ? &run<ContactLaw::HertzMindlin>
                                         : &run<ContactLaw::Linear>;
}

}  // namespace triax::TRIAX_KERNEL_NS
