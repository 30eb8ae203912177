#include "app/studies/calibration/report/report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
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
  toml << "\n# Runs as is: triax series --config calibrated.toml --pressures ...\n";
  TriaxConfig written = cal;
  written.test.threads = ctx.base->test.threads;
  if (!ctx.packing.empty()) {
    // The search's own full-level sample: the verification and any run of this file start
    // from the packing every candidate of the search started from.
    const std::filesystem::path p(ctx.packing);
    const std::filesystem::path rel = p.lexically_relative(ctx.dir);
    const bool under = !rel.empty() && *rel.begin() != "..";
    written.sample.packing_file = under ? rel.string() : p.string();
    const SampleConfig& g = cal.sample;
    if (ctx.base->sample.packing_file == ctx.packing)
      toml << "# The sample is the base config's packing file, as in every test of the search.\n";
    else
      toml
          << "# The sample is the search's full-level packing (sample.packing_file), grown once by "
             "frictionless\n# growth with the base config's material (kn = "
          << fmtg(ctx.base->material.kn, 6) << " Pa); its generation keys: count = " << g.count
          << ", porosity = " << fmtg(g.porosity, 10) << ", seed = " << g.seed
          << ".\n# Without packing_file the [sample] keys grow a new sample with this file's "
             "material: another packing.\n";
  }
  toml << "\n" << to_toml(written);
  write_text_file((ctx.dir / "calibrated.toml").string(), toml.str());
}

void copy_calibrated_toml(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::ifstream in(from / "calibrated.toml");
  if (!in) throw std::runtime_error("cannot read " + (from / "calibrated.toml").string());
  const std::string key = "packing_file = \"";
  const std::filesystem::path up =
      std::filesystem::absolute(from).lexically_normal().lexically_relative(
          std::filesystem::absolute(to).lexically_normal());
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) {
      const size_t end = line.find('"', key.size());
      const std::string value = line.substr(key.size(), end - key.size());
      if (!value.empty() && std::filesystem::path(value).is_relative())
        line = key + (up / value).generic_string() + line.substr(end);
    }
    out << line << "\n";
  }
  write_text_file((to / "calibrated.toml").string(), out.str());
}

std::string stop_reason(bool interrupted, bool over_budget, const Candidate& best) {
  if (interrupted) return "interrupted";
  if (over_budget) return "budget";
  return best.id >= 0 && std::isfinite(best.max_term) && best.max_term <= 1 ? "converged"
                                                                            : "stalled";
}

namespace {
// The verification's difference from the search's best on its own sample, per target and
// measure (verification - search; E and nu relative, the angles in degrees).
json verification_vs_search(const json& verification, const json& search_rows) {
  json out = json::object();
  if (!verification.contains("per_target")) return out;
  const char* keys[kMeasures] = {"young_modulus_MPa", "poisson_ratio", "peak_friction_angle_deg",
                                 "dilatancy_angle_deg"};
  const char* dk[kMeasures] = {"delta_E_rel", "delta_nu_rel", "delta_phi_deg", "delta_psi_deg"};
  json rows = json::array();
  json worst = json::object();
  for (const json& v : verification["per_target"]) {
    for (const json& c : search_rows) {
      if (std::abs(c["sigma3_kPa"].get<double>() - v["sigma3_kPa"].get<double>()) > 1e-9) continue;
      json r = {{"sigma3_kPa", v["sigma3_kPa"]}};
      for (int q = 0; q < kMeasures; ++q) {
        if (!v.contains(keys[q]) || v[keys[q]].is_null() || c[keys[q]].is_null()) continue;
        const double a = v[keys[q]].get<double>(), b = c[keys[q]].get<double>();
        const double d = q < 2 ? (b != 0 ? a / b - 1 : kNan) : a - b;
        r[dk[q]] = jnum(d);
        if (std::isfinite(d)) worst[dk[q]] = std::max(worst.value(dk[q], 0.0), std::abs(d));
      }
      rows.push_back(r);
    }
  }
  out["per_target"] = rows;
  out["worst_abs"] = worst;
  return out;
}
}  // namespace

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
  json outside = json::array();
  for (size_t s = 0;
       s < ev.objective().size() && best.r.size() == Eigen::Index(ev.objective().size()); ++s) {
    const ErrorTerm& t = ev.objective().terms()[s];
    const double v = std::abs(best.r[s]) / std::sqrt(t.weight);
    if (std::isfinite(v) && v > 1)
      outside.push_back({{"term", term_name(t)},
                         {"sigma3_kPa", ev.objective().target().rows[t.row].sigma3 / 1e3},
                         {"in_tolerances", v}});
  }
  cs["terms_outside_tolerance"] = outside;
  rep["calibration_sample"] = cs;
  // One preparation protocol for the search and its check (docs/calibration.md).
  rep["sample_protocol"] =
      ctx.packing.empty()
          ? "the verification grows its sample from calibrated.toml's [sample] keys with the "
            "calibrated material: not the search's sample"
          : "every sample is grown once by frictionless growth with the base config's material "
            "and written as a packing; every search test and the verification start from such "
            "a packing (the verification and calibrated.toml from the best's full-level one: " +
                ctx.packing + ")";
  rep["verification"] = verification;
  rep["verification_vs_search"] = verification_vs_search(verification, per);
  if (!ctx.identifiability.is_null()) rep["identifiability"] = ctx.identifiability;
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
