// A plain, immutable picture of the engine state that renderers and writers consume
// without touching engine internals. Particles are listed by their stable id (the index
// they had when the world was built), whatever order the engine keeps them in.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/vec.hpp"

namespace triax {

// One contact between two spheres (ids), forces as acting on sphere `a`.
struct SnapshotContact {
  uint32_t a = 0, b = 0;
  Vec3 normal = Vec3::Zero();  // unit, from a towards b
  double fn = 0;               // normal force magnitude (N), >= 0
  Vec3 ft = Vec3::Zero();      // shear force on a (N), in the contact plane
  Vec3 moment = Vec3::Zero();  // rolling moment on a (N m)
  double rolling_ratio = 0;    // |M| / (eta r |Fn|), 1 when rolling-plastic
  bool sliding = false;        // |Ft| at the Coulomb cap
};

// An axis-aligned wall plane: points x with x[axis] == position, normal pointing into
// the sample (+1 for the min side, -1 for the max side).
struct SnapshotWall {
  int axis = 0;         // 0 = x, 1 = y, 2 = z
  int side = 0;         // 0 = min face, 1 = max face
  double position = 0;  // m
  double force = 0;     // total normal force on the wall (N), compression positive
  double stress = 0;    // force / current area (Pa)
};

struct SnapshotObservables {
  double kinetic_energy = 0;    // J
  double unbalanced_ratio = 0;  // mean |resultant| / mean |contact force|
  double coordination = 0;      // 2 * sphere contacts / particles
  int64_t contacts = 0;         // sphere-sphere contacts in touch
  int64_t sliding = 0;          // contacts at the Coulomb cap
  int64_t rolling_plastic = 0;  // contacts at the plastic rolling limit
};

// Test-level information a HUD needs; filled by the triaxial driver, zero otherwise.
struct SnapshotTestState {
  std::string stage;              // "generation", "isotropic", "shear", "done"
  double axial_strain = 0;        // eps1, compression positive
  double volumetric_strain = 0;   // epsv, compression positive
  double sigma1 = 0, sigma3 = 0;  // Pa
  double deviator = 0;            // q = sigma1 - sigma3 (Pa)
};

struct Snapshot {
  int64_t step = 0;
  double time = 0;                        // s
  std::vector<Vec3> positions;            // m, by id
  std::vector<double> radii;              // m, by id
  std::vector<Quat> orientations;         // by id
  std::vector<Vec3> velocities;           // m/s, by id
  std::vector<Vec3> angular_velocities;   // rad/s, by id
  std::vector<SnapshotContact> contacts;  // sphere-sphere contacts in touch
  std::array<SnapshotWall, 6> walls{};    // order: x-, x+, y-, y+, z-, z+
  SnapshotObservables observables;
  SnapshotTestState test;
};

}  // namespace triax
