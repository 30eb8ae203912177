#include "app/studies/calibration/reach/reach_files.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/formats/results_file.hpp"

namespace triax::studies::calibration {

namespace {

using json = nlohmann::json;

// JSON has no NaN: what was not attained is null.
json num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}
double get(const json& j, const char* k) {
  return j.contains(k) && j[k].is_number() ? j[k].get<double>() : kNan;
}
// The table's units: MPa for E, the rest as they are.
double table_units(Measure m, double v) {
  return m == Measure::E ? v / 1e6 : v;
}
double si_units(Measure m, double v) {
  return m == Measure::E ? v * 1e6 : v;
}
Measure measure_named(const std::string& s) {
  for (int k = 0; k < kMeasures; ++k)
    if (s == measure_name(Measure(k))) return Measure(k);
  throw std::runtime_error("unknown measure '" + s + "'");
}
Verdict verdict_named(const std::string& s) {
  for (Verdict v : {Verdict::Reachable, Verdict::Conflicting, Verdict::Outside})
    if (s == verdict_name(v)) return v;
  throw std::runtime_error("unknown verdict '" + s + "'");
}
json values(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(num(x));
  return a;
}
std::vector<double> values_of(const json& j) {
  std::vector<double> v;
  if (j.is_array())
    for (const json& x : j) v.push_back(x.is_number() ? x.get<double>() : kNan);
  return v;
}

std::string csv_num(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

}  // namespace

json reach_json(const ReachResult& r) {
  json targets = json::array();
  for (const TargetReach& t : r.targets) {
    const Measure m = t.target.m;
    json with = json::array();
    for (int c : t.conflicts) with.push_back(r.targets[c].target.label());
    targets.push_back(
        {{"label", t.target.label()},
         {"row", t.target.row},
         {"sigma3_kPa", t.target.sigma3 / 1e3},
         {"measure", measure_name(m)},
         {"column", measure_column(m)},
         {"target", table_units(m, t.target.value)},
         {"weight", t.target.weight},
         {"verdict", verdict_name(t.verdict)},
         {"basis", t.basis},
         {"conflicts_with", with},
         {"attained_dem", {num(table_units(m, t.dem_min)), num(table_units(m, t.dem_max))}},
         {"nearest_dem",
          {{"value", num(table_units(m, t.nearest_dem))},
           {"distance_tolerances", num(t.nearest_dem_distance)},
           {"candidate", t.nearest_candidate},
           {"x", values(t.nearest_dem_x)}}},
         {"surrogate",
          {{"kind", t.surrogate},
           {"leave_one_out_tolerances", num(t.surrogate_loo)},
           {"trusted", t.surrogate_trusted},
           {"attained", {num(table_units(m, t.sur_min)), num(table_units(m, t.sur_max))}},
           {"nearest",
            {{"value", num(table_units(m, t.nearest_sur))},
             {"distance_tolerances", num(t.nearest_sur_distance)},
             {"x", values(t.nearest_sur_x)}}}}},
         {"compromise",
          {{"value", num(table_units(m, t.compromise))},
           {"distance_tolerances", num(t.compromise_distance)}}}});
  }
  return {
      {"identity", r.identity},
      {"level", r.level},
      {"design",
       {{"kind", "maximin Latin hypercube"},
        {"size", r.design_size},
        {"seed", r.seed},
        {"free", r.free_keys}}},
      {"complete", r.complete},
      {"runs", {{"run_this_session", r.runs}, {"replayed_from_journal", r.replayed}}},
      {"tolerances",
       {{"E_rel", r.tolerances.e_rel},
        {"nu_rel", r.tolerances.nu_rel},
        {"phi_deg", r.tolerances.phi_deg},
        {"psi_deg", r.tolerances.psi_deg}}},
      {"verdicts",
       {{"reachable", r.reachable()}, {"conflicting", r.conflicting()}, {"outside", r.outside()}}},
      {"targets", targets},
      {"compromise", {{"x", values(r.compromise_x)}, {"source", r.compromise_source}}}};
}

void write_reach_files(const std::filesystem::path& dir, const ReachResult& r) {
  write_text_file((dir / "reach.json").string(), reach_json(r).dump(2) + "\n");
  std::ostringstream csv;
  csv << "candidate";
  for (const std::string& k : r.free_keys) csv << ',' << k;
  csv << ",sigma3_kPa,ok,source,young_modulus_MPa,poisson_ratio,peak_friction_angle_deg,"
         "dilatancy_angle_deg,error\n";
  for (const ReachTest& t : r.tests) {
    csv << t.candidate;
    for (double x : t.x) csv << ',' << csv_num(x);
    std::string err = t.error;
    for (char& c : err)
      if (c == ',' || c == '\n' || c == '"') c = ' ';
    csv << ',' << csv_num(t.sigma3 / 1e3) << ',' << (t.ok ? 1 : 0) << ',' << t.source << ','
        << csv_num(t.e / 1e6) << ',' << csv_num(t.nu) << ',' << csv_num(t.phi) << ','
        << csv_num(t.psi) << ',' << err << '\n';
  }
  write_text_file((dir / "reach.csv").string(), csv.str());
}

std::optional<ReachResult> read_reach_json(const std::filesystem::path& dir,
                                           const std::string& identity) {
  std::ifstream in(dir / "reach.json");
  if (!in) return std::nullopt;
  try {
    const json j = json::parse(in);
    if (j.value("identity", "") != identity || !j.value("complete", false)) return std::nullopt;
    ReachResult r;
    r.identity = identity;
    r.level = j.value("level", "");
    r.complete = true;
    r.design_size = j["design"].value("size", 0);
    r.seed = j["design"].value("seed", uint64_t(1));
    r.free_keys = j["design"]["free"].get<std::vector<std::string>>();
    const json& tol = j["tolerances"];
    r.tolerances.e_rel = tol.value("E_rel", r.tolerances.e_rel);
    r.tolerances.nu_rel = tol.value("nu_rel", r.tolerances.nu_rel);
    r.tolerances.phi_deg = tol.value("phi_deg", r.tolerances.phi_deg);
    r.tolerances.psi_deg = tol.value("psi_deg", r.tolerances.psi_deg);
    for (const json& t : j["targets"]) {
      TargetReach tr;
      const Measure m = measure_named(t["measure"].get<std::string>());
      tr.target = {t["row"].get<int>(), m, t["sigma3_kPa"].get<double>() * 1e3,
                   si_units(m, t["target"].get<double>()), t["weight"].get<double>()};
      tr.verdict = verdict_named(t["verdict"].get<std::string>());
      tr.basis = t.value("basis", "");
      tr.dem_min =
          si_units(m, t["attained_dem"][0].is_number() ? t["attained_dem"][0].get<double>() : kNan);
      tr.dem_max =
          si_units(m, t["attained_dem"][1].is_number() ? t["attained_dem"][1].get<double>() : kNan);
      tr.nearest_dem = si_units(m, get(t["nearest_dem"], "value"));
      tr.nearest_dem_distance = get(t["nearest_dem"], "distance_tolerances");
      tr.nearest_candidate = t["nearest_dem"].value("candidate", int64_t(-1));
      tr.nearest_dem_x = values_of(t["nearest_dem"]["x"]);
      const json& s = t["surrogate"];
      tr.surrogate = s.value("kind", "none");
      tr.surrogate_loo = get(s, "leave_one_out_tolerances");
      tr.surrogate_trusted = s.value("trusted", false);
      tr.nearest_sur = si_units(m, get(s["nearest"], "value"));
      tr.nearest_sur_distance = get(s["nearest"], "distance_tolerances");
      tr.nearest_sur_x = values_of(s["nearest"]["x"]);
      tr.compromise = si_units(m, get(t["compromise"], "value"));
      tr.compromise_distance = get(t["compromise"], "distance_tolerances");
      r.targets.push_back(std::move(tr));
    }
    // Conflicts by label, now that every target is known.
    for (size_t k = 0; k < r.targets.size(); ++k)
      for (const json& name : j["targets"][k]["conflicts_with"])
        for (size_t c = 0; c < r.targets.size(); ++c)
          if (r.targets[c].target.label() == name.get<std::string>())
            r.targets[k].conflicts.push_back(int(c));
    r.compromise_x = values_of(j["compromise"]["x"]);
    r.compromise_source = j["compromise"].value("source", "");
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // damaged or of another layout: the reach runs again
  }
}

}  // namespace triax::studies::calibration
