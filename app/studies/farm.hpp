// The evaluation farm: runs batches of triaxial tests (jobs) on whatever is available and
// hands back each job's macro results as it finishes. Back ends:
//   local  J jobs at once in this process (threads), each with its config's test.threads;
//   MPI    under `mpirun -n N`: rank 0 hands jobs out as ranks become free (rank 0 runs
//          jobs too), gathers the results; every rank writes its own jobs' directories.
// Used by `triax sweep`, the studio's Sweep panel and `triax calibrate` (batches of
// candidate configs, possibly with a shorter strain or a smaller sample).
//
// Usage, the same for both back ends (SPMD under mpirun):
//   auto farm = make_farm(opts);
//   if (!farm->is_root()) { farm->serve(); return; }   // MPI worker ranks: until released
//   auto results = farm->run(batch, events);           // as many batches as needed
//   farm.reset();                                      // releases the workers
// One farm per process: the MPI back end initialises MPI in its constructor and finalises it
// in its destructor (MPI cannot start twice). run() may be called any number of times.
//
// A job that throws SimulationError, is refused (bad config, unreadable packing) or cannot
// write its outputs is returned as Failed with its error; the other jobs go on. A job gives
// the same result bits as `triax run` with the same config: samples are shared between
// jobs only where generation would be identical (see sample_cache.hpp).
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/session/checkpointing.hpp"
#include "engine/curve.hpp"
#include "engine/triaxial_config.hpp"
#include "engine/triaxial_test.hpp"

namespace triax::studies {

struct FarmJob {
  int64_t id = 0;          // the caller's identifier, returned in the result
  TriaxConfig config;      // complete and validated (parse_config)
  std::string out_dir;     // results.h5, curve.csv, summary.json, row.json; empty: no files
  std::string label;       // names the job in messages ("row 3")
  bool keep_curve = true;  // return the curve in the result (MPI: sent back to the root)
  // `triax sweep` rows: out_dir/checkpoint.h5 written by this policy (off unless asked),
  // and with `resume` a checkpoint of the same config left there by a killed run is
  // continued (bitwise the uninterrupted row) instead of starting the row again.
  CheckpointPolicy checkpoint = CheckpointPolicy{.off = true};
  bool resume = false;
};

enum class JobStatus { Pending, Done, Failed, Stopped };
const char* job_status_name(JobStatus s);  // "pending", "done", "failed", "stopped"

struct FarmResult {
  int64_t id = 0;
  JobStatus status = JobStatus::Pending;
  std::string error;              // why it failed or stopped ("" when done)
  TestSummary summary;            // macro results; NaN where the test did not get that far
  std::vector<CurvePoint> curve;  // when the job asked for it
  double wall_seconds = 0;        // on its worker, sample preparation included
  double prepare_seconds = 0;     // sample generation done for this job (0: shared)
  int worker = 0;                 // MPI rank or local slot that ran it
  // Continued from its checkpoint at this step (-1: run from the start); checkpoints
  // written by this run of the job.
  int64_t resumed_from_step = -1;
  int checkpoints = 0;
};

struct FarmEvents {
  // All called on the thread that called run(), in the order things happened.
  std::function<void(int64_t id, int worker)> on_started;
  // Live curve points (local back end, and jobs run on rank 0); throttled by nothing.
  std::function<void(int64_t id, const CurvePoint& p)> on_point;
  std::function<void(const FarmResult& r)> on_finished;
  // Called about every `tick_seconds` while run() waits (progress lines).
  std::function<void()> on_tick;
  double tick_seconds = 1.0;
};

struct FarmOptions {
  int jobs = 1;               // local back end: jobs at once (>= 1)
  bool share_samples = true;  // prepare a sample once for jobs whose generation is identical
  size_t sample_cache = 4;    // prepared samples kept per process
  // Jobs whose test.threads is 0 ("all cores") get an equal share of this machine's cores
  // instead (cores / jobs running on it at once), so that jobs do not oversubscribe them.
  // The thread count does not change the result bits.
  bool share_cores = true;
  // Set (e.g. by SIGINT): no new jobs start, running ones stop at a step boundary and are
  // returned as Stopped with what they recorded; jobs not started stay Pending.
  const std::atomic<bool>* stop = nullptr;
};

class Farm {
 public:
  virtual ~Farm() = default;
  // Root only: runs every job and returns their results in the order of `jobs`.
  virtual std::vector<FarmResult> run(const std::vector<FarmJob>& jobs,
                                      const FarmEvents& events = {}) = 0;
  // false on MPI ranks other than 0; those call serve() instead of run().
  virtual bool is_root() const { return true; }
  // Worker ranks: run what the root sends until the root's farm is destroyed.
  virtual void serve() {}
  // Jobs that can run at once (local slots, or MPI ranks).
  virtual int workers() const = 0;
  virtual std::string describe() const = 0;  // "local, 2 jobs at once", "MPI, 3 ranks"
};

// J jobs at once in this process.
std::unique_ptr<Farm> make_local_farm(const FarmOptions& opts);

// Whether this build has the MPI back end, and whether this process was started by an MPI
// launcher (mpirun / srun set the rank variables).
bool mpi_built();
bool launched_by_mpi();

// The MPI back end when launched by mpirun with more than one rank (options.jobs is then
// ignored: one job per rank at a time), otherwise the local one. Throws std::runtime_error
// when launched by mpirun but built without MPI.
std::unique_ptr<Farm> make_farm(const FarmOptions& opts);

// max(1, hardware threads / jobs_here): a job's share of this machine's cores.
int core_share(int jobs_here);

// Runs one job here, now (what every back end's workers do). `on_point` may be empty.
// `cache` may be null (no sharing); `worker` is recorded in the result. Never throws:
// failures are in the result.
class SampleCache;
FarmResult run_job(const FarmJob& job, SampleCache* cache, const std::atomic<bool>* stop,
                   const std::function<void(const CurvePoint&)>& on_point = {}, int worker = 0);

}  // namespace triax::studies
