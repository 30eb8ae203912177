// The simulation thread: owns the TriaxialTest and steps it in its own std::thread.
//
// The GUI never touches the engine. It sends commands (a mutex-protected queue drained at
// step boundaries, between advance() chunks sized to stay under ~25 ms) and copies out
// what the thread publishes under a short lock: the status, curve points appended since
// its last poll, and immutable shared snapshots/fabrics (rate-limited, since building one
// copies every particle). Nothing here calls ImGui or GL.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/curve.hpp"
#include "engine/fabric.hpp"
#include "engine/snapshot.hpp"
#include "engine/state_archive.hpp"
#include "engine/triaxial_config.hpp"
#include "engine/triaxial_test.hpp"

namespace triax::studio {

enum class RunState { Idle, Preparing, Running, Paused, Finished, Failed };
const char* run_state_name(RunState s);

struct ContinuedRun;

// What the GUI asks for; applied by the simulation thread at the next step boundary.
struct Command {
  enum class Kind {
    Start,  // build a new test from `config` and run it
    Pause,
    Resume,
    Stop,           // end the run now (keeps its curve and summary)
    Reset,          // drop the test, back to Idle
    SetFriction,    // value = mu (deg)
    SetRolling,     // value = beta, value2 = eta
    SetDamping,     // value = damping coefficient
    SetStrainRate,  // value = 1/s
    Snapshot,       // publish a snapshot and fabric at the next boundary, even if paused
    SaveState,      // copy the test's whole state at the next boundary (saved_state()),
                    // or with value > 0 at the first boundary of the shear past eps1 = value
    Continue,       // adopt `continued` (a test restored from a checkpoint) and run it
  };
  Command() = default;
  Command(Kind k, double v = 0, double v2 = 0) : kind(k), value(v), value2(v2) {}

  Kind kind = Kind::Pause;
  double value = 0, value2 = 0;
  std::optional<TriaxConfig> config;
  std::shared_ptr<ContinuedRun> continued;  // Continue
};

// A test restored from a checkpoint (saved_state_files.hpp) with what its run had kept
// before it: the simulation thread continues it as if it had never stopped.
struct ContinuedRun {
  TriaxConfig config;
  std::unique_ptr<TriaxialTest> test;
  std::vector<std::shared_ptr<const Snapshot>> snapshots;  // due before the checkpoint
  std::shared_ptr<const Fabric> fabric_isotropic;
};

// Everything a finished (or stopped) run leaves, immutable and cheap to share.
struct RunRecord {
  uint64_t run_id = 0;
  TriaxConfig config;
  std::vector<CurvePoint> curve;
  std::vector<std::shared_ptr<const Snapshot>> snapshots;  // at the config's strain marks
  std::shared_ptr<const Fabric> fabric_isotropic, fabric_final;
  std::optional<TestSummary> summary;
};

// A running test's state copied at a step boundary (Command::SaveState), with what
// results.h5 holds at that moment; written to files by the GUI side, off this thread.
struct SavedState {
  uint64_t serial = 0;                         // bumps on every SaveState command answered
  std::string error;                           // why there is no state (no test, failed run)
  std::shared_ptr<const MemoryArchive> state;  // TriaxialTest::save_state
  RunRecord record;                            // config, curve, due snapshots, fabrics
  TestSummary summary;                         // of the run so far
  Progress progress;
};

struct SimulationStatus {
  RunState state = RunState::Idle;
  uint64_t run_id = 0;  // changes on every Start/Reset: the GUI clears its copies
  Progress progress;
  double steps_per_second = 0;
  double chunk_ms = 0;  // wall time of the last advance() chunk (command latency)
  int64_t chunk_steps = 0;
  size_t curve_size = 0;
  std::string error;       // set when Failed
  Material live_material;  // material as currently applied (live setters included)
  double strain_rate = 0;  // 1/s, as applied
  // engine/state_hash.hpp of the final state (once Finished/Failed), and whether the run
  // was continued from a checkpoint.
  uint64_t state_hash = 0;
  bool continued = false;
};

// One poll's worth: status, new curve points from `first`, latest snapshot/fabric.
struct SimulationUpdate {
  SimulationStatus status;
  size_t first = 0;  // index of new_points[0] in the run's curve
  std::vector<CurvePoint> new_points;
  std::shared_ptr<const Snapshot> snapshot;  // null if none yet
  uint64_t snapshot_serial = 0;              // bumps on every new snapshot
  std::shared_ptr<const Fabric> fabric;
};

class SimulationThread {
 public:
  struct Options {
    double chunk_target_ms = 25;  // advance() chunks sized to this (command latency)
    int64_t min_chunk = 1, max_chunk = 2000;
    double snapshot_hz = 15;       // live snapshots at most this often (0: only on request)
    double snapshot_budget = 3e4;  // and at most budget / particles per second (>= 2 Hz)
    double fabric_hz = 2;
    bool keep_snapshots = true;  // keep the on_snapshot_due snapshots for saving/replay
  };

  SimulationThread();
  explicit SimulationThread(Options opt);
  // Stops a running test cleanly and joins (closing the window mid-run).
  ~SimulationThread();
  SimulationThread(const SimulationThread&) = delete;
  SimulationThread& operator=(const SimulationThread&) = delete;

  void send(Command c);
  void start(const TriaxConfig& cfg);
  void pause() { send({Command::Kind::Pause}); }
  void resume() { send({Command::Kind::Resume}); }
  void stop() { send({Command::Kind::Stop}); }
  void reset() { send({Command::Kind::Reset}); }
  void request_snapshot() { send({Command::Kind::Snapshot}); }
  void save_state(double at_strain = 0) { send({Command::Kind::SaveState, at_strain}); }
  void continue_run(std::shared_ptr<ContinuedRun> run);
  // The answer to the last SaveState (serial 0: none yet).
  std::shared_ptr<const SavedState> saved_state() const;

  // Copies out what changed since the caller had `have_points` points of run `run_id`
  // (a different run id gives the whole curve from 0). Short lock, no engine access.
  SimulationUpdate poll(uint64_t run_id, size_t have_points) const;
  SimulationStatus status() const;
  // The current (or last) run's record: curve, kept snapshots, fabrics, summary.
  RunRecord record() const;
  // Whether live snapshots are wanted (the 3D view is visible); off saves copies.
  void set_live_snapshots(bool on);

 private:
  void loop();
  void apply(Command& c);
  void step_chunk();
  void publish(bool force_snapshot);
  void finish(RunState final_state, const std::string& error);
  void begin(const TriaxConfig& cfg);
  void new_run(const TriaxConfig& cfg);
  void adopt(ContinuedRun& run);
  void set_test_events();
  void capture_state();
  void answer_save(const std::string& error);

  Options opt_;
  // Engine side: touched only by the simulation thread.
  std::unique_ptr<TriaxialTest> test_;
  RunState state_ = RunState::Idle;  // engine-side copy; published in status_
  uint64_t run_id_ = 0;
  int64_t chunk_ = 50;
  double last_snapshot_time_ = -1e9, last_fabric_time_ = -1e9;
  bool snapshot_requested_ = false;
  std::vector<std::shared_ptr<const Snapshot>> due_snapshots_;
  std::shared_ptr<const Fabric> fabric_isotropic_;
  size_t published_points_ = 0;
  size_t record_particles_ = 1;  // particles in the last snapshot (sets the live rate)
  double rate_ema_ = 0;

  // Shared state, guarded by mu_.
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Command> queue_;
  bool quit_ = false;
  bool live_snapshots_ = true;
  SimulationStatus status_;
  RunRecord record_;  // curve grows as points are published
  std::shared_ptr<const Snapshot> snapshot_;
  uint64_t snapshot_serial_ = 0;
  std::shared_ptr<const Fabric> fabric_;
  std::shared_ptr<const SavedState> saved_;
  uint64_t saved_serial_ = 0;
  double save_at_strain_ = -1;  // > 0: a SaveState waits for the shear to reach it

  std::thread thread_;  // last member: starts after everything above is built
};

}  // namespace triax::studio
