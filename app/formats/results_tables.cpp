#include "app/formats/results_tables.hpp"

#include <cstddef>
#include <cstdio>
#include <limits>

#include "app/formats/results_file.hpp"

namespace triax::results {

using h5::Elem;

const h5::RowType& curve_row() {
  // File names and order are the format: readers in any language match them by name.
  static const h5::RowType row{
      sizeof(CurvePoint),
      {{"step", offsetof(CurvePoint, step), Elem::I64},
       {"time_s", offsetof(CurvePoint, time), Elem::F64},
       {"eps1", offsetof(CurvePoint, eps1), Elem::F64},
       {"epsv", offsetof(CurvePoint, epsv), Elem::F64},
       {"eps3", offsetof(CurvePoint, eps3), Elem::F64},
       {"sigma1_pa", offsetof(CurvePoint, sigma1), Elem::F64},
       {"sigma3_pa", offsetof(CurvePoint, sigma3), Elem::F64},
       {"q_pa", offsetof(CurvePoint, q), Elem::F64},
       {"p_pa", offsetof(CurvePoint, p), Elem::F64},
       {"porosity", offsetof(CurvePoint, porosity), Elem::F64},
       {"coordination", offsetof(CurvePoint, coordination), Elem::F64},
       {"unbalanced", offsetof(CurvePoint, unbalanced), Elem::F64},
       {"sliding_fraction", offsetof(CurvePoint, sliding_fraction), Elem::F64},
       {"rolling_fraction", offsetof(CurvePoint, rolling_fraction), Elem::F64}}};
  return row;
}

const h5::RowType& wall_row() {
  static const h5::RowType row{sizeof(WallRow),
                               {{"axis", offsetof(WallRow, axis), Elem::I32},
                                {"side", offsetof(WallRow, side), Elem::I32},
                                {"position_m", offsetof(WallRow, position_m), Elem::F64},
                                {"force_n", offsetof(WallRow, force_n), Elem::F64},
                                {"stress_pa", offsetof(WallRow, stress_pa), Elem::F64}}};
  return row;
}

double attribute_or(const h5::Object& o, const std::string& name, double fallback) {
  return o.has_attribute(name) ? o.attribute_double(name) : fallback;
}

int64_t attribute_or(const h5::Object& o, const std::string& name, int64_t fallback) {
  return o.has_attribute(name) ? o.attribute_int(name) : fallback;
}

std::string text_attribute_or_empty(const h5::Object& o, const std::string& name) {
  return o.has_attribute(name) ? o.attribute_text(name) : std::string();
}

void write_summary(h5::Group& g, const TestSummary& s) {
  const MacroParameters& m = s.macro;
  g.set_attribute("sigma3_kpa", s.sigma3 / 1e3);
  g.set_attribute("young_modulus_mpa", m.young_modulus / 1e6);
  g.set_attribute("secant_modulus_1pct_mpa", m.secant_modulus_1pct / 1e6);
  g.set_attribute("poisson_ratio", m.poisson_ratio);
  if (const std::string why = poisson_note_text(m.poisson_ratio); !why.empty())
    g.set_attribute("poisson_ratio_note", why);
  g.set_attribute("modulus_window_rule", std::string(modulus_rule_name(m.modulus.window.rule)));
  g.set_attribute("modulus_window_eps1_from", m.modulus.eps1_from);
  g.set_attribute("modulus_window_eps1_to", m.modulus.eps1_to);
  g.set_attribute("modulus_window_q_ref_kpa", m.modulus.q_ref / 1e3);
  g.set_attribute("modulus_window_q_from_fraction", m.modulus.q_from_fraction);
  g.set_attribute("modulus_window_q_to_fraction", m.modulus.q_to_fraction);
  g.set_attribute("modulus_window_points", m.modulus.points);
  // In words for the reader; read_summary does not take it back (it is made from the fit).
  if (const std::string note = modulus_note_text(m.modulus); !note.empty())
    g.set_attribute("modulus_window_note", note);
  g.set_attribute("peak_friction_angle_deg", m.peak_friction_deg);
  g.set_attribute("dilatancy_angle_deg", m.dilatancy_deg);
  g.set_attribute("peak_deviator_kpa", m.peak_deviator / 1e3);
  g.set_attribute("axial_strain_at_peak", m.axial_strain_at_peak);
  g.set_attribute("characteristic_axial_strain", m.characteristic_strain);
  g.set_attribute("characteristic_volumetric_strain", m.characteristic_epsv);
  g.set_attribute("initial_porosity", s.initial_porosity);
  g.set_attribute("particles", s.particles);
  g.set_attribute("steps", s.steps);
  g.set_attribute("wall_seconds", s.wall_seconds);
  g.set_attribute("status", s.status);
  if (!s.notes.empty()) g.set_attribute("notes", s.notes);  // e.g. resumed across engines
}

TestSummary read_summary(const h5::Group& g) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  TestSummary s;
  MacroParameters& m = s.macro;
  s.sigma3 = attribute_or(g, "sigma3_kpa", kNaN) * 1e3;
  m.young_modulus = attribute_or(g, "young_modulus_mpa", kNaN) * 1e6;
  m.secant_modulus_1pct = attribute_or(g, "secant_modulus_1pct_mpa", kNaN) * 1e6;
  m.poisson_ratio = attribute_or(g, "poisson_ratio", kNaN);
  // Files from before the rule existed have none of these: their rule was small_strain.
  m.modulus.window.rule = text_attribute_or_empty(g, "modulus_window_rule") == "elastic"
                              ? ModulusRule::Elastic
                              : ModulusRule::SmallStrain;
  m.modulus.eps1_from = attribute_or(g, "modulus_window_eps1_from", kNaN);
  m.modulus.eps1_to = attribute_or(g, "modulus_window_eps1_to", kNaN);
  m.modulus.q_ref = attribute_or(g, "modulus_window_q_ref_kpa", kNaN) * 1e3;
  m.modulus.q_from_fraction = attribute_or(g, "modulus_window_q_from_fraction", kNaN);
  m.modulus.q_to_fraction = attribute_or(g, "modulus_window_q_to_fraction", kNaN);
  m.modulus.points = attribute_or(g, "modulus_window_points", int64_t{0});
  m.peak_friction_deg = attribute_or(g, "peak_friction_angle_deg", kNaN);
  m.dilatancy_deg = attribute_or(g, "dilatancy_angle_deg", kNaN);
  m.peak_deviator = attribute_or(g, "peak_deviator_kpa", kNaN) * 1e3;
  m.axial_strain_at_peak = attribute_or(g, "axial_strain_at_peak", kNaN);
  m.characteristic_strain = attribute_or(g, "characteristic_axial_strain", kNaN);
  m.characteristic_epsv = attribute_or(g, "characteristic_volumetric_strain", kNaN);
  s.initial_porosity = attribute_or(g, "initial_porosity", kNaN);
  s.particles = attribute_or(g, "particles", int64_t{0});
  s.steps = attribute_or(g, "steps", int64_t{0});
  s.wall_seconds = attribute_or(g, "wall_seconds", kNaN);
  s.status = text_attribute_or_empty(g, "status");
  s.notes = text_attribute_or_empty(g, "notes");
  return s;
}

std::string snapshot_name(size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/snapshots/%06zu", k);
  return buf;
}

void check_fabric_name(const std::string& path, const std::string& when) {
  if (when.empty() || when.find('/') != std::string::npos || when == "." || when == "..")
    throw ResultsError(path + ": fabric name '" + when + "' must be a plain name (e.g. final)");
}

}  // namespace triax::results
