// A run's folder, written by this class alone, so that every folder (`triax run`, `series`,
// `resume`, a sweep row local or under mpirun, the studio's Save results and Save state)
// holds the same files:
//   results.h5     config, curve (appended as the test goes), snapshots, fabrics, summary
//   results.xdmf   the snapshots for ParaView, beside results.h5 (rewritten on every one)
//   curve.csv, summary.json   when the run is finished (or stopped)
//   checkpoint.h5, checkpoint_prev.h5   when checkpoints are written (checkpointing.hpp)
// A new run removes an older run's checkpoints; a resumed one rebuilds results.h5 as it
// was at its checkpoint, so that the finished folder is the uninterrupted run's.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/formats/xdmf_file.hpp"
#include "engine/curve.hpp"
#include "engine/fabric.hpp"
#include "engine/snapshot.hpp"
#include "engine/state_archive.hpp"
#include "engine/triaxial_config.hpp"
#include "engine/triaxial_test.hpp"

namespace triax {

class ResultsWriter;

class RunDirectory {
 public:
  // A new run in dir: creates it (and parents), checks that it is writable, removes the
  // checkpoints (and results_before_resume.h5) an older run left there and starts
  // results.h5 and results.xdmf. Throws
  // std::runtime_error (the directory) or ResultsError.
  static RunDirectory create(const std::string& dir, const TriaxConfig& cfg);
  // Continues the run in dir at `test`, restored from a checkpoint taken when results.h5
  // held `snapshots` snapshots: the old results.h5 is set aside and a new one rebuilt from
  // it as it was then (the checkpoint's curve, those snapshots, the isotropic fabric), with
  // its results.xdmf. What the old file cannot give is said on stderr (the curve is always
  // whole); `quiet` drops the note of what was carried over.
  static RunDirectory resume(const std::string& dir, const TriaxConfig& cfg,
                             const TriaxialTest& test, size_t snapshots, bool quiet);

  RunDirectory(RunDirectory&&) noexcept;
  RunDirectory& operator=(RunDirectory&&) noexcept;
  ~RunDirectory();

  void append_curve(const CurvePoint& p);  // a row of results.h5, on disk at once
  void write_snapshot(const Snapshot& s);  // into results.h5, and indexed in results.xdmf
  void write_fabric(const std::string& when, const Fabric& f);
  // Ends the folder, whatever ended the run: the final fabric (if given) and the summary
  // into results.h5, closed, then curve.csv and summary.json. Nothing more is written.
  void finish(const TestSummary& summary, const std::vector<CurvePoint>& curve,
              const Fabric* final_fabric);

  size_t snapshot_count() const;  // in results.h5 so far (a checkpoint records it)
  const std::string& path() const { return dir_; }

 private:
  RunDirectory(std::string dir, const TriaxConfig& cfg);
  void restore(const std::string& old_results, const TriaxialTest& test, size_t snapshots,
               bool quiet);

  std::string dir_;
  std::unique_ptr<ResultsWriter> results_;
  XdmfIndex xdmf_;
};

// What a run's results.h5 held when its checkpoint was taken (the checkpoint records how
// many snapshots): those snapshots and the isotropic fabric, read from `path` (the run's
// results.h5, or the one a resume set aside). `problem` says what the file could not give
// (missing, damaged, fewer snapshots, or, with `same_config`, another run's); what could be
// read is kept. Both a resumed run's folder and the studio's Continue take it from here.
struct ResultsAtCheckpoint {
  std::vector<Snapshot> snapshots;
  std::optional<Fabric> isotropic;
  std::string problem;  // empty: everything there
};
ResultsAtCheckpoint read_results_at_checkpoint(const std::string& path, size_t snapshots,
                                               const TriaxConfig* same_config = nullptr);
// The file read_results_at_checkpoint wants for the run in dir: results_before_resume.h5
// when a resume set the original aside, else results.h5.
std::string results_before_checkpoint(const std::string& dir);

// Creates dir (and parents) and checks that it is writable; throws std::runtime_error
// with a clear message.
void ensure_output_dir(const std::string& dir);

// A run recorded elsewhere (the studio's live run), written as one folder.
struct RecordedRun {
  const TriaxConfig& config;
  const std::vector<CurvePoint>& curve;
  const std::vector<std::shared_ptr<const Snapshot>>& snapshots;
  const Fabric* fabric_isotropic = nullptr;
  const Fabric* fabric_final = nullptr;
  const TestSummary& summary;
};
// Writes `run` into dir through RunDirectory (the same files as a finished `triax run`)
// and, when `state` is given (the studio's Save state: TriaxialTest::save_state or a copy
// of it), DIR/checkpoint.h5 of that state after them, so that `triax resume DIR` goes on
// from there. Throws what RunDirectory and write_session_checkpoint throw.
void write_run_directory(const std::string& dir, const RecordedRun& run,
                         const std::function<void(StateWriter&)>& state = {});

}  // namespace triax
