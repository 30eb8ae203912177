// The drained triaxial test driver: explicit stages over one World.
//   generation (radius expansion to the target porosity) -> isotropic (six servo walls to
//   sigma3) -> shear (top/bottom walls at constant speed, lateral servo at sigma3) -> done.
// The caller drives it in chunks with advance(); between chunks it may take snapshots,
// read the curve or change live parameters. Nothing here does I/O.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/curve.hpp"
#include "engine/fabric.hpp"
#include "engine/macro.hpp"
#include "engine/snapshot.hpp"
#include "engine/state_archive.hpp"
#include "engine/triaxial_config.hpp"

namespace triax {

class World;

enum class Stage { Generation, Isotropic, Shear, Done, Failed };
const char* stage_name(Stage s);

struct Progress {
  Stage stage = Stage::Generation;
  double stage_fraction = 0;  // 0..1 within the stage (estimate)
  int64_t step = 0;           // steps since the start of the test
  double axial_strain = 0;
  std::string message;  // what the stage is waiting for, or the failure
};

struct TestSummary {
  double sigma3 = 0;  // Pa
  MacroParameters macro;
  double initial_porosity = 0;  // at the start of shear
  int64_t particles = 0;
  int64_t steps = 0;
  double wall_seconds = 0;
  std::string status;  // "completed", or why it stopped
  // What a reader of the results must know that the numbers do not say (e.g. the run was
  // continued from another engine's checkpoint, so it is not bitwise the uninterrupted
  // run's); empty for a plain run.
  std::string notes;
};

// Events the driver raises inside advance(), at step boundaries.
struct TestEvents {
  std::function<void(const CurvePoint&)> on_record;    // a new curve point
  std::function<void(Stage from, Stage to)> on_stage;  // a stage ended
  std::function<void()> on_snapshot_due;               // shear strain passed a snapshot mark
  // Generation has ended: the world is exactly what the isotropic stage starts from, so a
  // copy given to TriaxialTest(cfg, copy) continues bit for bit as this test would (sweeps
  // prepare a sample once for many rows).
  std::function<void()> on_sample_ready;
};

class TriaxialTest {
 public:
  // Builds the sample from cfg.sample (generated, or read from cfg.sample.packing_file).
  explicit TriaxialTest(const TriaxConfig& cfg);
  // Starts from an already prepared world (shared sample of a series): skips generation.
  TriaxialTest(const TriaxConfig& cfg, const World& prepared);
  ~TriaxialTest();
  TriaxialTest(const TriaxialTest&) = delete;
  TriaxialTest& operator=(const TriaxialTest&) = delete;

  // Runs up to max_steps steps or to the end of the current stage. Returns false once the test
  // is Done or Failed. Throws SimulationError on a blow-up (the curve is kept).
  bool advance(int64_t max_steps);
  // Runs only until the generation stage has ended (series: prepare once, then copy).
  void run_generation();
  // Starts the shear stage from the current state, skipping isotropic compression (a
  // packing already at sigma3, benchmarks).
  void skip_to_shear() { begin_shear(); }

  Stage stage() const { return stage_; }
  Progress progress() const;
  const std::vector<CurvePoint>& curve() const { return curve_; }
  const TriaxConfig& config() const { return cfg_; }
  double wall_seconds() const { return wall_seconds_; }
  Snapshot snapshot() const;
  Fabric fabric() const { return compute_fabric(snapshot()); }
  TestSummary summary() const;
  const World& world() const { return *world_; }
  World& world() { return *world_; }
  void set_events(TestEvents ev) { events_ = std::move(ev); }

  // Parameters that are safe to change mid-run (applied from the next step on).
  void set_friction_deg(double mu_deg);
  void set_rolling(double beta, double eta);
  void set_damping(double damping);
  void set_strain_rate(double rate);  // 1/s; shear stage
  double strain_rate() const { return strain_rate_; }
  void request_stop(const std::string& why);
  // Adds a sentence to summary().notes (not part of the state: a checkpoint does not keep it).
  void add_note(const std::string& note);

  // -- checkpoints (triaxial_test_state.cpp): the driver's state (stage, servo integrals,
  // generation counters, shear reference and marks, the curve so far, the live material)
  // under "test/" and its world's under "world/". The sample's random numbers are all
  // drawn in the constructor: no generator state is left to store.
  void save_state(StateWriter& out) const;
  // A test that continues a saved one bitwise, for cfg (its thread count is used).
  // Throws StateError if the state is incomplete or inconsistent.
  static std::unique_ptr<TriaxialTest> restore(const TriaxConfig& cfg, const StateReader& in);

 private:
  struct RestoreTag {};
  TriaxialTest(const TriaxConfig& cfg, RestoreTag);
  // The material of a stage: the config's, with test.compaction_mu_deg while the sample is
  // compacted (isotropic stage).
  Material material_for(Stage s) const;
  void begin_isotropic();
  void begin_shear();
  void step_generation();
  void step_isotropic();
  void step_shear();
  void servo_wall(int w, double target_stress, double v_max);
  CurvePoint measure() const;         // a full curve point (walls + contact statistics)
  CurvePoint boundary_point() const;  // strains and stresses from the walls only (cheap)
  void set_stage(Stage s);
  void update_dt();

  TriaxConfig cfg_;
  std::unique_ptr<World> world_;
  Stage stage_ = Stage::Generation;
  std::vector<CurvePoint> curve_;
  TestEvents events_;
  std::string message_;
  std::string notes_;  // summary().notes
  double strain_rate_ = 0;
  int64_t step0_ = 0;
  // generation state
  double growth_target_scale_ = 1.0;  // radius factor still to apply at the start
  double current_scale_ = 1.0;
  int64_t phase_steps_ = 0, relax_steps_ = 0, growth_cycles_ = 0, stalled_cycles_ = 0;
  double iso_error_ = 1.0;
  std::array<double, 6> servo_integral_{};  // integral term of each wall's servo (m/s)
  // shear reference state
  double h0_ = 0, lx0_ = 0, lz0_ = 0, v0_ = 0;
  double next_record_ = 0, next_snapshot_ = 0;
  double initial_porosity_ = 0;
  double wall_seconds_ = 0;
  int64_t isotropic_steps_ = 0;
};

}  // namespace triax
