// Closed forms of the lessons for the law as implemented (contact_law.hpp): a sphere of
// radius R on a wall acts as a contact with a like sphere of mean radius R (eq. 2), so its
// plastic rolling moment is eta R |Fn| while its friction force acts at the distance d from
// the centre to the wall, d = R - Un with Un = Fn / Kn the overlap. Rolling without slip
// means v = omega d. For d = R these are the textbook results ((5/7) eta g, 7 v0^2 /
// (10 eta g), (5/7) g sin(theta), tan(theta) = eta); the differences are of order Un / R.
#pragma once
#include <cmath>

namespace triax::closed_form {

// Rolling ball, plastic regime: m a = F, I a / d = -d F - eta R Fn with Fn = m g, I = 2/5 m R^2:
// a = eta g R d / (0.4 R^2 + d^2).
inline double rolling_deceleration(double eta, double g, double R, double d) {
  return eta * g * R * d / (0.4 * R * R + d * d);
}
// Distance to the turning point, from the energy balance: the kinetic energy 1/2 (m + I/d^2)
// v0^2 goes into plastic work eta R Fn (phi - theta_c) plus the elastic energy 1/2 Mpl
// theta_c left in the rolling spring, phi the angle rolled and theta_c = Mpl / kr the
// elastic rotation at the cap: s = d phi = v0^2 / (2 a) + d theta_c / 2.
inline double rolling_stop_distance(double v0, double eta, double g, double R, double d,
                                    double theta_c) {
  return v0 * v0 / (2 * rolling_deceleration(eta, g, R, d)) + 0.5 * d * theta_c;
}
// Textbook forms (d = R, no elastic part).
inline double textbook_deceleration(double eta, double g) {
  return 5.0 / 7.0 * eta * g;
}
inline double textbook_stop_distance(double v0, double eta, double g) {
  return 7.0 * v0 * v0 / (10.0 * eta * g);
}

// Incline (gravity tilted by theta from the wall's normal). Frictionless: slides with
// g sin(theta). With friction, no rolling resistance, no slip: a = g sin(theta) d^2 / (d^2 +
// 0.4 R^2) (needs tan(theta) <= mu (d^2 + 0.4 R^2) / (0.4 R^2)).
inline double slide_acceleration(double g, double tilt) {
  return g * std::sin(tilt);
}
inline double roll_acceleration(double g, double tilt, double R, double d) {
  return g * std::sin(tilt) * d * d / (d * d + 0.4 * R * R);
}
// With rolling resistance past the threshold: a = g (sin - eta (R / d) cos) d^2 / (d^2 +
// 0.4 R^2); below it the ball stays.
inline double plastic_roll_acceleration(double g, double tilt, double eta, double R, double d) {
  return g * (std::sin(tilt) - eta * (R / d) * std::cos(tilt)) * d * d / (d * d + 0.4 * R * R);
}
// Threshold: static balance needs the moment d m g sin(theta) <= eta R m g cos(theta), so
// tan(theta*) = eta R / d(theta*), d = R - m g cos(theta*) / Kn (solved by iteration).
inline double rolling_threshold(double eta, double R, double m, double g, double kn_pair) {
  double t = std::atan(eta);
  for (int k = 0; k < 50; ++k) t = std::atan(eta * R / (R - m * g * std::cos(t) / kn_pair));
  return t;
}

// One contact, elastic-perfectly-plastic rolling (eqs. 8-14): the loop between +A and -A
// (A > theta_c = Mpl / kr) encloses 4 Mpl (A - theta_c).
inline double loop_area(double m_pl, double amplitude, double theta_c) {
  return 4 * m_pl * (amplitude - theta_c);
}

}  // namespace triax::closed_form
