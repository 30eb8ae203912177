// The studio's engine <-> GUI exchange, built with ThreadSanitizer: a tiny sample run by
// SimulationThread while another thread sends commands and this one polls like the GUI.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "app/studio/simulation_thread.hpp"

using namespace triax;
using namespace triax::studio;
using namespace std::chrono_literals;

namespace {

// ~200 spheres of the quick sample's grading in a box sized for porosity 0.4.
TriaxConfig tiny_config() {
  TriaxConfig c;
  c.sample.count = 200;
  c.sample.weibull_shape = 1.0;
  c.sample.weibull_scale = 0.014;
  c.sample.size = Vec3(0.538, 1.077, 0.538);
  c.test.axial_strain_max = 0.004;
  c.test.record_interval = 5e-4;
  c.test.snapshot_interval = 0.002;
  c.test.threads = 1;  // the exchange is under test, not the engine's pool
  return c;
}

// Polls like the GUI until `pred` holds for a status or the time runs out.
template <class Pred>
SimulationStatus wait_for(const SimulationThread& sim, Pred pred, std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  SimulationStatus s = sim.status();
  while (!pred(s) && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
    s = sim.status();
  }
  return s;
}

}  // namespace

TEST(SimulationThread, CommandsFromAnotherThreadWhileTheGuiPolls) {
  SimulationThread::Options opt;
  opt.snapshot_hz = 50;  // many snapshot publications: more sharing to check
  opt.fabric_hz = 10;
  SimulationThread sim(opt);

  std::atomic<bool> done{false};
  uint64_t run_id = ~uint64_t{0};
  size_t have = 0, snapshots_seen = 0;
  uint64_t serial = 0;
  // The "GUI": polls every few ms and reads what it got (snapshots are shared, immutable).
  std::thread gui([&] {
    while (!done.load()) {
      SimulationUpdate u = sim.poll(run_id, have);
      if (u.status.run_id != run_id) {
        run_id = u.status.run_id;
        have = 0;
      }
      have = u.first + u.new_points.size();
      if (u.snapshot && u.snapshot_serial != serial) {
        serial = u.snapshot_serial;
        double sum = 0;
        for (double r : u.snapshot->radii) sum += r;
        EXPECT_GT(sum, 0);
        ++snapshots_seen;
      }
      if (u.fabric) {
        EXPECT_FALSE(u.fabric->radius.counts.empty());
      }
      std::this_thread::sleep_for(2ms);
    }
  });

  // The "user", on this thread: start, pause, live parameters, resume, snapshot.
  sim.start(tiny_config());
  auto s = wait_for(
      sim,
      [](const SimulationStatus& s) {
        return s.state == RunState::Running && s.progress.step > 50;
      },
      60s);
  ASSERT_EQ(s.state, RunState::Running) << s.error;

  sim.pause();
  s = wait_for(
      sim, [](const SimulationStatus& s) { return s.state == RunState::Paused; }, 10s);
  ASSERT_EQ(s.state, RunState::Paused);
  const int64_t paused_at = s.progress.step;
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(sim.status().progress.step, paused_at) << "stepped while paused";

  sim.send({Command::Kind::SetFriction, 20.0});
  sim.send({Command::Kind::SetRolling, 0.0, 1.0});
  sim.send({Command::Kind::SetDamping, 0.4});
  sim.request_snapshot();
  s = wait_for(
      sim, [](const SimulationStatus& s) { return s.live_material.mu_deg == 20.0; }, 10s);
  EXPECT_EQ(s.live_material.mu_deg, 20.0);
  EXPECT_EQ(s.live_material.beta, 0.0);
  EXPECT_EQ(s.live_material.damping, 0.4);

  sim.resume();
  s = wait_for(
      sim, [&](const SimulationStatus& s) { return s.progress.step > paused_at + 50; }, 30s);
  EXPECT_GT(s.progress.step, paused_at);
  // Command latency: chunks are sized to ~25 ms (TSan slows everything, so be generous).
  EXPECT_LT(s.chunk_ms, 500.0);

  sim.stop();
  s = wait_for(
      sim, [](const SimulationStatus& s) { return s.state == RunState::Finished; }, 10s);
  EXPECT_EQ(s.state, RunState::Finished);
  const RunRecord rec = sim.record();
  EXPECT_TRUE(rec.summary.has_value());
  EXPECT_TRUE(rec.fabric_final != nullptr);

  // Reset then a second run, which the destructor must stop cleanly mid-run.
  sim.reset();
  s = wait_for(
      sim, [](const SimulationStatus& s) { return s.state == RunState::Idle; }, 10s);
  EXPECT_EQ(s.state, RunState::Idle);
  sim.start(tiny_config());
  s = wait_for(
      sim,
      [](const SimulationStatus& s) {
        return s.state == RunState::Running && s.progress.step > 10;
      },
      60s);
  EXPECT_EQ(s.state, RunState::Running);
  done = true;
  gui.join();
  EXPECT_GT(snapshots_seen, 0u);
  const auto t0 = std::chrono::steady_clock::now();
  // ~SimulationThread here (end of scope) joins the engine thread while it runs.
  {
    SimulationThread::Options o2;
    SimulationThread other(o2);
    other.start(tiny_config());
    wait_for(
        other, [](const SimulationStatus& s) { return s.progress.step > 10; }, 60s);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 30s) << "closing while running hung";
}

TEST(SimulationThread, BadConfigFailsWithAMessage) {
  SimulationThread sim;
  TriaxConfig c = tiny_config();
  c.sample.packing_file = "/nonexistent/packing.txt";
  sim.start(c);
  const auto s = wait_for(
      sim, [](const SimulationStatus& s) { return s.state == RunState::Failed; }, 30s);
  EXPECT_EQ(s.state, RunState::Failed);
  EXPECT_FALSE(s.error.empty());
}

// Save state at a step boundary of the shear while the test runs (another thread asks),
// restore a test from the copied state and continue it in a second SimulationThread: it
// ends with the uninterrupted run's state hash and curve, bitwise (the studio's Save
// state / Continue from checkpoint, without the files).
TEST(SimulationThread, SavedStateContinuesToTheUninterruptedHash) {
  TriaxConfig cfg = tiny_config();
  cfg.sample.porosity = 0.45;  // generation reaches it quickly (0.40 may jam at 200 spheres)
  cfg.test.axial_strain_max = 0.006;
  SimulationThread::Options opt;
  opt.snapshot_hz = 0;  // only the due snapshots: this test is about the state
  uint64_t hash_whole = 0;
  std::vector<CurvePoint> curve_whole;
  std::shared_ptr<const SavedState> saved;
  {
    SimulationThread sim(opt);
    sim.start(cfg);
    sim.save_state(0.002);  // armed: taken at the first boundary past eps1 = 0.2 %
    auto s = wait_for(
        sim,
        [](const SimulationStatus& s) {
          return s.state == RunState::Finished || s.state == RunState::Failed;
        },
        240s);
    ASSERT_EQ(s.state, RunState::Finished) << s.error;
    hash_whole = s.state_hash;
    curve_whole = sim.record().curve;
    saved = sim.saved_state();
  }
  ASSERT_TRUE(saved && saved->state) << (saved ? saved->error : "no answer");
  EXPECT_EQ(saved->progress.stage, Stage::Shear);
  EXPECT_GE(saved->progress.axial_strain, 0.002);
  EXPECT_LT(saved->progress.axial_strain, 0.006);
  ASSERT_LT(saved->record.curve.size(), curve_whole.size());
  EXPECT_NE(hash_whole, 0u);

  auto run = std::make_shared<ContinuedRun>();
  run->config = cfg;
  run->test = TriaxialTest::restore(cfg, *saved->state);
  run->snapshots = saved->record.snapshots;
  SimulationThread sim(opt);
  sim.continue_run(run);
  auto s = wait_for(
      sim,
      [](const SimulationStatus& s) {
        return s.state == RunState::Finished || s.state == RunState::Failed;
      },
      240s);
  ASSERT_EQ(s.state, RunState::Finished) << s.error;
  EXPECT_TRUE(s.continued);
  EXPECT_EQ(s.state_hash, hash_whole);
  const RunRecord rec = sim.record();
  ASSERT_EQ(rec.curve.size(), curve_whole.size());  // the curve so far, then the rest
  for (size_t k = 0; k < rec.curve.size(); ++k) {
    EXPECT_EQ(rec.curve[k].step, curve_whole[k].step) << k;
    EXPECT_EQ(rec.curve[k].eps1, curve_whole[k].eps1) << k;
    EXPECT_EQ(rec.curve[k].q, curve_whole[k].q) << k;
  }
  // Saving when nothing runs answers with a reason, not a state.
  sim.save_state();
  const auto t_end = std::chrono::steady_clock::now() + 10s;
  while (!(sim.saved_state() && sim.saved_state()->serial > 0) &&
         std::chrono::steady_clock::now() < t_end)
    std::this_thread::sleep_for(5ms);
  ASSERT_TRUE(sim.saved_state());
  EXPECT_FALSE(sim.saved_state()->state);
  EXPECT_FALSE(sim.saved_state()->error.empty());
}
