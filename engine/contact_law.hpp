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
#pragma once
#include <cmath>

#include "engine/material.hpp"
#include "engine/vec.hpp"

namespace triax {

// Parameters of the law that do not depend on the pair.
struct LawParameters {
  double tan_mu = 0;         // tan of the friction angle
  double beta = 0;           // rolling stiffness coefficient
  double eta = 0;            // plastic moment coefficient
  double series_factor = 1;  // 1: paper reading of eq. 6; 2: "full" reading
  static LawParameters from(const Material& m);
  static LawParameters for_walls(const Material& m, const WallMaterial& w);
};

// Stiffnesses of one pair (eq. 6, eq. 9).
struct PairStiffness {
  double kn = 0;      // N/m
  double ks = 0;      // N/m
  double kr = 0;      // N m / rad
  double r_mean = 0;  // m
};

// knA, knB, ksA, ksB are the particles' moduli (Pa); rA, rB radii (m).
inline PairStiffness pair_stiffness(const LawParameters& p, double knA, double knB, double ksA,
                                    double ksB, double rA, double rB) {
  PairStiffness s;
  s.r_mean = 0.5 * (rA + rB);
  s.kn = p.series_factor * (knA * knB / (knA + knB)) * s.r_mean;
  s.ks = p.series_factor * (ksA * ksB / (ksA + ksB)) * s.r_mean;
  s.kr = p.beta * s.ks * s.r_mean * s.r_mean;
  return s;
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

// Normal sub-model (eq. 5a): linear spring, no tension.
inline double normal_force(const PairStiffness& s, double overlap) {
  return overlap > 0 ? s.kn * overlap : 0.0;
}

// Tangential sub-model (eqs. 5b, 7). Returns true when sliding (at the Coulomb cap).
inline bool tangential_update(Vec3& ft, const ContactKinematics& k, const PairStiffness& s,
                              double fn, double tan_mu) {
  carry_in_plane(ft, k.n, k.twist);
  ft += s.ks * k.dus;
  const double cap = fn * tan_mu;
  const double f2 = ft.squaredNorm();
  if (f2 > cap * cap) {
    ft *= f2 > 0 ? cap / std::sqrt(f2) : 0.0;
    return true;
  }
  return false;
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
  out.sliding = tangential_update(h.ft, k, s, out.fn, p.tan_mu);
  out.rolling_plastic = rolling_update(h.theta, out.moment_on_a, k, s, out.fn, p.eta);
  out.force_on_a = -out.fn * k.n + h.ft;
  return out;
}

}  // namespace triax
