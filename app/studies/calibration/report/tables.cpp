#include "app/studies/calibration/report/tables.hpp"

#include <cmath>

#include "app/formats/config_file.hpp"

namespace triax::studies::calibration {

Table evaluations_table(const Evaluation& ev) {
  const bool curves = ev.objective().curves() != nullptr;
  Table t;
  auto num = [&](const std::string& name, const std::string& unit) -> TableColumn& {
    t.columns.push_back({name, unit, false, {}, {}});
    return t.columns.back();
  };
  auto txt = [&](const std::string& name) -> TableColumn& {
    t.columns.push_back({name, "", true, {}, {}});
    return t.columns.back();
  };
  // Columns are created first, then filled (references stay valid once the vector is built).
  txt("phase"), txt("level"), num("evaluation", ""), num("candidate", ""), txt("source");
  for (const FreeParameter& p : ev.space().params()) num(p.key, "");
  num("sigma3_kPa", "kPa"), num("completed", ""), num("young_modulus_MPa", "MPa");
  num("poisson_ratio", ""), num("peak_friction_angle_deg", "deg"),
      num("dilatancy_angle_deg", "deg");
  num("peak_deviator_kPa", "kPa"), num("initial_porosity", ""), num("particles", ""),
      num("steps", "");
  num("err_E_rel", ""), num("err_nu_rel", ""), num("err_phi_deg", "deg"), num("err_psi_deg", "deg");
  if (curves) num("err_q_curve_rel", ""), num("err_epsv_curve_rel", "");
  num("wall_s", "s"), num("elapsed_s", "s");
  txt("error");
  const std::vector<TestRecord>& tests = ev.tests();
  for (size_t k = 0; k < tests.size(); ++k) {
    const TestRecord& r = tests[k];
    const MacroParameters& m = r.result.summary.macro;
    size_t c = 0;
    auto put = [&](double v) { t.columns[c++].numbers.push_back(v); };
    auto puts = [&](const std::string& s) { t.columns[c++].texts.push_back(s); };
    puts(r.phase), puts(r.level), put(double(k)), put(double(r.candidate)), puts(r.source);
    for (double v : r.params) put(v);
    put(r.sigma3 / 1e3), put(r.result.ok ? 1 : 0), put(m.young_modulus / 1e6), put(m.poisson_ratio);
    put(m.peak_friction_deg), put(m.dilatancy_deg), put(m.peak_deviator / 1e3);
    put(r.result.summary.initial_porosity), put(double(r.result.summary.particles));
    put(double(r.result.summary.steps));
    for (int q = 0; q < kMeasures; ++q) put(r.error[q]);
    if (curves)
      for (int q = 0; q < kCurveQuantities; ++q) put(r.curve_error[q]);
    put(r.result.wall_seconds), put(r.elapsed);
    puts(r.result.error);
  }
  return t;
}

Table candidates_table(const Evaluation& ev) {
  Table e;
  auto ecol = [&](const std::string& name, bool text) -> TableColumn& {
    e.columns.push_back({name, "", text, {}, {}});
    return e.columns.back();
  };
  ecol("candidate", false), ecol("phase", true), ecol("level", true);
  for (const FreeParameter& p : ev.space().params()) ecol(p.key, false);
  ecol("objective", false), ecol("largest_term", false), ecol("best_so_far", false);
  // What the calibration would return if stopped there: the best on the full sample.
  ecol("best_full_so_far", false);
  ecol("elapsed_s", false);
  double best = kInf, best_full = kInf;
  for (const Candidate& c : ev.candidates()) {
    size_t k = 0;
    e.columns[k++].numbers.push_back(double(c.id));
    e.columns[k++].texts.push_back(c.phase);
    e.columns[k++].texts.push_back(c.level);
    for (double v : c.x) e.columns[k++].numbers.push_back(v);
    const bool top = c.ok && ev.decisive(c);
    if (top) best = std::min(best, c.objective);
    if (top && c.full) best_full = std::min(best_full, c.objective);
    e.columns[k++].numbers.push_back(c.ok ? c.objective : kNan);
    e.columns[k++].numbers.push_back(c.ok ? c.max_term : kNan);
    e.columns[k++].numbers.push_back(std::isfinite(best) ? best : kNan);
    e.columns[k++].numbers.push_back(std::isfinite(best_full) ? best_full : kNan);
    e.columns[k++].numbers.push_back(c.elapsed);
  }
  return e;
}

void write_tables(const std::filesystem::path& dir, const Evaluation& ev, const TriaxConfig& base,
                  const std::string& target_origin) {
  const Table t = evaluations_table(ev);
  write_table_csv((dir / "calibration.csv").string(), t);
  write_table_h5(
      (dir / "calibration.h5").string(), "/evaluations", t,
      {{"creator", "triax calibrate"}, {"target", target_origin}, {"base_config", to_toml(base)}});
  write_table_csv((dir / "candidates.csv").string(), candidates_table(ev));
}

}  // namespace triax::studies::calibration
