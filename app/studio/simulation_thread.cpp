#include "app/studio/simulation_thread.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

#include "engine/state_hash.hpp"
#include "engine/world.hpp"

namespace triax::studio {

namespace {
double now_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

const char* run_state_name(RunState s) {
  switch (s) {
    case RunState::Idle:
      return "idle";
    case RunState::Preparing:
      return "preparing";
    case RunState::Running:
      return "running";
    case RunState::Paused:
      return "paused";
    case RunState::Finished:
      return "finished";
    case RunState::Failed:
      return "failed";
  }
  return "?";
}

SimulationThread::SimulationThread() : SimulationThread(Options{}) {}

SimulationThread::SimulationThread(Options opt) : opt_(opt) {
  thread_ = std::thread([this] { loop(); });
}

SimulationThread::~SimulationThread() {
  {
    std::lock_guard lk(mu_);
    quit_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SimulationThread::send(Command c) {
  {
    std::lock_guard lk(mu_);
    queue_.push_back(std::move(c));
  }
  cv_.notify_all();
}

void SimulationThread::start(const TriaxConfig& cfg) {
  Command c{Command::Kind::Start};
  c.config = cfg;
  send(std::move(c));
}

void SimulationThread::set_live_snapshots(bool on) {
  std::lock_guard lk(mu_);
  live_snapshots_ = on;
}

void SimulationThread::continue_run(std::shared_ptr<ContinuedRun> run) {
  Command c{Command::Kind::Continue};
  c.continued = std::move(run);
  send(std::move(c));
}

std::shared_ptr<const SavedState> SimulationThread::saved_state() const {
  std::lock_guard lk(mu_);
  return saved_;
}

SimulationStatus SimulationThread::status() const {
  std::lock_guard lk(mu_);
  return status_;
}

RunRecord SimulationThread::record() const {
  std::lock_guard lk(mu_);
  return record_;
}

SimulationUpdate SimulationThread::poll(uint64_t run_id, size_t have_points) const {
  SimulationUpdate u;
  std::lock_guard lk(mu_);
  u.status = status_;
  u.first = run_id == status_.run_id ? std::min(have_points, record_.curve.size()) : 0;
  u.new_points.assign(record_.curve.begin() + static_cast<std::ptrdiff_t>(u.first),
                      record_.curve.end());
  u.snapshot = snapshot_;
  u.snapshot_serial = snapshot_serial_;
  u.fabric = fabric_;
  return u;
}

void SimulationThread::loop() {
  for (;;) {
    std::deque<Command> cmds;
    {
      std::unique_lock lk(mu_);
      // Sleep only while there is nothing to step; a running test polls the queue between
      // chunks.
      if (state_ != RunState::Running) cv_.wait(lk, [&] { return quit_ || !queue_.empty(); });
      if (quit_) break;
      cmds.swap(queue_);
    }
    for (auto& c : cmds) apply(c);
    if (state_ == RunState::Running) {
      step_chunk();
    } else if (snapshot_requested_ && test_) {
      publish(true);
    }
  }
  // Closing while running: the engine is between steps here, so dropping it is clean.
  if (test_) test_->request_stop("studio closed");
  test_.reset();
}

// A new run id and clean copies, for a test about to be built or adopted.
void SimulationThread::new_run(const TriaxConfig& cfg) {
  if (save_at_strain_ > 0) answer_save("a new run started before the state was saved");
  test_.reset();
  ++run_id_;
  published_points_ = 0;
  due_snapshots_.clear();
  fabric_isotropic_.reset();
  last_snapshot_time_ = last_fabric_time_ = -1e9;
  rate_ema_ = 0;
  chunk_ = 50;
  state_ = RunState::Preparing;
  {
    std::lock_guard lk(mu_);
    record_ = RunRecord{};
    record_.run_id = run_id_;
    record_.config = cfg;
    snapshot_.reset();
    fabric_.reset();
    status_ = SimulationStatus{};
    status_.state = state_;
    status_.run_id = run_id_;
    status_.live_material = cfg.material;
    status_.progress.message = "building the sample";
  }
}

void SimulationThread::begin(const TriaxConfig& cfg) {
  new_run(cfg);
  try {
    test_ = std::make_unique<TriaxialTest>(cfg);
    set_test_events();
    state_ = RunState::Running;
    publish(true);
  } catch (const std::exception& e) {
    finish(RunState::Failed, e.what());
  }
}

void SimulationThread::set_test_events() {
  TestEvents ev;
  ev.on_snapshot_due = [this] {
    if (opt_.keep_snapshots)
      due_snapshots_.push_back(std::make_shared<const Snapshot>(test_->snapshot()));
  };
  ev.on_stage = [this](Stage from, Stage to) {
    if (from == Stage::Isotropic && to == Stage::Shear)
      fabric_isotropic_ = std::make_shared<const Fabric>(test_->fabric());
  };
  test_->set_events(std::move(ev));
}

// Like begin(), with the restored test: its curve so far is published whole at once.
void SimulationThread::adopt(ContinuedRun& run) {
  if (!run.test) return;
  new_run(run.config);
  test_ = std::move(run.test);
  due_snapshots_ = run.snapshots;
  fabric_isotropic_ = run.fabric_isotropic;
  {
    std::lock_guard lk(mu_);
    status_.continued = true;
    status_.live_material = test_->world().material();
  }
  set_test_events();
  state_ = test_->stage() == Stage::Done ? RunState::Finished : RunState::Running;
  if (state_ == RunState::Finished)
    finish(RunState::Finished, "");
  else
    publish(true);
}

// At a step boundary: everything a checkpoint and results.h5 need, copied, so that the
// files are written on another thread while this one steps on.
void SimulationThread::answer_save(const std::string& error) {
  save_at_strain_ = -1;
  auto saved = std::make_shared<SavedState>();
  saved->serial = ++saved_serial_;
  saved->error = error;
  std::lock_guard lk(mu_);
  saved_ = std::move(saved);
}

void SimulationThread::capture_state() {
  save_at_strain_ = -1;
  auto saved = std::make_shared<SavedState>();
  saved->serial = ++saved_serial_;
  if (!test_ || !(state_ == RunState::Running || state_ == RunState::Paused)) {
    saved->error = test_ ? "the run has ended: only a running or paused test can be saved"
                         : "no test to save: start or continue a run first";
  } else {
    try {
      auto archive = std::make_shared<MemoryArchive>();
      test_->save_state(*archive);
      saved->state = std::move(archive);
      saved->summary = test_->summary();
      saved->progress = test_->progress();
      RunRecord& rec = saved->record;
      {
        std::lock_guard lk(mu_);
        rec.run_id = record_.run_id;
        rec.config = record_.config;
      }
      rec.curve = test_->curve();
      rec.snapshots = due_snapshots_;
      rec.fabric_isotropic = fabric_isotropic_;
      rec.fabric_final = std::make_shared<const Fabric>(test_->fabric());
    } catch (const std::exception& e) {
      saved->state.reset();
      saved->error = std::string("cannot copy the state: ") + e.what();
    }
  }
  std::lock_guard lk(mu_);
  saved_ = std::move(saved);
}

void SimulationThread::apply(Command& c) {
  using K = Command::Kind;
  switch (c.kind) {
    case K::Start:
      if (c.config) begin(*c.config);
      return;
    case K::Pause:
      if (state_ == RunState::Running) {
        state_ = RunState::Paused;
        publish(false);
      }
      return;
    case K::Resume:
      if (state_ == RunState::Paused) {
        state_ = RunState::Running;
        publish(false);
      }
      return;
    case K::Stop:
      if (test_ && (state_ == RunState::Running || state_ == RunState::Paused)) {
        test_->request_stop("stopped by the user");
        finish(RunState::Finished, "");
      }
      return;
    case K::Reset: {
      test_.reset();
      ++run_id_;
      state_ = RunState::Idle;
      published_points_ = 0;
      due_snapshots_.clear();
      fabric_isotropic_.reset();
      std::lock_guard lk(mu_);
      record_ = RunRecord{};
      record_.run_id = run_id_;
      snapshot_.reset();
      fabric_.reset();
      status_ = SimulationStatus{};
      status_.run_id = run_id_;
      return;
    }
    case K::Snapshot:
      snapshot_requested_ = true;
      return;
    case K::SaveState:
      if (c.value > 0 && test_ && (state_ == RunState::Running || state_ == RunState::Paused))
        save_at_strain_ = c.value;  // step_chunk() saves it when the shear gets there
      else
        capture_state();
      return;
    case K::Continue:
      if (c.continued) adopt(*c.continued);
      return;
    default:
      break;
  }
  // Live parameters: safe between steps, applied from the next step on.
  if (!test_) return;
  Material m;
  {
    std::lock_guard lk(mu_);
    m = status_.live_material;
  }
  switch (c.kind) {
    case K::SetFriction:
      test_->set_friction_deg(c.value);
      m.mu_deg = c.value;
      break;
    case K::SetRolling:
      test_->set_rolling(c.value, c.value2);
      m.beta = c.value;
      m.eta = c.value2;
      break;
    case K::SetDamping:
      test_->set_damping(c.value);
      m.damping = c.value;
      break;
    case K::SetStrainRate:
      test_->set_strain_rate(c.value);
      break;
    default:
      break;
  }
  std::lock_guard lk(mu_);
  status_.live_material = m;
  status_.strain_rate = test_->strain_rate();
}

void SimulationThread::step_chunk() {
  const int64_t step_before = test_->progress().step;
  const double t0 = now_seconds();
  bool more = true;
  try {
    more = test_->advance(chunk_);
  } catch (const std::exception& e) {
    finish(RunState::Failed, e.what());
    return;
  }
  const double dt = now_seconds() - t0;
  const int64_t steps = test_->progress().step - step_before;
  if (steps > 0 && dt > 0) {
    // Size the next chunk so that a command waits at most about chunk_target_ms.
    const double per_step = dt / static_cast<double>(steps);
    const double ideal = opt_.chunk_target_ms * 1e-3 / per_step;
    chunk_ = std::clamp(static_cast<int64_t>(0.5 * static_cast<double>(chunk_) + 0.5 * ideal),
                        opt_.min_chunk, opt_.max_chunk);
    const double rate = static_cast<double>(steps) / dt;
    rate_ema_ = rate_ema_ == 0 ? rate : 0.8 * rate_ema_ + 0.2 * rate;
  }
  {
    std::lock_guard lk(mu_);
    status_.chunk_ms = dt * 1e3;
    status_.chunk_steps = steps;
  }
  if (more && save_at_strain_ > 0 && test_->stage() == Stage::Shear &&
      test_->progress().axial_strain >= save_at_strain_)
    capture_state();
  if (!more) {
    const bool failed = test_->stage() == Stage::Failed;
    finish(failed ? RunState::Failed : RunState::Finished, failed ? test_->progress().message : "");
  } else {
    publish(false);
  }
}

void SimulationThread::publish(bool force) {
  if (!test_) return;
  const double t = now_seconds();
  bool live;
  {
    std::lock_guard lk(mu_);
    live = live_snapshots_;
  }
  force = force || snapshot_requested_;
  snapshot_requested_ = false;
  // Heavy copies happen outside the lock; only pointer swaps and appends happen inside.
  const auto& curve = test_->curve();
  std::vector<CurvePoint> fresh(
      curve.begin() + static_cast<std::ptrdiff_t>(std::min(published_points_, curve.size())),
      curve.end());
  published_points_ = curve.size();
  std::shared_ptr<const Snapshot> snap;
  std::shared_ptr<const Fabric> fab;
  // A snapshot copies every particle and contact, and each new one is re-rendered by the
  // GUI: big samples get fewer (about 3 Hz at 10k spheres) so the engine keeps its speed.
  const double particles = static_cast<double>(record_particles_);
  const double hz = std::min(opt_.snapshot_hz, std::max(2.0, opt_.snapshot_budget / particles));
  const bool snap_due = live && opt_.snapshot_hz > 0 && t - last_snapshot_time_ >= 1.0 / hz;
  const bool fabric_due = opt_.fabric_hz > 0 && t - last_fabric_time_ >= 1.0 / opt_.fabric_hz;
  if (force || snap_due || fabric_due) {
    snap = std::make_shared<const Snapshot>(test_->snapshot());
    record_particles_ = std::max<size_t>(snap->positions.size(), 1);
    last_snapshot_time_ = t;
    if (force || fabric_due) {
      fab = std::make_shared<const Fabric>(compute_fabric(*snap));
      last_fabric_time_ = t;
    }
  }
  const Progress prog = test_->progress();
  const double rate = test_->strain_rate();

  std::lock_guard lk(mu_);
  record_.curve.insert(record_.curve.end(), fresh.begin(), fresh.end());
  record_.snapshots = due_snapshots_;
  record_.fabric_isotropic = fabric_isotropic_;
  if (snap) {
    snapshot_ = std::move(snap);
    ++snapshot_serial_;
  }
  if (fab) fabric_ = std::move(fab);
  status_.state = state_;
  status_.run_id = run_id_;
  status_.progress = prog;
  status_.steps_per_second = state_ == RunState::Running ? rate_ema_ : 0;
  status_.curve_size = record_.curve.size();
  status_.strain_rate = rate;
}

void SimulationThread::finish(RunState final_state, const std::string& error) {
  if (save_at_strain_ > 0)
    answer_save("the run ended before eps1 reached " + std::to_string(100 * save_at_strain_) +
                " %");
  std::optional<TestSummary> summary;
  std::shared_ptr<const Fabric> final_fabric;
  if (test_) {
    try {
      summary = test_->summary();
      if (!error.empty()) summary->status = error;
      final_fabric = std::make_shared<const Fabric>(test_->fabric());
    } catch (const std::exception&) {
      // A blown-up state may not summarise; the curve is what the user needs.
    }
    publish(true);  // the last points, still in the old state
  }
  // The final state is published below together with what goes with it (summary, hash,
  // error): a poller that sees Finished sees them too.
  state_ = final_state;
  const uint64_t hash = test_ ? state_hash(test_->world()) : 0;
  std::lock_guard lk(mu_);
  status_.state = final_state;
  status_.run_id = run_id_;
  status_.state_hash = hash;
  status_.steps_per_second = 0;
  status_.error = error;
  record_.summary = summary;
  record_.fabric_final = final_fabric;
  if (final_state == RunState::Failed && !error.empty()) status_.progress.message = error;
}

}  // namespace triax::studio
