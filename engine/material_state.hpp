// The Material's continuous parameters as one array, in one order, for the engine's state
// (World and TriaxialTest both store the live values).
#pragma once
#include <vector>

#include "engine/material.hpp"

namespace triax {

inline constexpr size_t kMaterialStateDoubles = 7;

inline std::vector<double> material_state(const Material& m) {
  return {m.kn, m.alpha, m.mu_deg, m.beta, m.eta, m.density, m.damping};
}

// `v` has kMaterialStateDoubles values (the state reader checks the count).
inline void set_material_state(Material& m, const std::vector<double>& v) {
  m.kn = v[0];
  m.alpha = v[1];
  m.mu_deg = v[2];
  m.beta = v[3];
  m.eta = v[4];
  m.density = v[5];
  m.damping = v[6];
}

}  // namespace triax
