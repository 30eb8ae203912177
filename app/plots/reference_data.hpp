// Reference macro parameters to compare a run with: the Labenne sand laboratory tests and
// the paper's Table 3 (DEM), read from the CSVs in assets/reference/ (comment lines '#',
// one header line). Values as in the files: kPa, MPa, degrees.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace triax::plots {

struct ReferenceRow {
  double sigma3_kpa = 0;
  double young_mpa = 0;
  double poisson = 0;
  double phi_deg = 0;
  double psi_deg = 0;
};

struct ReferenceSet {
  std::string name;  // "Labenne lab", "Paper DEM (Table 3)"
  std::vector<ReferenceRow> rows;

  // The row at sigma3 (kPa), linearly interpolated between rows and clamped at the
  // ends; `exact` tells whether a row matched within 1 %. Empty set: nullopt.
  std::optional<ReferenceRow> at(double sigma3_kpa, bool* exact = nullptr) const;
};

// Parses the CSV text; throws std::runtime_error naming the file and line on bad input.
ReferenceSet parse_reference_csv(const std::string& text, const std::string& name,
                                 const std::string& origin);
ReferenceSet load_reference_csv(const std::string& path, const std::string& name);

// Peak deviator implied by a peak friction angle: q = 2 sin(phi) / (1 - sin(phi)) sigma3.
double peak_deviator_from_phi(double phi_deg, double sigma3);
// Dilatant slope of epsv(eps1) implied by psi (compression positive): -2 sin/(1 - sin).
double dilatant_slope_from_psi(double psi_deg);

}  // namespace triax::plots
