#include "app/studies/calibration/reach/study.hpp"

#include <filesystem>
#include <sstream>

#include "app/formats/config_file.hpp"
#include "app/studies/calibration/evaluation.hpp"
#include "app/studies/calibration/journal.hpp"
#include "app/studies/calibration/levels.hpp"
#include "app/studies/calibration/parameter_space.hpp"
#include "app/studies/calibration/reach/reach_files.hpp"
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
  LevelSettings ls;
  ls.screen_count = opt.screen_count;
  ls.elastic_strain = opt.elastic_strain;
  ls.threads_per_test = opt.threads_per_test;
  ls.growth_threads = opt.growth_threads;
  ls.need_strength = objective.need_strength();
  for (const FreeParameter& p : space.params())
    if (p.key.rfind("sample.", 0) == 0) ls.sample_keys.push_back(p.key);
  if (!ls.sample_keys.empty() && !base.sample.packing_file.empty())
    throw ConfigError("--free " + ls.sample_keys[0] + ": the sample is read from " +
                      base.sample.packing_file +
                      ", so its generation keys change nothing; drop sample.packing_file");

  const fs::path dir(opt.out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error("cannot create output directory '" + dir.string() +
                             "': " + ec.message());
  // The journal's identity, as a calibration's names it: a later `triax calibrate` in the
  // same folder replays these tests.
  std::ostringstream header;
  header << to_toml(base) << "\ntarget=" << targets.origin() << "\nfree=";
  for (const std::string& f : opt.free) header << f << ",";
  header << "\nbounds=";
  for (const std::string& b : opt.bounds) header << b << ",";
  header << journal_identity(ls);
  const fs::path jpath = dir / "journal.jsonl";
  Journal journal(jpath.string(), header.str());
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
