#include "app/studies/calibration/reach/before_search.hpp"

#include <fstream>

#include "app/formats/results_file.hpp"
#include "app/studies/calibration/reach/reach_files.hpp"

namespace triax::studies::calibration {

nlohmann::json ReachBeforeSearch::report_section() const {
  if (!done) return nullptr;
  return reach_report_section(result, changes, !lowered.has_value() && !changes.empty(), read);
}

ReachBeforeSearch reach_before_search(Evaluation& ev, Levels& levels, const ParameterSpace& space,
                                      const Objective& objective, const CalibrationOptions& opt,
                                      const std::filesystem::path& dir, const Log& log) {
  ReachBeforeSearch out;
  if (!opt.reach) return out;
  ReachSettings s;
  s.samples = opt.reach_samples;
  const double elastic_strain = opt.elastic_strain;
  const std::vector<ReachTarget> targets =
      reach_targets(objective.target(), levels.screen().elastic);
  if (targets.empty()) {
    log("reach: no table target that the %s level measures; no reach",
        levels.screen().name.c_str());
    return out;
  }
  const std::string id = reach_identity(space, levels.screen(), targets, s, elastic_strain);
  if (std::optional<ReachResult> r = read_reach_json(dir, id)) {
    out.result = std::move(*r);
    out.read = true;
    log("reach: read %s (the same design, config, bounds and targets)",
        (dir / "reach.json").c_str());
  } else {
    out.result = run_reach_phase(ev, levels, space, objective, s, elastic_strain, log);
    if (!out.result.complete) {
      log("reach: stopped before its design was complete; the weights are kept");
      return out;
    }
    try {
      write_reach_files(dir, out.result);
    } catch (const std::exception& e) {
      log("warning: %s", e.what());
    }
  }
  out.done = true;
  log_reach(out.result, log);
  out.changes = weight_changes(out.result, opt.lower_conflicting);
  for (const WeightChange& c : out.changes)
    log("reach: %s %s: weight %.3g -> %.3g (%s at %.2f tolerances)%s",
        out.result.targets[size_t(c.target)].target.label().c_str(),
        verdict_name(out.result.targets[size_t(c.target)].verdict), c.before, c.after,
        c.reason.c_str(), c.distance, opt.keep_weights ? "; kept (--keep-weights)" : "");
  if (!out.changes.empty() && !opt.keep_weights)
    out.lowered = with_weights(objective.target(), out.result, out.changes);
  return out;
}

void add_reach_to_report(const std::filesystem::path& dir, const ReachBeforeSearch& reach) {
  if (!reach.done) return;
  const std::filesystem::path p = dir / "report.json";
  std::ifstream in(p);
  if (!in) return;
  nlohmann::json rep = nlohmann::json::parse(in, nullptr, false);
  if (rep.is_discarded()) return;
  rep["reach"] = reach.report_section();
  write_text_file(p.string(), rep.dump(2) + "\n");
}

}  // namespace triax::studies::calibration
