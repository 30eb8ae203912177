#include "app/session/run_loop.hpp"

#include <optional>

#include "app/session/run_directory.hpp"
#include "engine/error.hpp"
#include "engine/state_hash.hpp"
#include "engine/world.hpp"

namespace triax {

RunResult run_test(TriaxialTest& test, RunDirectory* dir, const RunLoopOptions& opt,
                   const RunHooks& hooks) {
  const TriaxConfig& cfg = test.config();
  std::optional<Checkpointer> checkpointer;
  if (dir) checkpointer.emplace(opt.checkpoint, dir->path(), cfg);
  TestEvents ev;
  ev.on_record = [&](const CurvePoint& p) {
    if (dir) dir->append_curve(p);
    if (hooks.on_point) hooks.on_point(test, p);
  };
  if (dir) {
    ev.on_snapshot_due = [&]() { dir->write_snapshot(test.snapshot()); };
    ev.on_stage = [&](Stage from, Stage to) {
      if (from == Stage::Isotropic && to == Stage::Shear)
        dir->write_fabric("isotropic", test.fabric());
    };
  }
  test.set_events(ev);
  // The events refer to this frame: gone with it, however it is left.
  struct Unhook {
    TriaxialTest& t;
    ~Unhook() { t.set_events({}); }
  } unhook{test};
  auto stopping = [&] { return opt.stop && opt.stop->load(); };
  RunResult r;
  try {
    while (test.advance(opt.chunk)) {
      if (hooks.on_chunk) hooks.on_chunk(test, false);
      if (checkpointer) checkpointer->after_chunk(test, dir->snapshot_count());
      if (stopping()) {
        if (checkpointer) checkpointer->save(test, dir->snapshot_count());  // resume goes on here
        test.request_stop("interrupted by signal");
      }
    }
  } catch (const SimulationError& e) {
    r.simulation_failed = true;
    r.error = e.what();
  }
  if (hooks.on_chunk) hooks.on_chunk(test, true);
  if (test.stage() == Stage::Done) {
    r.completed = true;
  } else {
    r.stopped = !r.simulation_failed && stopping();
    if (r.error.empty()) r.error = test.progress().message;
  }
  r.summary = test.summary();
  r.state_hash = state_hash(test.world());
  if (checkpointer) r.checkpoints = checkpointer->written();
  // Whatever happened, write what was recorded.
  if (dir) {
    const Fabric final_fabric = test.fabric();
    dir->finish(r.summary, test.curve(), &final_fabric);
  }
  return r;
}

}  // namespace triax
