// The calibration procedure (paper §6), from the folder's parts; calibration.hpp lists them.
//   1 elastic    Gauss-Newton on the elastic keys (kn, alpha) against E, nu (screen_elastic)
//   2 strength   Gauss-Newton on mu, beta, eta against phi, psi (screen)
//   3 joint      Gauss-Newton on every free key against every measure (screen)
//   4 full       output space mapping from the screen optimum to the full sample
//   5 refine     NLopt BOBYQA on the full level, until --budget-minutes or the evaluation limit
//   verify       `triax series` of the calibrated set on a freshly prepared full sample
//   sensitivity  each free key alone around the result (paper Fig. 11), screen level
#include <filesystem>
#include <sstream>

#include "app/formats/config_file.hpp"
#include "app/studies/calibration/calibration.hpp"
#include "app/studies/calibration/evaluation.hpp"
#include "app/studies/calibration/journal.hpp"
#include "app/studies/calibration/levels.hpp"
#include "app/studies/calibration/objective.hpp"
#include "app/studies/calibration/parameter_space.hpp"
#include "app/studies/calibration/report/report.hpp"
#include "app/studies/calibration/report/sensitivity.hpp"
#include "app/studies/calibration/report/tables.hpp"
#include "app/studies/calibration/report/verification.hpp"
#include "app/studies/calibration/search/gauss_newton.hpp"
#include "app/studies/calibration/search/refine.hpp"
#include "app/studies/calibration/search/space_mapping.hpp"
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

// The journal's identity: everything that decides which tests run.
std::string journal_header(const TriaxConfig& base, const CalibrationTargets& t,
                           const CalibrationOptions& opt) {
  std::ostringstream args;
  args << to_toml(base) << "\ntarget=" << t.origin() << "\nfree=";
  for (const std::string& f : opt.free) args << f << ",";
  args << "\nbounds=";
  for (const std::string& b : opt.bounds) args << b << ",";
  args << "\nscreen_count=" << opt.screen_count << "\nelastic_strain=" << opt.elastic_strain;
  if (t.has_curves()) args << "\ncurves=" << t.curves_path;
  return args.str();
}

CalibrationOutcome calibrate(const TriaxConfig& base, const CalibrationTargets& targets,
                             const CalibrationOptions& opt, Evaluator& evaluator) {
  const Log log(opt.quiet, opt.events);
  const ParameterSpace space(base, opt.free, opt.bounds);
  const TargetCurves* curves = targets.has_curves() ? &targets.curves : nullptr;
  TargetTable table = targets.table;
  if (curves) add_curve_pressures(table, *curves);
  const double elastic_end = std::max(opt.elastic_strain, base.test.small_strain);
  const Objective objective(table, curves, elastic_end, base.test.axial_strain_max);
  LevelSettings ls;
  ls.screen_count = opt.screen_count;
  ls.elastic_strain = opt.elastic_strain;
  ls.threads_per_test = opt.threads_per_test;
  ls.need_strength = objective.need_strength();
  for (const FreeParameter& p : space.params())
    if (p.key.rfind("sample.", 0) == 0) ls.sample_keys.push_back(p.key);
  if (!ls.sample_keys.empty() && !base.sample.packing_file.empty())
    throw ConfigError("--free " + ls.sample_keys[0] + ": the sample is read from " +
                      base.sample.packing_file +
                      ", so its generation keys change nothing; drop sample.packing_file");

  const fs::path dir = opt.out_dir;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error("cannot create output directory '" + dir.string() +
                             "': " + ec.message());
  Journal journal((dir / "journal.jsonl").string(), journal_header(base, targets, opt));
  if (journal.resumed())
    log("resuming from %s: %zu tests journaled (%.0f s of calibration time)%s",
        (dir / "journal.jsonl").c_str(), journal.size(), journal.last_elapsed(),
        journal.header_matches() ? "" : "; the arguments differ: only identical tests replay");
  Levels levels(base, ls, dir, journal.resumed(), log);
  Evaluation ev(space, objective, levels, evaluator, journal, opt, log);
  const std::string origin = targets.origin();
  ev.after_batch = [&] {
    try {
      write_tables(dir, ev, base, origin);
    } catch (const std::exception& e) {
      log("warning: %s", e.what());
    }
  };
  log("%zu free parameters, %zu error terms at %zu pressures; evaluator: %s", space.size(),
      objective.size(), table.rows.size(), evaluator.describe().c_str());
  for (const FreeParameter& p : space.params())
    log("  %-18s start %-10s bounds [%s, %s]%s", p.key.c_str(), fmtg(p.start).c_str(),
        fmtg(p.lo).c_str(), fmtg(p.hi).c_str(), p.log_scale ? " (log)" : "");
  if (curves)
    for (const TargetCurve& tc : curves->curves)
      log("target curve at %g kPa: %d q points, %d epsv points, to eps1 = %g%s", tc.sigma3 / 1e3,
          tc.count(CurveQuantity::Deviator), tc.count(CurveQuantity::Volumetric), tc.eps1.back(),
          tc.eps1.back() > base.test.axial_strain_max * 1.001
              ? " (past test.axial_strain_max: the points beyond it are not compared)"
              : "");
  levels.prepare();
  if (!levels.screening()) log("no screening level (packing file, or the sample is already small)");
  const Level &screen_elastic = levels.screen_elastic(), &screen = levels.screen(),
              &full = levels.full();

  std::vector<int> elastic_p, strength_p, all_p;
  for (size_t p = 0; p < space.size(); ++p) {
    all_p.push_back(int(p));
    if (is_elastic_key(space.params()[p].key)) elastic_p.push_back(int(p));
    if (is_strength_key(space.params()[p].key)) strength_p.push_back(int(p));
  }
  std::vector<Measure> elastic_m, strength_m;
  for (Measure m : {Measure::E, Measure::Nu})
    if (table.has(m)) elastic_m.push_back(m);
  for (Measure m : {Measure::Phi, Measure::Psi})
    if (table.has(m)) strength_m.push_back(m);
  const std::vector<Measure> all_m = measures_at(full.elastic);
  const bool need_strength = objective.need_strength();

  Candidate cur;
  cur.u = space.to_unit(space.start());
  Eigen::MatrixXd jac;
  // 1 elastic: kn sets E nearly linearly, alpha sets nu (paper §6 step 1)
  if (!elastic_p.empty() && !elastic_m.empty()) {
    log("phase elastic: %zu parameters against E/nu at the %s level", elastic_p.size(),
        screen_elastic.name.c_str());
    ev.enter_phase("elastic", screen_elastic.name);
    Candidate c =
        gauss_newton(ev, {"elastic", &screen_elastic, elastic_p, elastic_m, 6, nullptr}, cur);
    if (c.ok) cur = c;
  }
  // 2 strength: mu and beta the peak and the dilatancy, eta the post-peak (steps 2-3)
  if (need_strength && !strength_p.empty() && !strength_m.empty() && !ev.out_of_time()) {
    log("phase strength: %zu parameters against phi/psi at the %s level", strength_p.size(),
        screen.name.c_str());
    ev.enter_phase("strength", screen.name);
    Candidate start = cur;
    start.id = -1;  // not yet evaluated at this level
    Candidate c =
        gauss_newton(ev, {"strength", &screen, strength_p, strength_m, 4, nullptr}, start);
    if (c.ok) cur = c;
  }
  // 3 joint: every free parameter against every measure (the couplings: beta raises E, ...)
  const bool joint = need_strength || elastic_p.size() < space.size();
  if (joint && !ev.out_of_time()) {
    log("phase joint: %zu parameters at the %s level", space.size(), screen.name.c_str());
    ev.enter_phase("joint", screen.name);
    Candidate start = cur;
    if (start.level != screen.name) start.id = -1;
    Candidate c = gauss_newton(ev, {"joint", &screen, all_p, all_m, 3, &jac}, start);
    if (c.ok) cur = c;
  }
  // 4 full: the screen optimum on the full sample, then output space mapping
  if (levels.screening() && !ev.out_of_time()) {
    log("phase full: the screen optimum on the full sample (%s level), corrected screen "
        "steps between",
        full.name.c_str());
    Candidate start = cur;
    if (start.level != screen.name || start.id < 0) {
      start.id = -1;
      start = ev.evaluate("joint", screen, {start.u}).front();
    }
    if (start.ok) {
      Candidate c = space_mapping(ev, {&screen, &full, all_p, all_m, &jac}, start);
      if (c.ok) cur = c;
    }
  }
  // 5 refine: derivative-free joint refinement on the full level
  if (!ev.out_of_time()) {
    Candidate start = ev.best_full().id >= 0 ? ev.best_full() : cur;
    if (start.level != full.name) {
      start.id = -1;
      start = ev.evaluate("full", full, {start.u}).front();
    }
    if (start.ok && !ev.out_of_time()) {
      log("phase refine: NLopt %s from candidate %lld (error %.4g), at most %d candidates",
          space.size() >= 2 ? "BOBYQA" : "Sbplx", (long long)start.id, start.objective,
          opt.refine_evaluations);
      ev.enter_phase("refine", full.name);
      refine(ev, full, start, opt.refine_evaluations);
    }
  }

  const bool interrupted = opt.stop && opt.stop->load();
  std::string stopped_by = "converged";
  if (interrupted)
    stopped_by = "interrupted";
  else if (ev.elapsed() > opt.budget_minutes * 60)
    stopped_by = "budget";
  const Candidate best = ev.best();
  CalibrationOutcome out;
  if (best.id < 0) {
    log("no candidate completed every test; nothing calibrated");
    write_tables(dir, ev, base, origin);
    out.exit_code = interrupted ? 3 : 1;
    out.runs = ev.runs();
    out.replayed = ev.replayed();
    return out;
  }
  ReportContext rc{dir,
                   &base,
                   opt.config_origin,
                   origin,
                   targets.has_curves() ? targets.curves_path : "",
                   levels.screening(),
                   levels.screen_count(),
                   evaluator.describe(),
                   ev.elapsed()};
  log("best: candidate %lld (%s level), error %.4g; search %.0f s, %lld tests run, %lld replayed",
      (long long)best.id, best.level.c_str(), best.objective, ev.elapsed(), (long long)ev.runs(),
      (long long)ev.replayed());
  Verification check;
  if (!interrupted) {
    // Something usable before the check.
    write_calibrated_toml(rc, space, best);
    write_report_json(rc, ev, best, check.report, false, stopped_by);
    check = verify(space.apply(best.x), best.x, objective, dir, opt, evaluator.workers(), log);
    ev.add_runs(check.tests);
    if (opt.sensitivity && !(opt.stop && opt.stop->load()))
      write_sensitivity(ev, screen, best, dir);
  }
  write_tables(dir, ev, base, origin);
  write_calibrated_toml(rc, space, best);
  write_report_json(rc, ev, best, check.report, check.completed, stopped_by);
  out.calibrated = best.x;
  out.runs = ev.runs();
  out.replayed = ev.replayed();
  out.verified = check.completed;
  out.within_tolerance = check.completed && check.report.value("within_tolerance", false);
  if (check.completed && !opt.quiet) print_verification(check.report, curves != nullptr);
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
  return calibrate(base, targets, opt, evaluator);
}

CalibrationOutcome run_calibration(const TriaxConfig& base, const TargetTable& target,
                                   const CalibrationOptions& opt, Evaluator& evaluator) {
  CalibrationTargets t;
  t.table = target;
  t.table_path = target.origin;
  return calibrate(base, t, opt, evaluator);
}

}  // namespace triax::studies
