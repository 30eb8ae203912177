#include "app/cli/run_session.hpp"

#include <memory>

#include "app/cli/progress_line.hpp"
#include "app/session/run_directory.hpp"
#include "engine/world.hpp"

namespace triax {

SessionResult run_session(const TriaxConfig& cfg, const SessionOptions& opt,
                          const World* prepared) {
  ensure_output_dir(opt.out_dir);
  // A checkpoint is checked whole before results.h5 is touched (a bad one changes nothing).
  ResumePoint resumed = opt.resume_from.empty()
                            ? ResumePoint{}
                            : load_resume_point(opt.resume_from, cfg, opt.allow_other_engine);
  RunDirectory dir = resumed.test ? RunDirectory::resume(opt.out_dir, cfg, *resumed.test,
                                                         resumed.snapshots, opt.quiet)
                                  : RunDirectory::create(opt.out_dir, cfg);
  std::unique_ptr<TriaxialTest> test = resumed.test ? std::move(resumed.test)
                                       : prepared   ? std::make_unique<TriaxialTest>(cfg, *prepared)
                                                    : std::make_unique<TriaxialTest>(cfg);
  ProgressLine progress(opt.label, opt.quiet);
  RunHooks hooks;
  hooks.on_chunk = [&](const TriaxialTest& t, bool last) { progress.update(t, last); };
  const SessionResult r = run_test(*test, &dir, {opt.checkpoint, opt.interrupted}, hooks);
  progress.finish(r.completed ? "done" : "stopped: " + r.error);
  return r;
}

}  // namespace triax
