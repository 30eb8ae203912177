// results.h5's side files: curve.csv, summary.json, a series' envelope.json.
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/formats/results_file.hpp"
#include "app/formats/summary_fields.hpp"

namespace triax {

namespace {

std::string csv_number(double x) {
  if (std::isnan(x)) return "nan";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);  // shortest text that reads back exactly
  return std::string(buf, res.ptr);
}

nlohmann::ordered_json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json modulus_window_fields(const ModulusFit& f) {
  nlohmann::ordered_json j;
  j["rule"] = modulus_rule_name(f.window.rule);
  if (f.window.rule == ModulusRule::SmallStrain) {
    j["small_strain"] = f.window.small_strain;
  } else {
    j["q_from"] = f.window.q_from;
    j["q_to"] = f.window.q_to;
  }
  j["eps1_from"] = number_or_null(f.eps1_from);
  j["eps1_to"] = number_or_null(f.eps1_to);
  j["q_ref_kpa"] = number_or_null(f.q_ref / 1e3);
  j["q_from_fraction"] = number_or_null(f.q_from_fraction);
  j["q_to_fraction"] = number_or_null(f.q_to_fraction);
  j["points"] = f.points;
  if (const std::string note = modulus_note_text(f); !note.empty()) j["note"] = note;
  return j;
}

std::string modulus_window_text(const ModulusFit& f) {
  if (f.points == 0)
    return std::string("E, nu: no fit (rule ") + modulus_rule_name(f.window.rule) + ")" +
           (f.note == ModulusNote::None ? "" : ": " + modulus_note_text(f));
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "E, nu over eps1 %.3g-%.3g %% (q %.2f-%.2f q_ref, %lld points, rule %s)",
                100 * f.eps1_from, 100 * f.eps1_to, f.q_from_fraction, f.q_to_fraction,
                static_cast<long long>(f.points), modulus_rule_name(f.window.rule));
  std::string s = buf;
  if (f.note != ModulusNote::None) s += "; " + modulus_note_text(f);
  return s;
}

void write_curve_csv(const std::string& path, const std::vector<CurvePoint>& curve) {
  std::string out =
      "step,time_s,eps1,epsv,eps3,sigma1_kpa,sigma3_kpa,q_kpa,p_kpa,porosity,coordination,"
      "unbalanced,sliding_fraction,rolling_fraction\n";
  for (const CurvePoint& p : curve) {
    out += std::to_string(p.step);
    for (double x :
         {p.time, p.eps1, p.epsv, p.eps3, p.sigma1 / 1e3, p.sigma3 / 1e3, p.q / 1e3, p.p / 1e3,
          p.porosity, p.coordination, p.unbalanced, p.sliding_fraction, p.rolling_fraction})
      out += ',' + csv_number(x);
    out += '\n';
  }
  write_text_file(path, out);
}

nlohmann::ordered_json summary_fields(const TestSummary& s) {
  const MacroParameters& m = s.macro;
  nlohmann::ordered_json j;
  j["sigma3_kpa"] = number_or_null(s.sigma3 / 1e3);
  j["young_modulus_mpa"] = number_or_null(m.young_modulus / 1e6);
  j["secant_modulus_1pct_mpa"] = number_or_null(m.secant_modulus_1pct / 1e6);
  j["poisson_ratio"] = number_or_null(m.poisson_ratio);
  if (const std::string why = poisson_note_text(m.poisson_ratio); !why.empty())
    j["poisson_ratio_note"] = why;
  j["modulus_window"] = modulus_window_fields(m.modulus);
  j["peak_friction_angle_deg"] = number_or_null(m.peak_friction_deg);
  j["dilatancy_angle_deg"] = number_or_null(m.dilatancy_deg);
  j["peak_deviator_kpa"] = number_or_null(m.peak_deviator / 1e3);
  j["axial_strain_at_peak"] = number_or_null(m.axial_strain_at_peak);
  j["characteristic_axial_strain"] = number_or_null(m.characteristic_strain);
  j["characteristic_volumetric_strain"] = number_or_null(m.characteristic_epsv);
  j["initial_porosity"] = number_or_null(s.initial_porosity);
  j["particles"] = s.particles;
  j["steps"] = s.steps;
  j["wall_seconds"] = number_or_null(s.wall_seconds);
  j["status"] = s.status;
  if (!s.notes.empty()) j["notes"] = s.notes;
  return j;
}

std::string summary_json(const TestSummary& s) {
  return summary_fields(s).dump(2) + "\n";
}

std::string envelope_json(const CoulombEnvelope& e, double wall_seconds,
                          const std::vector<TestSummary>& tests) {
  nlohmann::ordered_json j;
  j["friction_angle_deg"] = number_or_null(e.friction_angle_deg);
  j["rms_misfit_kpa"] = number_or_null(e.rms_misfit / 1e3);
  j["wall_seconds"] = number_or_null(wall_seconds);
  j["tests"] = nlohmann::ordered_json::array();
  for (const TestSummary& s : tests) j["tests"].push_back(summary_fields(s));
  return j.dump(2) + "\n";
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw ResultsError(path + ": cannot write: " + std::strerror(errno));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw ResultsError(path + ": write failed: " + std::strerror(errno));
}

}  // namespace triax
