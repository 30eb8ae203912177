// The calibration target: a laboratory table with one row per confining pressure, as in
// assets/reference/labenne_sand_experiment.csv. Columns (any subset of the four measures,
// in any order; other columns such as initial_porosity are ignored):
//   sigma3_kPa (required), young_modulus_MPa, poisson_ratio, peak_friction_angle_deg,
//   dilatancy_angle_deg,
//   weight_<measure column> or weight_E / weight_nu / weight_phi / weight_psi (>= 0,
//   default 1), weight (a factor for the whole row).
// '#' lines are comments; an empty measure cell means "no target there".
// SI units inside (Pa, degrees for angles, which are not converted).
#pragma once
#include <array>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace triax::studies {

// A bad target file; the message names the file, the line and the column.
class TargetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Measure { E = 0, Nu = 1, Phi = 2, Psi = 3 };
constexpr int kMeasures = 4;
const char* measure_name(Measure m);    // "E", "nu", "phi", "psi"
const char* measure_column(Measure m);  // "young_modulus_MPa", ...

struct TargetRow {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double sigma3 = 0;  // Pa
  // E in Pa, nu, phi and psi in degrees; NaN where the row has no target.
  std::array<double, kMeasures> value{nan, nan, nan, nan};
  std::array<double, kMeasures> weight{1, 1, 1, 1};
  int line = 0;  // in the file
  bool has(Measure m) const { return value[static_cast<int>(m)] == value[static_cast<int>(m)]; }
  double get(Measure m) const { return value[static_cast<int>(m)]; }
  double w(Measure m) const { return weight[static_cast<int>(m)]; }
};

struct TargetTable {
  std::string origin;                     // file name
  std::vector<TargetRow> rows;            // in file order
  std::array<bool, kMeasures> present{};  // measure columns in the file
  std::vector<std::string> ignored_columns;
  bool has(Measure m) const { return present[static_cast<int>(m)]; }
  std::vector<double> pressures() const;  // Pa, in file order
};

// Parses CSV text; `origin` names the file in messages. Throws TargetError.
TargetTable parse_target_table(const std::string& text, const std::string& origin);
TargetTable load_target_table(const std::string& path);

}  // namespace triax::studies
