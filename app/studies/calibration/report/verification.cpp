#include "app/studies/calibration/report/verification.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>

#include "app/formats/results_file.hpp"
#include "app/session/run_directory.hpp"
#include "app/session/run_loop.hpp"
#include "engine/macro.hpp"
#include "engine/triaxial_test.hpp"

namespace triax::studies::calibration {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {
json jnum(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

// verification/sigma3_<P>kPa, as `triax series` names its folders.
std::string pressure_dir(double sigma3) {
  char name[64];
  std::snprintf(name, sizeof name, "sigma3_%gkPa", sigma3 / 1e3);
  return name;
}
}  // namespace

Verification verify(const TriaxConfig& cfg, const std::vector<double>& x,
                    const Objective& objective, const fs::path& dir, const CalibrationOptions& opt,
                    int evaluator_workers, const Log& log) {
  Verification result;
  const TargetTable& target = objective.target();
  const TargetCurves* curves = objective.curves();
  const Tolerances& tol_ = objective.tolerances();
  const fs::path vdir = dir / "verification";
  fs::create_directories(vdir);
  if (opt.events && opt.events->on_phase) opt.events->on_phase("verify", "series");
  // On a packing (the search's own full-level sample) every test starts from the file, as
  // each of the search's tests did: the same protocol, so the same numbers. Otherwise the
  // sample is grown once and copied, as `triax series` does.
  const bool from_packing = !cfg.sample.packing_file.empty();
  if (from_packing)
    log("verification: a series of the calibrated set on %s (the search's full-level sample)",
        cfg.sample.packing_file.c_str());
  else
    log("verification: a series of the calibrated set on a sample grown from its config");
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<TriaxialTest> prep;
  if (!from_packing) {
    try {
      prep = std::make_unique<TriaxialTest>(cfg);
      while (prep->stage() == Stage::Generation && !(opt.stop && opt.stop->load()))
        prep->advance(1000);
    } catch (const std::exception& e) {
      log("verification: sample preparation failed: %s", e.what());
      return result;
    }
    if (prep->stage() == Stage::Generation) return result;
  }
  const size_t n = target.rows.size();
  std::vector<TestSummary> sums(n);
  std::vector<std::vector<CurvePoint>> dem(n);
  std::vector<std::string> errors(n);
  std::vector<bool> done(n, false);
  std::atomic<size_t> next{0};
  std::mutex m;
  auto work = [&]() {
    for (;;) {
      const size_t k = next.fetch_add(1);
      if (k >= n) return;
      TriaxConfig c = cfg;
      c.test.sigma3 = target.rows[k].sigma3;
      if (opt.threads_per_test > 0) c.test.threads = opt.threads_per_test;
      try {
        // A folder like every run's (app/session), so a verified pressure opens in
        // `triax plot`, the studio and ParaView as a `triax series` one does.
        std::unique_ptr<TriaxialTest> test = prep ? std::make_unique<TriaxialTest>(c, prep->world())
                                                  : std::make_unique<TriaxialTest>(c);
        TriaxialTest& t = *test;
        RunDirectory folder =
            RunDirectory::create((vdir / pressure_dir(c.test.sigma3)).string(), c);
        RunLoopOptions loop;
        loop.stop = opt.stop;
        loop.chunk = 500;
        const RunResult r = run_test(t, &folder, loop);
        sums[k] = r.summary;
        dem[k] = t.curve();
        done[k] = r.completed;
        if (!done[k]) errors[k] = r.error;
      } catch (const std::exception& e) {
        errors[k] = e.what();
      }
      std::lock_guard<std::mutex> lock(m);
      const MacroParameters& mm = sums[k].macro;
      log("  verify %g kPa: E %.1f MPa  nu %.3f  phi %.2f  psi %.2f  %.1f s%s%s",
          target.rows[k].sigma3 / 1e3, mm.young_modulus / 1e6, mm.poisson_ratio,
          mm.peak_friction_deg, mm.dilatancy_deg, sums[k].wall_seconds,
          done[k] ? "" : "  FAILED: ", errors[k].c_str());
    }
  };
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int workers = std::min({std::max(1, evaluator_workers), static_cast<int>(n), cores});
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.tests = static_cast<int64_t>(n);
  std::vector<MohrCircle> circles;
  json rows = json::array();
  json worst = {{"E_rel", 0.0}, {"nu_rel", 0.0}, {"phi_deg", 0.0}, {"psi_deg", 0.0}};
  const char* wkeys[kMeasures] = {"E_rel", "nu_rel", "phi_deg", "psi_deg"};
  bool all_done = true, within = true;
  for (size_t k = 0; k < n; ++k) {
    const TargetRow& row = target.rows[k];
    const std::string name = pressure_dir(row.sigma3);
    fs::create_directories(vdir / name);  // also where the test could not start
    const TargetCurve* tc = curves ? curves->at(row.sigma3) : nullptr;
    if (tc) write_target_curve((vdir / name / "target_curve.csv").string(), *tc);
    const MacroParameters& mm = sums[k].macro;
    if (std::isfinite(mm.peak_friction_deg)) {
      const double s = std::sin(mm.peak_friction_deg * M_PI / 180);
      circles.push_back({row.sigma3 * (1 + s) / (1 - s), row.sigma3});
    }
    all_done = all_done && done[k];
    json jr = {{"sigma3_kPa", row.sigma3 / 1e3},
               {"young_modulus_MPa", jnum(mm.young_modulus / 1e6)},
               {"poisson_ratio", jnum(mm.poisson_ratio)},
               {"peak_friction_angle_deg", jnum(mm.peak_friction_deg)},
               {"dilatancy_angle_deg", jnum(mm.dilatancy_deg)},
               {"completed", bool(done[k])}};
    if (!errors[k].empty()) jr["error"] = errors[k];
    const double tolv[kMeasures] = {tol_.e_rel, tol_.nu_rel, tol_.phi_deg, tol_.psi_deg};
    const char* tk[kMeasures] = {"target_young_modulus_MPa", "target_poisson_ratio",
                                 "target_peak_friction_angle_deg", "target_dilatancy_angle_deg"};
    const char* ek[kMeasures] = {"error_E_rel", "error_nu_rel", "error_phi_deg", "error_psi_deg"};
    for (int q = 0; q < kMeasures; ++q) {
      if (!row.has(Measure(q))) continue;
      const double tv = row.get(Measure(q));
      const double err = raw_error(Measure(q), measure_of(sums[k], Measure(q)), tv);
      jr[tk[q]] = q == 0 ? tv / 1e6 : tv;
      jr[ek[q]] = jnum(err);
      if (row.w(Measure(q)) > 0) {
        if (!std::isfinite(err) || std::abs(err) > tolv[q]) within = false;
        if (std::isfinite(err))
          worst[wkeys[q]] = std::max(worst[wkeys[q]].get<double>(), std::abs(err));
        else
          worst[wkeys[q]] = nullptr;
      }
    }
    for (int q = 0; tc && q < kCurveQuantities; ++q) {
      if (!tc->has(CurveQuantity(q))) continue;
      int points = 0;
      const double err = curve_misfit(*tc, CurveQuantity(q), dem[k], &points);
      const std::string key = std::string(curve_quantity_name(CurveQuantity(q))) + "_curve_rel";
      jr["error_" + key] = jnum(err);
      jr["curve_points_" + std::string(curve_quantity_name(CurveQuantity(q)))] = points;
      if (!std::isfinite(err) || err > tol_.curve_rel) within = false;
      if (!worst.contains(key)) worst[key] = 0.0;
      if (std::isfinite(err) && !worst[key].is_null())
        worst[key] = std::max(worst[key].get<double>(), err);
      else
        worst[key] = nullptr;
    }
    rows.push_back(jr);
  }
  if (opt.events && opt.events->on_verified) {
    std::vector<CalibrationVerificationRow> vr(n);
    for (size_t k = 0; k < n; ++k) {
      vr[k].sigma3 = target.rows[k].sigma3;
      vr[k].completed = done[k];
      vr[k].error = errors[k];
      vr[k].summary = sums[k];
      vr[k].curve = dem[k];
    }
    opt.events->on_verified(x, vr);
  }
  const CoulombEnvelope env = fit_envelope(circles);
  write_text_file((vdir / "envelope.json").string(), envelope_json(env, wall, sums));
  result.report = {
      {"per_target", rows},
      {"worst_abs_error", worst},
      {"within_tolerance", within && all_done},
      {"envelope_friction_angle_deg", jnum(env.friction_angle_deg)},
      {"wall_seconds", wall},
      {"completed", all_done},
      {"sample", from_packing
                     ? "the packing calibrated.toml names (sample.packing_file): every "
                       "test starts from it, as the search's tests did"
                     : "grown from calibrated.toml's [sample] keys, as `triax series` does"}};
  result.completed = all_done;
  return result;
}

}  // namespace triax::studies::calibration
