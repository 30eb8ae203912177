#include "app/studies/calibration/report/report.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "app/formats/config_file.hpp"
#include "app/formats/results_file.hpp"

namespace triax::studies::calibration {

using json = nlohmann::json;

namespace {
json jnum(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}
std::string fmtg(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}
}  // namespace

void write_calibrated_toml(const ReportContext& ctx, const ParameterSpace& space,
                           const Candidate& best) {
  const TriaxConfig cal = space.apply(best.x);
  std::ostringstream toml;
  toml << "# Calibrated by `triax calibrate` against " << ctx.target_origin << "\n"
       << "# from " << (ctx.config_origin.empty() ? "<defaults>" : ctx.config_origin) << "; free: ";
  for (size_t p = 0; p < space.size(); ++p)
    toml << (p ? ", " : "") << space.params()[p].key << " = " << fmtg(best.x[p], 8);
  toml << "\n# Runs as is: triax series --config calibrated.toml --pressures ...\n\n";
  TriaxConfig written = cal;
  written.test.threads = ctx.base->test.threads;
  toml << to_toml(written);
  write_text_file((ctx.dir / "calibrated.toml").string(), toml.str());
}

void write_report_json(const ReportContext& ctx, const Evaluation& ev, const Candidate& best,
                       const json& verification, bool verified, const std::string& stopped_by) {
  const ParameterSpace& space = ev.space();
  const Tolerances& tol = ev.objective().tolerances();
  const size_t pressures = ev.objective().target().rows.size();
  const bool curves = !ctx.curves_origin.empty();
  json rep;
  rep["target"] = ctx.target_origin;
  rep["base_config"] = ctx.config_origin;
  rep["contact_law"] =
      ctx.base->material.contact_law == ContactLaw::HertzMindlin ? "hertz_mindlin" : "linear";
  rep["tolerances"] = {{"E_rel", tol.e_rel},
                       {"nu_rel", tol.nu_rel},
                       {"phi_deg", tol.phi_deg},
                       {"psi_deg", tol.psi_deg}};
  if (curves) {
    rep["target_curves"] = ctx.curves_origin;
    rep["tolerances"]["curve_rel"] = tol.curve_rel;
  }
  json fp = json::array();
  for (size_t p = 0; p < space.size(); ++p) {
    const FreeParameter& f = space.params()[p];
    fp.push_back({{"name", f.name},
                  {"key", f.key},
                  {"lo", f.lo},
                  {"hi", f.hi},
                  {"log_scale", f.log_scale},
                  {"start", f.start},
                  {"calibrated", best.x[p]}});
  }
  rep["free"] = fp;
  std::map<std::string, int64_t> by_level;
  int64_t total = 0;
  for (const TestRecord& r : ev.tests())
    if (r.counted) ++by_level[r.level], ++total;
  if (verified || verification.contains("per_target"))
    by_level["verify"] += static_cast<int64_t>(pressures), total += pressures;
  rep["runs"] = {{"total", total},
                 {"by_level", by_level},
                 {"replayed_from_journal", ev.replayed()},
                 {"run_this_session", ev.runs()},
                 {"reused_within_session", ev.reused()},
                 {"candidates", ev.candidates().size()}};
  rep["stopped_by"] = stopped_by;
  rep["screen_count"] = ctx.screening ? json(ctx.screen_count) : json(nullptr);
  // The best candidate on the calibration's own (common) sample.
  json cs = {{"candidate", best.id},
             {"level", best.level},
             {"objective", jnum(best.objective)},
             {"largest_term", jnum(best.max_term)}};
  json per = json::array();
  for (const TestRecord& r : ev.tests()) {
    if (r.candidate != best.id) continue;
    const MacroParameters& m = r.result.summary.macro;
    per.push_back({{"sigma3_kPa", r.sigma3 / 1e3},
                   {"young_modulus_MPa", jnum(m.young_modulus / 1e6)},
                   {"poisson_ratio", jnum(m.poisson_ratio)},
                   {"peak_friction_angle_deg", jnum(m.peak_friction_deg)},
                   {"dilatancy_angle_deg", jnum(m.dilatancy_deg)},
                   {"error_E_rel", jnum(r.error[0])},
                   {"error_nu_rel", jnum(r.error[1])},
                   {"error_phi_deg", jnum(r.error[2])},
                   {"error_psi_deg", jnum(r.error[3])}});
    if (curves) {
      per.back()["error_q_curve_rel"] = jnum(r.curve_error[0]);
      per.back()["error_epsv_curve_rel"] = jnum(r.curve_error[1]);
    }
  }
  cs["per_target"] = per;
  rep["calibration_sample"] = cs;
  rep["verification"] = verification;
  // On the calibration's own clock (earlier sessions included): the search alone, then
  // everything (search, verification and the sensitivity runs).
  rep["search_wall_seconds"] = ctx.search_elapsed >= 0 ? ctx.search_elapsed : ev.elapsed();
  rep["wall_seconds"] = std::max(ev.elapsed(), ev.now());
  rep["evaluator"] = ctx.evaluator;
  write_text_file((ctx.dir / "report.json").string(), rep.dump(2) + "\n");
}

void print_verification(const json& verification, bool curves) {
  std::fprintf(stderr, "calibrate: verification (the series of calibrated.toml):\n");
  std::printf("%10s %10s %10s %8s %8s %9s %9s %9s %9s\n", "sigma3_kPa", "E_MPa", "E_lab", "nu",
              "nu_lab", "phi_deg", "phi_lab", "psi_deg", "psi_lab");
  for (const json& r : verification["per_target"]) {
    auto g = [&](const char* k) {
      return r.contains(k) && !r[k].is_null() ? r[k].get<double>() : kNan;
    };
    std::printf("%10.0f %10.2f %10.2f %8.3f %8.3f %9.2f %9.2f %9.2f %9.2f", g("sigma3_kPa"),
                g("young_modulus_MPa"), g("target_young_modulus_MPa"), g("poisson_ratio"),
                g("target_poisson_ratio"), g("peak_friction_angle_deg"),
                g("target_peak_friction_angle_deg"), g("dilatancy_angle_deg"),
                g("target_dilatancy_angle_deg"));
    if (curves)
      std::printf("  curve misfit q %.3f epsv %.3f", g("error_q_curve_rel"),
                  g("error_epsv_curve_rel"));
    std::printf("\n");
  }
}

}  // namespace triax::studies::calibration
