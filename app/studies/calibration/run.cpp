// The calibration procedure (paper §6), from the folder's parts; calibration.hpp lists them.
//   0 reach      a space-filling design at the screen level: what the targets can be
//                (reach/), unreachable targets' weights lowered before the search
//   1 elastic    Gauss-Newton on the elastic keys (kn, alpha) against E, nu (screen_elastic)
//   2 strength   Gauss-Newton on mu, beta, eta against phi, psi (screen)
//   3 joint      Gauss-Newton on every free key against every measure (screen)
//   4 full       output space mapping from the screen optimum to the full sample
//   5 refine     NLopt BOBYQA on the full level, until --budget-minutes or the evaluation limit
//   (--strategy surrogate: 1-5 are a design and a surrogate trust region, search/surrogate.hpp)
//   (--strategy fast: 1 on full_elastic, an anchor on the full sample, 2 shifted by it, 3 and
//    4 on the blended level of search/blended_level.hpp, no 5)
//   verify       `triax series` of the calibrated set on the search's own full-level sample
//   sensitivity  each free key alone around the result (paper Fig. 11), screen level (full
//                when the screen sample cannot reach it), and what the targets identify
#include <filesystem>
#include <memory>

#include "app/formats/config_file.hpp"
#include "app/studies/calibration/calibration.hpp"
#include "app/studies/calibration/evaluation.hpp"
#include "app/studies/calibration/journal.hpp"
#include "app/studies/calibration/levels.hpp"
#include "app/studies/calibration/objective.hpp"
#include "app/studies/calibration/parameter_space.hpp"
#include "app/studies/calibration/reach/before_search.hpp"
#include "app/studies/calibration/report/identifiability.hpp"
#include "app/studies/calibration/report/report.hpp"
#include "app/studies/calibration/report/sensitivity.hpp"
#include "app/studies/calibration/report/tables.hpp"
#include "app/studies/calibration/report/verification.hpp"
#include "app/studies/calibration/search/fast.hpp"
#include "app/studies/calibration/search/gauss_newton.hpp"
#include "app/studies/calibration/search/refine.hpp"
#include "app/studies/calibration/search/space_mapping.hpp"
#include "app/studies/calibration/search/surrogate.hpp"
#include "app/studies/calibration/study_setup.hpp"
#include "engine/error.hpp"

namespace triax::studies {

namespace {

namespace fs = std::filesystem;
using namespace calibration;

bool is_elastic_key(const std::string& k) {
  return k == "material.kn_pa" || k == "material.alpha" || k == "material.young_pa" ||
         k == "material.poisson" || k == "material.shear_modulus_pa";
}
bool is_strength_key(const std::string& k) {
  return k == "material.mu_deg" || k == "material.beta" || k == "material.eta";
}

std::string fmtg(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// One calibration: its parts, and the procedure in run().
class Procedure {
 public:
  // Checks the free parameters, bounds and targets before anything is written (throws
  // ConfigError).
  Procedure(const TriaxConfig& base, const CalibrationTargets& targets,
            const CalibrationOptions& opt, Evaluator& evaluator);
  CalibrationOutcome run();

 private:
  void open();  // the output folder, the journal (resume), the levels' samples
  Candidate elastic(Candidate cur);
  Candidate strength(Candidate cur);
  Candidate joint(Candidate cur);
  Candidate map_to_full(Candidate cur);
  void refine_on_full(const Candidate& cur);
  void surrogate(const Candidate& cur);  // the whole search, --strategy surrogate
  void fast(Candidate cur);              // the whole search, --strategy fast
  CalibrationOutcome finish();           // verification, sensitivity, calibrated.toml, report.json

  const TriaxConfig& base_;
  const CalibrationTargets& targets_;
  const CalibrationOptions& opt_;
  Evaluator& evaluator_;
  const Log log_;
  const ParameterSpace space_;
  const TargetCurves* curves_;
  TargetTable table_;  // the target rows, the curves' pressures added
  Objective objective_;
  LevelSettings level_settings_;
  std::filesystem::path dir_;
  std::unique_ptr<Journal> journal_;
  std::unique_ptr<Levels> levels_;
  std::unique_ptr<Evaluation> ev_;
  // Which free parameters and measures each phase moves and matches.
  std::vector<int> elastic_p_, strength_p_, all_p_;
  std::vector<Measure> elastic_m_, strength_m_, all_m_;
  Eigen::MatrixXd jac_;  // the screen level's Jacobian, from the joint phase on
  ReachBeforeSearch reach_;
};

TargetTable with_curve_pressures(const CalibrationTargets& t) {
  TargetTable table = t.table;
  if (t.has_curves()) add_curve_pressures(table, t.curves);
  return table;
}

Procedure::Procedure(const TriaxConfig& base, const CalibrationTargets& targets,
                     const CalibrationOptions& opt, Evaluator& evaluator)
    : base_(base),
      targets_(targets),
      opt_(opt),
      evaluator_(evaluator),
      log_(opt.quiet, opt.events),
      space_(base, opt.free, opt.bounds),
      curves_(targets.has_curves() ? &targets.curves : nullptr),
      table_(with_curve_pressures(targets)),
      objective_(table_, curves_, std::max(opt.elastic_strain, base.test.small_strain),
                 base.test.axial_strain_max),
      dir_(opt.out_dir) {
  level_settings_ = level_settings(base, opt, space_, objective_, targets.has_curves());
  for (size_t p = 0; p < space_.size(); ++p) {
    all_p_.push_back(int(p));
    if (is_elastic_key(space_.params()[p].key)) elastic_p_.push_back(int(p));
    if (is_strength_key(space_.params()[p].key)) strength_p_.push_back(int(p));
  }
  for (Measure m : {Measure::E, Measure::Nu})
    if (table_.has(m)) elastic_m_.push_back(m);
  for (Measure m : {Measure::Phi, Measure::Psi})
    if (table_.has(m)) strength_m_.push_back(m);
}

void Procedure::open() {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec)
    throw std::runtime_error("cannot create output directory '" + dir_.string() +
                             "': " + ec.message());
  const fs::path jpath = dir_ / "journal.jsonl";
  journal_ = std::make_unique<Journal>(jpath.string(),
                                       journal_header(base_, targets_, opt_, level_settings_));
  if (journal_->resumed())
    log_("resuming from %s: %zu tests journaled (%.0f s of calibration time)%s", jpath.c_str(),
         journal_->size(), journal_->last_elapsed(),
         journal_->header_matches() ? "" : "; the arguments differ: only identical tests replay");
  levels_ = std::make_unique<Levels>(base_, level_settings_, dir_, journal_->resumed(), log_);
  ev_ =
      std::make_unique<Evaluation>(space_, objective_, *levels_, evaluator_, *journal_, opt_, log_);
  ev_->after_batch = [this] {
    try {
      write_tables(dir_, *ev_, base_, targets_.origin());
    } catch (const std::exception& e) {
      log_("warning: %s", e.what());
    }
  };
  log_("%zu free parameters, %zu error terms at %zu pressures; evaluator: %s", space_.size(),
       objective_.size(), table_.rows.size(), evaluator_.describe().c_str());
  for (const FreeParameter& p : space_.params())
    log_("  %-18s start %-10s bounds [%s, %s]%s", p.key.c_str(), fmtg(p.start).c_str(),
         fmtg(p.lo).c_str(), fmtg(p.hi).c_str(), p.log_scale ? " (log)" : "");
  if (curves_)
    for (const TargetCurve& tc : curves_->curves)
      log_("target curve at %g kPa: %d q points, %d epsv points, to eps1 = %g%s", tc.sigma3 / 1e3,
           tc.count(CurveQuantity::Deviator), tc.count(CurveQuantity::Volumetric), tc.eps1.back(),
           tc.eps1.back() > base_.test.axial_strain_max * 1.001
               ? " (past test.axial_strain_max: the points beyond it are not compared)"
               : "");
  levels_->prepare();
  all_m_ = measures_at(levels_->full().elastic);
  if (!levels_->screening())
    log_("no screening level (packing file, or the sample is already small)");
  // 0 reach: the verdicts before the search; the search's weights from them.
  reach_ = reach_before_search(*ev_, *levels_, space_, objective_, opt_, dir_, log_);
  if (reach_.lowered) {
    objective_ =
        Objective(*reach_.lowered, curves_, std::max(opt_.elastic_strain, base_.test.small_strain),
                  base_.test.axial_strain_max);
    ev_->rescore();
  }
}

// 1 elastic: kn sets E nearly linearly, alpha sets nu (paper §6 step 1), at small strain.
Candidate Procedure::elastic(Candidate cur) {
  if (elastic_p_.empty() || elastic_m_.empty()) return cur;
  const Level& L = levels_->screen_elastic();
  log_("phase elastic: %zu parameters against E/nu at the %s level", elastic_p_.size(),
       L.name.c_str());
  ev_->enter_phase("elastic", L.name);
  Candidate c = gauss_newton(*ev_, {"elastic", &L, elastic_p_, elastic_m_, 6, nullptr}, cur);
  return c.ok ? c : cur;
}

// 2 strength: mu and beta the peak and the dilatancy, eta the post-peak (steps 2-3).
Candidate Procedure::strength(Candidate cur) {
  if (!objective_.need_strength() || strength_p_.empty() || strength_m_.empty() ||
      ev_->out_of_time())
    return cur;
  const Level& L = levels_->screen();
  log_("phase strength: %zu parameters against phi/psi at the %s level", strength_p_.size(),
       L.name.c_str());
  ev_->enter_phase("strength", L.name);
  Candidate start = cur;
  start.id = -1;  // not yet evaluated at this level
  Candidate c = gauss_newton(*ev_, {"strength", &L, strength_p_, strength_m_, 4, nullptr}, start);
  return c.ok ? c : cur;
}

// 3 joint: every free parameter against every measure (the couplings: beta raises E, ...).
Candidate Procedure::joint(Candidate cur) {
  const bool joint = objective_.need_strength() || elastic_p_.size() < space_.size();
  if (!joint || ev_->out_of_time()) return cur;
  const Level& L = levels_->screen();
  log_("phase joint: %zu parameters at the %s level", space_.size(), L.name.c_str());
  ev_->enter_phase("joint", L.name);
  Candidate start = cur;
  if (start.level != L.name) start.id = -1;
  Candidate c = gauss_newton(*ev_, {"joint", &L, all_p_, all_m_, 3, &jac_}, start);
  return c.ok ? c : cur;
}

// 4 full: the screen optimum on the full sample, then output space mapping.
Candidate Procedure::map_to_full(Candidate cur) {
  if (!levels_->screening() || ev_->out_of_time()) return cur;
  const Level &screen = levels_->screen(), &full = levels_->full();
  log_(
      "phase full: the screen optimum on the full sample (%s level), corrected screen "
      "steps between",
      full.name.c_str());
  Candidate start = cur;
  if (start.level != screen.name || start.id < 0) {
    start.id = -1;
    start = ev_->evaluate("joint", screen, {start.u}).front();
  }
  if (!start.ok) return cur;
  Candidate c = space_mapping(*ev_, {&screen, &full, all_p_, all_m_, &jac_}, start);
  return c.ok ? c : cur;
}

// 5 refine: derivative-free joint refinement on the full level, to the budget.
void Procedure::refine_on_full(const Candidate& cur) {
  if (ev_->out_of_time()) return;
  const Level& full = levels_->full();
  Candidate start = ev_->best_full().id >= 0 ? ev_->best_full() : cur;
  if (start.level != full.name) {
    start.id = -1;
    start = ev_->evaluate("full", full, {start.u}).front();
  }
  if (!start.ok || ev_->out_of_time()) return;
  log_("phase refine: NLopt %s from candidate %lld (error %.4g), at most %d candidates",
       space_.size() >= 2 ? "BOBYQA" : "Sbplx", (long long)start.id, start.objective,
       opt_.refine_evaluations);
  ev_->enter_phase("refine", full.name);
  refine(*ev_, full, start, opt_.refine_evaluations);
}

// The surrogate strategy: every candidate the farm has measured trains the models.
void Procedure::surrogate(const Candidate& cur) {
  const bool strength = objective_.need_strength();
  SurrogateSearch s;
  s.screen = strength ? &levels_->screen() : &levels_->screen_elastic();
  s.full = strength ? &levels_->full() : &levels_->full_elastic();
  s.measures = all_m_;
  s.batch = std::max(1, evaluator_.workers());
  s.history = ev_->candidates();
  // A sample key's values on a grid of 1/100 of its range: each distinct value grows a sample.
  for (const FreeParameter& p : space_.params())
    s.grid.push_back(p.key.rfind("sample.", 0) == 0 ? 0.01 : 0.0);
  surrogate_search(*ev_, s, cur);
}

// The fast strategy (search/fast.hpp); with one sample, or E/nu only, the blend would be
// the full level: the staged phases 1-3 there.
void Procedure::fast(Candidate cur) {
  if (!levels_->screening() || !objective_.need_strength()) {
    cur = elastic(cur);
    cur = strength(cur);
    joint(cur);
    return;
  }
  FastSearch s;
  s.full_elastic = &levels_->full_elastic();
  s.screen = &levels_->screen();
  s.full = &levels_->full();
  s.elastic_params = elastic_p_;
  s.strength_params = strength_p_;
  s.all_params = all_p_;
  s.elastic_measures = elastic_m_;
  s.strength_measures = strength_m_;
  s.all_measures = all_m_;
  fast_search(*ev_, s, cur);
}

CalibrationOutcome Procedure::run() {
  open();
  Candidate cur;
  cur.u = space_.to_unit(space_.start());
  if (opt_.strategy == "surrogate") {
    surrogate(cur);
    return finish();
  }
  if (opt_.strategy == "fast") {
    fast(cur);
    return finish();
  }
  cur = elastic(cur);      // kn, alpha against E, nu at small strain
  cur = strength(cur);     // mu, beta, eta against phi, psi on the same assembly
  cur = joint(cur);        // every key against every measure
  cur = map_to_full(cur);  // the screen optimum carried to the full sample
  refine_on_full(cur);     // derivative-free, until the budget
  return finish();         // the best verified by an independent series
}

CalibrationOutcome Procedure::finish() {
  const bool interrupted = opt_.stop && opt_.stop->load();
  const Candidate best = ev_->best();
  const std::string stopped_by = stop_reason(interrupted, ev_->budget_spent(), best);
  CalibrationOutcome out;
  if (best.id < 0) {
    log_("no candidate completed every test; nothing calibrated");
    write_tables(dir_, *ev_, base_, targets_.origin());
    out.exit_code = interrupted ? 3 : 1;
    out.runs = ev_->runs();
    out.replayed = ev_->replayed();
    return out;
  }
  ReportContext rc{dir_,
                   &base_,
                   opt_.config_origin,
                   targets_.origin(),
                   targets_.has_curves() ? targets_.curves_path : "",
                   levels_->screening(),
                   levels_->screen_count(),
                   evaluator_.describe(),
                   ev_->elapsed(),
                   "",
                   nullptr};
  log_("best: candidate %lld (%s level), error %.4g; search %.0f s, %lld tests run, %lld replayed",
       (long long)best.id, best.level.c_str(), best.objective, ev_->elapsed(),
       (long long)ev_->runs(), (long long)ev_->replayed());
  if (stopped_by == "stalled")
    log_(
        "the search ended with budget left and a term outside its tolerance: stalled, not "
        "converged");
  // One preparation protocol: the check runs on the search's own full-level sample.
  TriaxConfig calibrated = space_.apply(best.x);
  try {
    rc.packing = levels_->sample_path(levels_->full(), calibrated);
    calibrated.sample.packing_file = rc.packing;
  } catch (const SimulationError& e) {
    log_("the full level cannot grow the best's sample (%s): the verification grows its own",
         e.what());
  }
  Verification check;
  std::vector<std::string> identified;
  if (!interrupted) {
    // Something usable before the check.
    write_calibrated_toml(rc, space_, best);
    write_report_json(rc, *ev_, best, check.report, false, stopped_by);
    add_reach_to_report(dir_, reach_);
    check = verify(calibrated, best.x, objective_, dir_, opt_, evaluator_.workers(), log_);
    ev_->add_runs(check.tests);
    if (opt_.sensitivity && !(opt_.stop && opt_.stop->load())) {
      const SensitivityRuns sr = write_sensitivity(*ev_, *levels_, best, dir_);
      const Identifiability id = identifiability_from_sensitivity(objective_, sr);
      rc.identifiability = identifiability_json(id, space_, sr.centre.u, sr.level);
      identified = identifiability_lines(id, space_, sr.centre.u);
    }
  }
  write_tables(dir_, *ev_, base_, targets_.origin());
  write_calibrated_toml(rc, space_, best);
  write_report_json(rc, *ev_, best, check.report, check.completed, stopped_by);
  add_reach_to_report(dir_, reach_);
  out.calibrated = best.x;
  out.runs = ev_->runs();
  out.replayed = ev_->replayed();
  out.verified = check.completed;
  out.within_tolerance = check.completed && check.report.value("within_tolerance", false);
  if (check.completed && !opt_.quiet) print_verification(check.report, curves_ != nullptr);
  if (!opt_.quiet)
    for (const std::string& line : identified) std::printf("%s\n", line.c_str());
  out.exit_code = interrupted ? 3 : (check.completed ? 0 : 1);
  return out;
}

}  // namespace

CalibrationTargets load_calibration_targets(const std::string& table_path,
                                            const std::string& curves_path) {
  if (table_path.empty() && curves_path.empty())
    throw TargetError(
        "calibrate needs a target: a table (--target) and/or measured curves "
        "(--target-curves)");
  CalibrationTargets t;
  t.table_path = table_path;
  t.curves_path = curves_path;
  if (!table_path.empty()) t.table = load_target_table(table_path);
  if (!curves_path.empty()) {
    t.curves = load_target_curves(curves_path);
    if (table_path.empty()) t.table.origin = curves_path;
    add_curve_pressures(t.table, t.curves);
  }
  return t;
}

CalibrationOutcome run_calibration(const TriaxConfig& base, const CalibrationTargets& targets,
                                   const CalibrationOptions& opt, Evaluator& evaluator) {
  return Procedure(base, targets, opt, evaluator).run();
}

CalibrationOutcome run_calibration(const TriaxConfig& base, const TargetTable& target,
                                   const CalibrationOptions& opt, Evaluator& evaluator) {
  CalibrationTargets t;
  t.table = target;
  t.table_path = target.origin;
  return Procedure(base, t, opt, evaluator).run();
}

}  // namespace triax::studies
