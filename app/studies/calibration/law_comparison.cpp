#include "app/studies/calibration/law_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/formats/config_file.hpp"
#include "app/formats/results_file.hpp"
#include "app/studies/calibration/report/report.hpp"

namespace triax::studies {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The elastic pair of each law, short and long names: {linear, hertz_mindlin}.
struct Pair {
  const char* linear;
  const char* hertz;
};
constexpr Pair kPairs[] = {{"kn", "young"},
                           {"material.kn_pa", "material.young_pa"},
                           {"alpha", "poisson"},
                           {"material.alpha", "material.poisson"}};

double number_or_nan(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : kNan;
}

}  // namespace

ContactLaw parse_contact_law(const std::string& name) {
  if (name == "linear") return ContactLaw::Linear;
  if (name == "hertz_mindlin") return ContactLaw::HertzMindlin;
  throw ConfigError("--laws: unknown contact law '" + name +
                    "' (expected linear or hertz_mindlin)");
}

const char* contact_law_name(ContactLaw law) {
  return law == ContactLaw::HertzMindlin ? "hertz_mindlin" : "linear";
}

std::string free_name_for_law(const std::string& name, ContactLaw law) {
  for (const Pair& p : kPairs) {
    if (law == ContactLaw::HertzMindlin && name == p.linear) return p.hertz;
    if (law == ContactLaw::Linear && name == p.hertz) return p.linear;
  }
  return name;
}

LawResult read_law_result(const std::string& dir, const Tolerances& tol) {
  const fs::path path = fs::path(dir) / "report.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot read the calibration's report");
  json rep;
  try {
    rep = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path.string() + ": not a calibration report (" + e.what() + ")");
  }
  LawResult r;
  r.dir = dir;
  r.law = parse_contact_law(rep.value("contact_law", std::string("linear")));
  r.objective = kNan;
  if (rep.contains("runs") && rep["runs"].is_object() && rep["runs"].contains("total") &&
      rep["runs"]["total"].is_number_integer())
    r.runs = rep["runs"]["total"].get<int64_t>();
  if (!rep.contains("verification") || !rep["verification"].is_object()) return r;
  const json& v = rep["verification"];
  double sum = 0;
  int terms = 0;
  bool all = true;
  auto term = [&](double t) {
    if (std::isfinite(t))
      sum += t * t, ++terms;
    else
      all = false;
  };
  // The objective over the verification's rows (its worst errors are in the report).
  struct Col {
    Measure m;
    const char *sim, *target;
  };
  const Col cols[] = {{Measure::E, "young_modulus_MPa", "target_young_modulus_MPa"},
                      {Measure::Nu, "poisson_ratio", "target_poisson_ratio"},
                      {Measure::Phi, "peak_friction_angle_deg", "target_peak_friction_angle_deg"},
                      {Measure::Psi, "dilatancy_angle_deg", "target_dilatancy_angle_deg"}};
  for (const json& row : v.value("per_target", json::array()))
    for (const Col& c : cols)
      if (const double tgt = number_or_nan(row, c.target); std::isfinite(tgt))
        term(normalised_term(c.m, number_or_nan(row, c.sim), tgt, tol));
  // The target curves' terms, where the calibration had some.
  for (const json& row : v.value("per_target", json::array()))
    for (const char* k : {"error_q_curve_rel", "error_epsv_curve_rel"})
      if (row.contains(k)) term(number_or_nan(row, k) / tol.curve_rel);
  const json worst = v.value("worst_abs_error", json::object());
  r.worst_e_rel = number_or_nan(worst, "E_rel");
  r.worst_nu_rel = number_or_nan(worst, "nu_rel");
  r.worst_phi_deg = number_or_nan(worst, "phi_deg");
  r.worst_psi_deg = number_or_nan(worst, "psi_deg");
  if (all && terms > 0) r.objective = sum / terms;
  return r;
}

CalibrationOutcome run_law_comparison(const TriaxConfig& base, const CalibrationTargets& target,
                                      const CalibrationOptions& opt,
                                      const std::vector<ContactLaw>& laws, Evaluator& evaluator) {
  if (laws.empty()) throw ConfigError("--laws: no contact law given");
  for (size_t i = 0; i < laws.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (laws[i] == laws[j])
        throw ConfigError(std::string("--laws: '") + contact_law_name(laws[i]) + "' named twice");
  fs::create_directories(opt.out_dir);
  std::vector<LawResult> results;
  CalibrationOutcome total;
  for (size_t i = 0; i < laws.size(); ++i) {
    const ContactLaw law = laws[i];
    TriaxConfig cfg = base;
    cfg.material.contact_law = law;
    CalibrationOptions o = opt;
    o.out_dir = (fs::path(opt.out_dir) / contact_law_name(law)).string();
    o.budget_minutes = opt.budget_minutes / static_cast<double>(laws.size());
    o.free.clear();
    for (const std::string& f : opt.free) o.free.push_back(free_name_for_law(f, law));
    o.bounds.clear();
    for (const std::string& b : opt.bounds) {
      const size_t eq = b.find('=');
      o.bounds.push_back(
          eq == std::string::npos ? b : free_name_for_law(b.substr(0, eq), law) + b.substr(eq));
    }
    if (!opt.quiet)
      std::fprintf(stderr, "calibrate: contact law %s (%zu of %zu), %.1f minutes, in %s\n",
                   contact_law_name(law), i + 1, laws.size(), o.budget_minutes, o.out_dir.c_str());
    const CalibrationOutcome out = run_calibration(cfg, target, o, evaluator);
    total.runs += out.runs;
    total.replayed += out.replayed;
    if (out.exit_code == 3) {  // interrupted: the law's best so far is written, stop here
      total.exit_code = 3;
      return total;
    }
    // A law none of whose candidates completed writes no report: it is in the comparison,
    // unverified, and loses.
    LawResult r;
    r.law = law;
    r.dir = o.out_dir;
    r.objective = kNan;
    if (fs::exists(fs::path(o.out_dir) / "report.json")) r = read_law_result(o.out_dir);
    r.outcome = out;
    results.push_back(r);
  }
  // The better law: the lower verification objective (an unverified law loses).
  size_t best = 0;
  for (size_t i = 1; i < results.size(); ++i) {
    const double a = results[i].objective, b = results[best].objective;
    if (std::isfinite(a) && (!std::isfinite(b) || a < b)) best = i;
  }
  json laws_json = json::array();
  std::ostringstream csv;
  csv << "contact_law,objective,worst_E_rel,worst_nu_rel,worst_phi_deg,worst_psi_deg,"
         "within_tolerance,runs,dir\n";
  auto jn = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  for (const LawResult& r : results) {
    laws_json.push_back({{"contact_law", contact_law_name(r.law)},
                         {"dir", fs::path(r.dir).filename().string()},
                         {"verification_objective", jn(r.objective)},
                         {"worst_abs_error",
                          {{"E_rel", jn(r.worst_e_rel)},
                           {"nu_rel", jn(r.worst_nu_rel)},
                           {"phi_deg", jn(r.worst_phi_deg)},
                           {"psi_deg", jn(r.worst_psi_deg)}}},
                         {"within_tolerance", r.outcome.within_tolerance},
                         {"runs", std::max(r.runs, r.outcome.runs)}});
    char line[512];
    std::snprintf(line, sizeof line, "%s,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%lld,%s\n",
                  contact_law_name(r.law), r.objective, r.worst_e_rel, r.worst_nu_rel,
                  r.worst_phi_deg, r.worst_psi_deg, r.outcome.within_tolerance ? 1 : 0,
                  static_cast<long long>(std::max(r.runs, r.outcome.runs)),
                  fs::path(r.dir).filename().string().c_str());
    csv << line;
  }
  const LawResult& b = results[best];
  if (!fs::exists(fs::path(b.dir) / "calibrated.toml"))
    throw std::runtime_error("no contact law gave a calibrated set (see " + opt.out_dir + "/*/)");
  json cmp = {{"target", target.origin()},
              {"base_config", opt.config_origin},
              {"laws", laws_json},
              {"better_law", contact_law_name(b.law)},
              {"objective_note",
               "mean square of the verification's normalised error terms (ln(E/E_lab)/0.1, "
               "(nu/nu_lab - 1)/0.1, (phi - phi_lab)/1 deg, (psi - psi_lab)/1 deg); 1 = every "
               "term at its tolerance"}};
  if (results.size() >= 2) {
    // By how much: the other laws' objectives over the better one's.
    json ratio = json::object();
    for (const LawResult& r : results)
      if (&r != &b)
        ratio[contact_law_name(r.law)] =
            jn(std::isfinite(r.objective) && b.objective > 0 ? r.objective / b.objective : kNan);
    cmp["objective_ratio_to_better"] = ratio;
  }
  write_text_file((fs::path(opt.out_dir) / "laws.json").string(), cmp.dump(2) + "\n");
  write_text_file((fs::path(opt.out_dir) / "laws.csv").string(), csv.str());
  calibration::copy_calibrated_toml(b.dir,
                                    opt.out_dir);  // its packing path rewritten for this folder
  if (!opt.quiet) {
    std::fprintf(stderr, "calibrate: law comparison (verification series of each law):\n");
    std::fprintf(stderr, "calibrate:   %-14s %10s %8s %8s %8s %8s\n", "law", "objective", "E %",
                 "nu %", "phi deg", "psi deg");
    for (const LawResult& r : results)
      std::fprintf(stderr, "calibrate:   %-14s %10.3g %8.1f %8.1f %8.2f %8.2f%s\n",
                   contact_law_name(r.law), r.objective, 100 * r.worst_e_rel, 100 * r.worst_nu_rel,
                   r.worst_phi_deg, r.worst_psi_deg, &r == &b ? "  <- better" : "");
  }
  total.calibrated = b.outcome.calibrated;
  total.verified = b.outcome.verified;
  total.within_tolerance = b.outcome.within_tolerance;
  for (const LawResult& r : results)
    if (r.outcome.exit_code != 0) total.exit_code = r.outcome.exit_code;
  return total;
}

}  // namespace triax::studies
