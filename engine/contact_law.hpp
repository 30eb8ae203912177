// The contact law of the paper (§2-4), composed of three sub-models shared by
// sphere-sphere and sphere-wall contacts (LAMMPS granular style):
//   normal:     Fn = Kn Un, no tension                                   (eq. 5a)
//   tangential: incremental dFt = Ks dUs, kept in the contact plane, Coulomb cap
//               |Ft| <= |Fn| tan(mu)                                      (eqs. 5b, 7)
//   rolling:    theta_r accumulated from the relative rolling rotation, M = kr theta_r
//               with kr = beta Ks r^2, capped at Mpl = eta r |Fn|, theta_r reset to the
//               cap along the same direction                              (eqs. 1-4, 8-14)
// Stiffnesses are springs in series with the mean radius r = (rA + rB)/2 (eqs. 2, 6).
// Per-contact history (shear force, rolling rotation) is separate from the parameters.
//
// The Hertz-Mindlin law (Material::contact_law) replaces the normal and tangential springs
// by their elastic-sphere values at the current overlap Un (LAMMPS granular hertz/material
// and mindlin_rescale/force), with a = sqrt(R* Un) the contact radius:
//   normal:     Fn = 4/3 E* a Un = 4/3 E* sqrt(R*) Un^3/2, no tension
//   tangential: Ks = 8 G* a; incremental dFt = Ks dUs, the same Coulomb cap; when the
//               contact unloads (a shrinks) the shear force is first scaled by a/a_prev
//   rolling:    unchanged, kr = beta Ks r^2 with the current Ks, Mpl = eta r |Fn|
// with 1/E* = (1 - nuA^2)/EA + (1 - nuB^2)/EB, 1/G* = (2 - nuA)/GA + (2 - nuB)/GB,
// R* = rA rB / (rA + rB) (a wall is a flat of the grain's material: R* = r).
#pragma once
#include <cmath>

#include "engine/material.hpp"
#include "engine/vec.hpp"

namespace triax {

// Parameters of the law that do not depend on the pair.
struct LawParameters {
  ContactLaw law = ContactLaw::Linear;
  double tan_mu = 0;         // tan of the friction angle
  double beta = 0;           // rolling stiffness coefficient
  double eta = 0;            // plastic moment coefficient
  double series_factor = 1;  // 1: paper reading of eq. 6; 2: "full" reading (linear law)
  static LawParameters from(const Material& m);
  static LawParameters for_walls(const Material& m, const WallMaterial& w);
};

// Stiffnesses of one pair (eq. 6, eq. 9), or of a Hertz-Mindlin contact at its overlap.
struct PairStiffness {
  double kn = 0;         // N/m, dFn/dUn (the time step and the wall servo use it)
  double ks = 0;         // N/m
  double kr = 0;         // N m / rad
  double r_mean = 0;     // m
  double kn_secant = 0;  // N/m, Fn / Un: kn for the linear law, 2/3 kn for Hertz
};

// The particles' moduli: what pair_stiffness and the force kernel combine in series.
struct ParticleModuli {
  double kn = 0, ks = 0;  // Pa
};
// Linear law: kn and ks = alpha kn. Hertz-Mindlin: E/(1 - nu^2) and G/(2 - nu) with
// G = E/(2(1 + nu)), whose series combinations are E* and G*.
inline ParticleModuli particle_moduli(const Material& m) {
  if (m.contact_law == ContactLaw::HertzMindlin)
    return {m.young / (1.0 - m.poisson * m.poisson),
            m.young / (2.0 * (1.0 + m.poisson) * (2.0 - m.poisson))};
  return {m.kn, m.alpha * m.kn};
}

// a b / (a + b): springs in series, E* and G* from the moduli, R* from the radii.
inline double in_series(double a, double b) {
  return a * b / (a + b);
}

// knA, knB, ksA, ksB are the particles' moduli (Pa); rA, rB radii (m). Linear law.
inline PairStiffness pair_stiffness(const LawParameters& p, double knA, double knB, double ksA,
                                    double ksB, double rA, double rB) {
  PairStiffness s;
  s.r_mean = 0.5 * (rA + rB);
  s.kn = p.series_factor * (knA * knB / (knA + knB)) * s.r_mean;
  s.ks = p.series_factor * (ksA * ksB / (ksA + ksB)) * s.r_mean;
  s.kr = p.beta * s.ks * s.r_mean * s.r_mean;
  s.kn_secant = s.kn;
  return s;
}

// Hertz-Mindlin stiffnesses at overlap Un > 0 from E*, G* (Pa), R* and the MTL's mean
// radius r (m): a = sqrt(R* Un), dFn/dUn = 2 E* a, Fn/Un = 4/3 E* a, Ks = 8 G* a.
inline PairStiffness hertz_mindlin_stiffness(const LawParameters& p, double e_star, double g_star,
                                             double r_star, double r_mean, double overlap) {
  PairStiffness s;
  s.r_mean = r_mean;
  const double a = std::sqrt(r_star * overlap);
  s.kn = 2.0 * e_star * a;
  s.kn_secant = (4.0 / 3.0) * e_star * a;
  s.ks = 8.0 * g_star * a;
  s.kr = p.beta * s.ks * r_mean * r_mean;
  return s;
}

// The stiffnesses of a sphere-sphere contact at overlap Un under either law.
inline PairStiffness contact_stiffness(const LawParameters& p, double knA, double knB, double ksA,
                                       double ksB, double rA, double rB, double overlap) {
  if (p.law == ContactLaw::HertzMindlin)
    return hertz_mindlin_stiffness(p, in_series(knA, knB), in_series(ksA, ksB), in_series(rA, rB),
                                   0.5 * (rA + rB), overlap);
  return pair_stiffness(p, knA, knB, ksA, ksB, rA, rB);
}

// A sphere on a wall: the wall acts as a sphere of the particle's own moduli and radius
// (linear law: Kn = kn r / 2 in the paper reading), or as a flat of the grain's material
// (Hertz-Mindlin: E*, G* of two like grains, R* = r).
inline PairStiffness wall_stiffness(const LawParameters& p, double kn, double ks, double r,
                                    double overlap) {
  if (p.law == ContactLaw::HertzMindlin)
    return hertz_mindlin_stiffness(p, in_series(kn, kn), in_series(ks, ks), r, r, overlap);
  return pair_stiffness(p, kn, kn, ks, ks, r, r);
}

// History one contact carries across steps while it exists.
struct ContactHistory {
  Vec3 ft = Vec3::Zero();     // shear force on particle A (N)
  Vec3 theta = Vec3::Zero();  // rolling rotation of B relative to A (rad), in the plane
};

// Kinematics of one step at one contact; A is "i", B is "j" (a wall is a B that does not
// rotate). n points from A to B.
struct ContactKinematics {
  Vec3 n;          // unit normal A -> B
  double overlap;  // Un > 0 when in touch (m)
  Vec3 dus;        // relative tangential displacement of B's contact point w.r.t. A (m)
  Vec3 dtheta;     // relative rotation increment of B w.r.t. A in the contact plane (rad)
  double twist;    // rotation of the pair about n during the step (rad), for objectivity
  // Change of the overlap over the step, -(relative normal velocity) dt (m): the
  // Hertz-Mindlin shear force shrinks with the contact when it is negative.
  double dovl = 0;
};

struct ContactOutcome {
  Vec3 force_on_a;   // total contact force on A (N)
  Vec3 moment_on_a;  // rolling moment on A (N m); B receives the opposite
  double fn;         // normal force magnitude (N)
  bool sliding;
  bool rolling_plastic;
};

// Moves a history vector along with the contact plane: rotation about n by `twist`, then
// projection on the new plane keeping its length (first-order rigid rotation). The length
// is restored with one Newton step for 1/sqrt instead of a square root: the per-step
// change is tiny (of the order of the squared rotation angle).
inline void carry_in_plane(Vec3& h, const Vec3& n, double twist) {
  const double len2 = h.squaredNorm();
  if (len2 == 0) return;
  h += twist * n.cross(h);
  h -= h.dot(n) * n;
  const double now2 = h.squaredNorm();
  if (now2 > 0) {
    const double x = len2 / now2;                          // wanted squared scale, close to 1
    h *= 0.5 * (1.0 + x) - 0.125 * (x - 1.0) * (x - 1.0);  // sqrt(x) to O((x-1)^3)
  }
}

// Normal sub-model (eq. 5a): linear spring, no tension; the Hertz force through its
// secant stiffness at this overlap.
inline double normal_force(const PairStiffness& s, double overlap) {
  return overlap > 0 ? s.kn_secant * overlap : 0.0;
}

// Hertz-Mindlin, before the increment: a contact that unloads keeps its elastic shear
// displacement Ft/Ks, so the force shrinks with Ks, by a/a_prev = sqrt(Un/Un_prev)
// (LAMMPS mindlin_rescale/force). Without it an unloading contact would keep Ft while Ks
// falls, and the stored energy Ft^2/(2 Ks) would grow: energy made from nothing in every
// load-unload cycle (Thornton et al. 2013). Un_prev = Un - dovl from the normal velocity
// that moved the spheres over the last step: no per-contact history is needed.
inline void mindlin_unload(Vec3& ft, const ContactKinematics& k) {
  if (k.dovl < 0) ft *= std::sqrt(k.overlap / (k.overlap - k.dovl));
}

// Tangential sub-model (eqs. 5b, 7), once the history is in the contact plane: the
// increment, then the Coulomb cap. Returns true when sliding (at the cap).
inline bool increment_and_cap(Vec3& ft, const ContactKinematics& k, const PairStiffness& s,
                              double fn, double tan_mu) {
  ft += s.ks * k.dus;
  const double cap = fn * tan_mu;
  const double f2 = ft.squaredNorm();
  if (f2 > cap * cap) {
    ft *= f2 > 0 ? cap / std::sqrt(f2) : 0.0;
    return true;
  }
  return false;
}
// The linear law's tangential sub-model: history carried with the plane, increment, cap.
inline bool tangential_update(Vec3& ft, const ContactKinematics& k, const PairStiffness& s,
                              double fn, double tan_mu) {
  carry_in_plane(ft, k.n, k.twist);
  return increment_and_cap(ft, k, s, fn, tan_mu);
}

// Rolling sub-model, the Moment Transfer Law (eqs. 8-14). Writes the moment on A and
// returns true when at the plastic limit.
inline bool rolling_update(Vec3& theta, Vec3& moment, const ContactKinematics& k,
                           const PairStiffness& s, double fn, double eta) {
  if (s.kr <= 0) {
    theta.setZero();
    moment.setZero();
    return false;
  }
  carry_in_plane(theta, k.n, k.twist);
  theta += k.dtheta;
  theta -= theta.dot(k.n) * k.n;  // rolling acts in the contact plane only
  const double m_pl = eta * s.r_mean * fn;
  const double m_el2 = s.kr * s.kr * theta.squaredNorm();
  if (m_el2 >= m_pl * m_pl) {
    // eq. 14: moment at the limit, theta_r reset to Mpl / kr along the same direction
    const double m_el = std::sqrt(m_el2);
    theta *= m_el > 0 ? m_pl / m_el : 0.0;
    moment = s.kr * theta;
    return m_el > 0;
  }
  moment = s.kr * theta;
  return false;
}

// The composed law for a contact in touch (overlap > 0).
inline ContactOutcome evaluate_contact(const LawParameters& p, const PairStiffness& s,
                                       const ContactKinematics& k, ContactHistory& h) {
  ContactOutcome out;
  out.fn = normal_force(s, k.overlap);
  if (p.law == ContactLaw::HertzMindlin) {
    carry_in_plane(h.ft, k.n, k.twist);
    mindlin_unload(h.ft, k);
    out.sliding = increment_and_cap(h.ft, k, s, out.fn, p.tan_mu);
  } else {
    out.sliding = tangential_update(h.ft, k, s, out.fn, p.tan_mu);
  }
  out.rolling_plastic = rolling_update(h.theta, out.moment_on_a, k, s, out.fn, p.eta);
  out.force_on_a = -out.fn * k.n + h.ft;
  return out;
}

}  // namespace triax
