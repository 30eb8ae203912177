#include "app/studies/calibration/reach/study.hpp"

#include <filesystem>

#include "app/formats/config_file.hpp"
#include "app/studies/calibration/evaluation.hpp"
#include "app/studies/calibration/journal.hpp"
#include "app/studies/calibration/levels.hpp"
#include "app/studies/calibration/parameter_space.hpp"
#include "app/studies/calibration/reach/reach_files.hpp"
#include "app/studies/calibration/study_setup.hpp"
#include "engine/error.hpp"

namespace triax::studies {

using namespace calibration;
namespace fs = std::filesystem;

ReachOutcome run_reach(const TriaxConfig& base, const CalibrationTargets& targets,
                       const CalibrationOptions& opt, Evaluator& evaluator) {
  const Log log(opt.quiet, opt.events, "reach");
  const ParameterSpace space(base, opt.free, opt.bounds);
  const Objective objective(targets.table, nullptr,
                            std::max(opt.elastic_strain, base.test.small_strain),
                            base.test.axial_strain_max);
  // The reach compares no curve: its shears end past the peak.
  const LevelSettings ls = level_settings(base, opt, space, objective, false);

  const fs::path dir(opt.out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error("cannot create output directory '" + dir.string() +
                             "': " + ec.message());
  // The journal's identity, as a calibration's names it: a later `triax calibrate` in the
  // same folder replays these tests.
  const fs::path jpath = dir / "journal.jsonl";
  Journal journal(jpath.string(), journal_header(base, targets, opt, ls));
  if (journal.resumed())
    log("resuming from %s: %zu tests journaled", jpath.c_str(), journal.size());
  Levels levels(base, ls, dir, journal.resumed(), log);
  levels.prepare();
  Evaluation ev(space, objective, levels, evaluator, journal, opt, log);
  log("%zu free parameters, %zu targets at %zu pressures; evaluator: %s", space.size(),
      objective.size(), targets.table.rows.size(), evaluator.describe().c_str());
  ReachSettings s;
  s.samples = opt.reach_samples;
  ReachOutcome out;
  out.result = run_reach_phase(ev, levels, space, objective, s, opt.elastic_strain, log);
  write_reach_files(dir, out.result);
  if (!out.result.complete) {
    log("reach: stopped before the design was complete (%s holds the finished tests; rerun "
        "to continue)",
        jpath.c_str());
    out.exit_code = 3;
  } else {
    log_reach(out.result, log);
  }
  return out;
}

}  // namespace triax::studies
