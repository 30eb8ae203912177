// The DEM engine state and its explicit time step. Owns particles, walls and contacts;
// knows nothing of tests, rendering or files. A step is:
//   [rebuild neighbour list if needed] -> one pass over the particles (parallel in static
//   chunks): contact forces of a tile of rows, then for the tile's particles the
//   fixed-order sum of their forces, their wall contacts and the leapfrog step with
//   Cundall damping (ContactStore explains the order) -> wall totals (serial, fixed order).
// No step depends on the thread count: 1 and N threads give bitwise identical states.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

#include "engine/contact_kernel.hpp"
#include "engine/contact_law.hpp"
#include "engine/contact_store.hpp"
#include "engine/integration_kernel.hpp"
#include "engine/material.hpp"
#include "engine/pair_search.hpp"
#include "engine/particles.hpp"
#include "engine/snapshot.hpp"
#include "engine/state_archive.hpp"
#include "engine/thread_pool.hpp"
#include "engine/walls.hpp"

namespace triax {

struct MemoryUse {  // bytes held by the state arrays
  size_t particles = 0, contacts = 0, walls = 0, grid = 0;
  size_t total() const { return particles + contacts + walls + grid; }
};

struct StepTimings {     // accumulated seconds, for benchmarks
  double detection = 0;  // neighbour-list rebuilds
  // The two run interleaved, tile by tile: the pass's time is split by the threads' own
  // clocks of the two parts.
  double forces = 0;       // sphere-sphere contact law
  double integration = 0;  // sums + sphere-wall contacts + leapfrog, per particle
  double walls = 0;        // wall force totals and wall motion
  int64_t rebuilds = 0;
  // detection split by rebuild phase
  struct Rebuild {
    double order = 0;      // cell grid and the new slot order
    double history = 0;    // contact history carried to the new pairs
    double permute = 0;    // particle arrays reordered
    double pairs = 0;      // candidate pairs
    double adjacency = 0;  // each particle's row, and the plan of the particle pass
    double walls = 0;      // wall candidates and their history
  } rebuild;
};

class World {
 public:
  World(const Material& material, const WallMaterial& wall_material = {});

  // -- building
  uint32_t add_particle(const Vec3& x, double radius);  // returns the stable id
  // Places the six walls on the box faces and activates them.
  void set_box(const Vec3& lo, const Vec3& hi) {
    walls_.set_box(lo, hi);
    for (auto& w : walls_.w) w.active = true;
    need_rebuild_ = true;
  }
  void set_gravity(const Vec3& g) { gravity_ = g; }
  void set_threads(int threads) { threads_ = std::min(threads, 64); }  // 0: all cores
  void set_skin(double skin);                                          // m; default 0.1 r_min
  // Fewest items (pairs, particles) per thread in a parallel phase; below, it runs inline.
  void set_parallel_grain(int64_t grain) { grain_ = std::max<int64_t>(grain, 1); }
  void set_dt(double dt) { dt_ = dt; }
  // Farthest j - i of a pair whose j is summed in a thread's ring (default: a ring of 6 MB);
  // farther ones defer their j (ContactStore). Results do not depend on it; tests use it.
  void set_max_ring_span(uint32_t span) {
    max_ring_span_ = span;
    c_.plan_parts = 0;  // plan again before the next step
  }
  // Instruction set of the force pass (default: the widest this CPU runs). Results do not
  // depend on it; benchmarks and tests choose it.
  void set_isa(Isa isa) { isa_ = isa_supported(isa) ? isa : Isa::Baseline; }
  Isa isa() const { return isa_; }

  // -- parameters that may change between steps
  void set_material(const Material& m);  // friction, rolling, damping, density ...
  const Material& material() const { return material_; }
  const WallMaterial& wall_material() const { return wall_material_; }
  // Multiplies every radius (and mass, inertia) by `factor` (sample growth).
  void scale_radii(double factor);
  // Sets the radius of one particle by id (overlap removal after growth).
  void set_radius(uint32_t id, double r);
  // Per-particle stiffness moduli (Pa) and state, by id. Linear law: kn, ks; Hertz-Mindlin:
  // E/(1 - nu^2) and G/(2 - nu) (particle_moduli), whose series combinations are E*, G*.
  void set_stiffness(uint32_t id, double kn, double ks);
  void set_velocity(uint32_t id, const Vec3& v, const Vec3& w);
  void set_position(uint32_t id, const Vec3& x);
  // A kinematic particle moves with the velocity and spin given here whatever acts on it
  // (infinite mass and inertia, no weight): imposed motions and fixed grains. Its contacts
  // act on the others as usual. set_velocity changes its imposed motion.
  void set_kinematic(uint32_t id, const Vec3& v, const Vec3& w);
  bool is_kinematic(uint32_t id) const { return id < kinematic_.size() && kinematic_[id]; }
  Vec3 position(uint32_t id) const { return p_.x[slot_of_id_[id]]; }
  Vec3 velocity(uint32_t id) const { return p_.v[slot_of_id_[id]]; }
  Vec3 angular_velocity(uint32_t id) const { return p_.w[slot_of_id_[id]]; }
  double mass(uint32_t id) const { return 1.0 / p_.inv_m[slot_of_id_[id]]; }
  double inertia(uint32_t id) const { return 1.0 / p_.inv_i[slot_of_id_[id]]; }

  // -- stepping
  void step();
  void steps(int64_t n) {
    for (int64_t k = 0; k < n; ++k) step();
  }
  // sqrt(m / K) over particles for translation and rotation, K the stiffness of their
  // contacts (a single contact's for isolated particles). Hertz-Mindlin: each contact's
  // stiffness at twice its overlap, and at least at kHertzReferenceOverlap R*.
  double critical_time_step() const;
  static constexpr double kHertzReferenceOverlap = 1e-3;

  // -- observation
  SnapshotObservables observables() const;
  Snapshot snapshot() const;
  double kinetic_energy() const;
  double solid_volume() const;
  double porosity() const { return 1.0 - solid_volume() / walls_.volume(); }
  double max_overlap_ratio() const;  // max over touching pairs of Un / min(rA, rB)

  int64_t step_count() const { return step_; }
  double time() const { return time_; }
  double dt() const { return dt_; }
  double skin() const { return skin_; }
  int threads() const;
  size_t particle_count() const { return p_.size(); }
  WallSet& walls() { return walls_; }
  const WallSet& walls() const { return walls_; }
  const Particles& particles() const { return p_; }
  Particles& particles() { return p_; }
  const ContactStore& contacts() const { return c_; }
  // Sphere-wall contact entries (by slot) of the last step: fn, history and flags.
  const WallContacts& wall_contact_list() const { return wc_; }
  const std::vector<uint32_t>& slot_of_id() const { return slot_of_id_; }
  const StepTimings& timings() const { return timings_; }
  MemoryUse memory_use() const;
  void reset_timings() { timings_ = {}; }
  // Forces a neighbour-list rebuild before the next step (positions or radii changed).
  void invalidate_neighbors() { need_rebuild_ = true; }

  // -- checkpoints (world_state.cpp): every array and value the next step reads, under
  // `prefix` ("world/..."): particles in slot order with their half-step velocities, the
  // Verlet list with its history and rebuild bookkeeping, wall contacts, walls. Loading
  // replaces the whole state (thread count, ISA and grain stay this world's: results do
  // not depend on them); the next steps are then bitwise those of the saved world.
  void save_state(StateWriter& out, const std::string& prefix) const;
  void load_state(const StateReader& in, const std::string& prefix);  // throws StateError

 private:
  void rebuild();
  // The particle pass (ContactStore): per chunk of slots, a tile of rows through the
  // force kernel, then each of the tile's slots takes its pair forces (fixed order), its
  // wall contacts and its leapfrog step; the deferred slots last.
  void advance_particles();
  static void finish_tile(void* context, int64_t t0, int64_t t1);
  void wall_contacts(uint32_t e0, uint32_t e1);  // wall contact entries [e0, e1)
  // Sums, wall contacts and step of the deferred slots deferred[d], d in [ds, ds_end)
  // (ascending), once `progress` (if any) has passed the last of them.
  IntegrationResult finish_deferred(const uint32_t* ds, const uint32_t* ds_end,
                                    const IntegrationArgs& ia, IntegrationKernel integrate,
                                    const std::atomic<int64_t>* progress);
  ContactKernelArgs contact_args();
  IntegrationArgs integration_args();
  void sum_wall_forces();
  void check_skin();  // flags a rebuild once motion and growth have used the skin
  void check_blowup(int64_t slot, const char* what) const;

  Material material_;
  WallMaterial wall_material_;
  LawParameters law_, wall_law_;
  Particles p_;
  ContactStore c_;
  WallContacts wc_;
  std::array<double, 6> wall_pos_rebuild_{};
  WallSet walls_;
  PairSearch search_;  // slot order and candidate pairs
  // Slots per tile of the particle pass: its rows' sums and its particles stay in the
  // first cache levels between the force kernel and the integration.
  static constexpr int64_t kTile = 256;
  // A ring covers pairs up to this j - i (131,072 entries, 6 MB, with the tile); farther
  // partners (a sample much larger than a million spheres) defer their j.
  static constexpr uint32_t kMaxRingSpan = (1u << 17) - kTile;
  uint32_t max_ring_span_ = kMaxRingSpan;
  struct PassScratch {  // per thread of the pass; zero between steps, not state
    std::vector<ContactStore::Contribution> ring, row_sum;
  };
  std::vector<PassScratch> scratch_;
  PoolHandle pool_;  // not part of the state: copies make their own
  std::vector<uint32_t> slot_of_id_;
  std::vector<uint8_t> kinematic_;  // by id; empty while there is none
  void keep_kinematic();            // inverse mass and inertia of kinematic particles: 0
  Vec3 gravity_ = Vec3::Zero();
  double dt_ = 1e-5;
  double skin_ = -1;
  int threads_ = 0;
  int64_t grain_ = 2048;
  Isa isa_ = best_isa();
  int64_t step_ = 0;
  double time_ = 0;
  bool need_rebuild_ = true;
  double max_disp2_ = 0;  // since the last rebuild
  double grown_ = 0;      // largest radius growth since the last rebuild (m)
  double wall_move_ = 0;  // largest wall travel since the last rebuild (m)
  bool moduli_known_ = false, moduli_uniform_ = false;  // all particles' kn and ks equal
  StepTimings timings_;
};

}  // namespace triax
