#include "engine/contact_law.hpp"

#include <numbers>

namespace triax {

namespace {
double tan_deg(double deg) {
  return std::tan(deg * std::numbers::pi / 180.0);
}
double series(StiffnessReading r) {
  return r == StiffnessReading::Full ? 2.0 : 1.0;
}
}  // namespace

LawParameters LawParameters::from(const Material& m) {
  LawParameters p;
  p.law = m.contact_law;
  p.tan_mu = tan_deg(m.mu_deg);
  p.beta = m.beta;
  p.eta = m.eta;
  p.series_factor = series(m.stiffness_reading);
  return p;
}

LawParameters LawParameters::for_walls(const Material& m, const WallMaterial& w) {
  LawParameters p = from(m);
  p.tan_mu = tan_deg(w.mu_deg);
  if (!w.rolling) p.beta = 0;
  return p;
}

}  // namespace triax
