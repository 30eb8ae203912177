// The body of the integration pass (integration_kernel.hpp), included once per instruction
// set by kernels*.cpp with TRIAX_KERNEL_NS naming the namespace of that build.
#ifndef TRIAX_KERNEL_NS
#error "define TRIAX_KERNEL_NS before including integration_kernel_body.inc"
#endif

#include <cmath>
#include <cstring>

#include "engine/integration_kernel.hpp"

namespace triax::TRIAX_KERNEL_NS {

namespace {

// Cundall's local non-viscous damping: the component is reduced by damping |f| against the
// direction of motion (none when at rest). A select, not a branch: signs are random.
inline double damped(double f, double v, double damping) {
  const double d = std::copysign(damping * std::abs(f), v);
  return f - (v != 0 ? d : 0.0);
}

template <bool kGravity>
IntegrationResult integrate_range(const IntegrationArgs& a, int64_t s0, int64_t s1) {
  double* __restrict x = a.x;
  double* __restrict v = a.v;
  double* __restrict w = a.w;
  double* __restrict q = a.q;
  const double* __restrict f = a.f;
  const double* __restrict t = a.t;
  const double* __restrict x0 = a.x0;
  const double* __restrict inv_m = a.inv_m;
  const double* __restrict inv_i = a.inv_i;
  const double* __restrict r = a.r;
  const double dt = a.dt, damping = a.damping;
  const double gx = a.g[0], gy = a.g[1], gz = a.g[2];
  // Non-negative doubles order like their bit patterns as integers: the maximum is taken on
  // those, a reduction the compiler vectorises (and exact, as a maximum is).
  int64_t max_bits = 0;
  int64_t bad = 0;
#pragma GCC ivdep
  for (int64_t s = s0; s < s1; ++s) {
    double fx = f[3 * s], fy = f[3 * s + 1], fz = f[3 * s + 2];
    if constexpr (kGravity) {  // m g; none on kinematic particles (inv_m = 0)
      const bool weighs = inv_m[s] > 0;
      fx += weighs ? gx / inv_m[s] : 0.0;
      fy += weighs ? gy / inv_m[s] : 0.0;
      fz += weighs ? gz / inv_m[s] : 0.0;
    }
    const double cm = dt * inv_m[s];
    const double vx = v[3 * s] + cm * damped(fx, v[3 * s], damping);
    const double vy = v[3 * s + 1] + cm * damped(fy, v[3 * s + 1], damping);
    const double vz = v[3 * s + 2] + cm * damped(fz, v[3 * s + 2], damping);
    v[3 * s] = vx;
    v[3 * s + 1] = vy;
    v[3 * s + 2] = vz;
    const double px = x[3 * s] + dt * vx, py = x[3 * s + 1] + dt * vy, pz = x[3 * s + 2] + dt * vz;
    x[3 * s] = px;
    x[3 * s + 1] = py;
    x[3 * s + 2] = pz;
    const double ci = dt * inv_i[s];
    const double wx = w[3 * s] + ci * damped(t[3 * s], w[3 * s], damping);
    const double wy = w[3 * s + 1] + ci * damped(t[3 * s + 1], w[3 * s + 1], damping);
    const double wz = w[3 * s + 2] + ci * damped(t[3 * s + 2], w[3 * s + 2], damping);
    w[3 * s] = wx;
    w[3 * s + 1] = wy;
    w[3 * s + 2] = wz;
    // q' = q + dt/2 (0, w) q, renormalised by one Newton step for 1/sqrt (|q|^2 = 1 +
    // O((w dt)^2)); first order: spheres need the orientation only to show rotations.
    const double ux = 0.5 * dt * wx, uy = 0.5 * dt * wy, uz = 0.5 * dt * wz;
    const double ax = q[4 * s], ay = q[4 * s + 1], az = q[4 * s + 2], aw = q[4 * s + 3];
    const double qw = aw - (ux * ax + uy * ay + uz * az);
    const double qx = ax + aw * ux + (uy * az - uz * ay);
    const double qy = ay + aw * uy + (uz * ax - ux * az);
    const double qz = az + aw * uz + (ux * ay - uy * ax);
    const double inv_len = 0.5 * (3.0 - (qw * qw + (qx * qx + qy * qy + qz * qz)));
    q[4 * s] = qx * inv_len;
    q[4 * s + 1] = qy * inv_len;
    q[4 * s + 2] = qz * inv_len;
    q[4 * s + 3] = qw * inv_len;
    const double dx = px - x0[3 * s], dy = py - x0[3 * s + 1], dz = pz - x0[3 * s + 2];
    const double d2 = dx * dx + dy * dy + dz * dz;
    int64_t bits;
    std::memcpy(&bits, &d2, sizeof bits);
    max_bits = bits > max_bits ? bits : max_bits;  // a NaN is caught below
    // Moving more than half a radius in one step, or not a number: blown up.
    const double step2 = (vx * vx + vy * vy + vz * vz) * dt * dt;
    const double turn2 = (wx * wx + wy * wy + wz * wz) * dt * dt;
    bad |= int64_t(!(step2 < 0.25 * r[s] * r[s])) | int64_t(!(turn2 < 0.25));
  }
  IntegrationResult out;
  std::memcpy(&out.max_disp2, &max_bits, sizeof max_bits);
  out.blown_up = bad != 0;
  return out;
}

// Without gravity (triaxial tests) the loop has no branch at all.
IntegrationResult integrate(const IntegrationArgs& a, int64_t s0, int64_t s1) {
  return a.gravity ? integrate_range<true>(a, s0, s1) : integrate_range<false>(a, s0, s1);
}

}  // namespace

IntegrationKernel integration_kernel_entry() {
  return &integrate;
}

}  // namespace triax::TRIAX_KERNEL_NS
