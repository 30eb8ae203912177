#include "app/studies/calibration/target_table.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "app/studies/calibration/csv_fields.hpp"

namespace triax::studies {

namespace {

constexpr const char* kColumns[kMeasures] = {"young_modulus_MPa", "poisson_ratio",
                                             "peak_friction_angle_deg", "dilatancy_angle_deg"};
constexpr const char* kNames[kMeasures] = {"E", "nu", "phi", "psi"};

using csv::at;
using csv::split;
using csv::trim;

}  // namespace

const char* measure_name(Measure m) {
  return kNames[static_cast<int>(m)];
}
const char* measure_column(Measure m) {
  return kColumns[static_cast<int>(m)];
}

std::vector<double> TargetTable::pressures() const {
  std::vector<double> p;
  for (const TargetRow& r : rows) p.push_back(r.sigma3);
  return p;
}

TargetTable parse_target_table(const std::string& text, const std::string& origin) {
  TargetTable t;
  t.origin = origin;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0, header_line = 0;
  std::vector<std::string> header;
  // role of each column: -1 ignored, 0 sigma3, 1..4 measure, 11..14 weight of measure, 20 row
  // weight
  std::vector<int> role;
  std::map<double, int> seen;  // sigma3 (Pa) -> line
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f = split(line);
    if (header.empty()) {
      header = f;
      header_line = line_no;
      role.assign(f.size(), -1);
      std::map<std::string, int> where;
      for (size_t c = 0; c < f.size(); ++c) {
        const std::string& name = f[c];
        if (name.empty())
          throw TargetError(at(origin, line_no, int(c) + 1, "") +
                            "empty column name in the header");
        if (where.count(name))
          throw TargetError(at(origin, line_no, int(c) + 1, name) +
                            "column named twice (also column " + std::to_string(where[name] + 1) +
                            ")");
        where[name] = int(c);
        if (name == "sigma3_kPa") role[c] = 0;
        if (name == "weight") role[c] = 20;
        for (int m = 0; m < kMeasures; ++m) {
          if (name == kColumns[m]) role[c] = 1 + m;
          if (name == std::string("weight_") + kColumns[m] ||
              name == std::string("weight_") + kNames[m])
            role[c] = 11 + m;
        }
        if (role[c] == -1) t.ignored_columns.push_back(name);
      }
      if (!where.count("sigma3_kPa"))
        throw TargetError(origin + ":" + std::to_string(line_no) +
                          ": the header has no column 'sigma3_kPa' (the confining pressure, kPa); "
                          "columns: sigma3_kPa, young_modulus_MPa, poisson_ratio, "
                          "peak_friction_angle_deg, dilatancy_angle_deg (any subset), weight_*");
      for (size_t c = 0; c < f.size(); ++c)
        if (role[c] >= 1 && role[c] <= 4) t.present[role[c] - 1] = true;
      for (size_t c = 0; c < f.size(); ++c)
        if (role[c] >= 11 && role[c] <= 14 && !t.present[role[c] - 11])
          throw TargetError(at(origin, line_no, int(c) + 1, f[c]) + "a weight for the measure '" +
                            kColumns[role[c] - 11] + "', which the file does not have");
      if (!(t.present[0] || t.present[1] || t.present[2] || t.present[3]))
        throw TargetError(origin + ":" + std::to_string(line_no) +
                          ": the header has none of the measure columns young_modulus_MPa, "
                          "poisson_ratio, peak_friction_angle_deg, dilatancy_angle_deg");
      continue;
    }
    if (const std::string m = csv::ragged(origin, line_no, f.size(), header_line, header.size());
        !m.empty())
      throw TargetError(m);
    TargetRow row;
    row.line = line_no;
    double row_weight = 1;
    for (size_t c = 0; c < f.size(); ++c) {
      if (role[c] < 0) continue;
      const std::string& cell = f[c];
      const std::string where = at(origin, line_no, int(c) + 1, header[c]);
      if (cell.empty()) {
        if (role[c] == 0) throw TargetError(where + "empty: every row needs its sigma3_kPa");
        continue;  // no target / default weight
      }
      double v = 0;
      if (!csv::number(cell, v)) throw TargetError(where + "expected a number, got '" + cell + "'");
      const int r = role[c];
      if (r == 0) {
        if (!(v > 0)) throw TargetError(where + "sigma3 must be > 0 kPa, got " + cell);
        row.sigma3 = v * 1e3;
        // Finite in SI units too (kPa -> Pa must not overflow to infinity).
        if (!std::isfinite(row.sigma3))
          throw TargetError(where + "sigma3 = " + cell + " kPa is too large");
        if (seen.count(row.sigma3))
          throw TargetError(where + "sigma3 = " + cell + " kPa appears twice (first on line " +
                            std::to_string(seen[row.sigma3]) + ")");
        seen[row.sigma3] = line_no;
      } else if (r >= 1 && r <= 4) {
        const Measure m = static_cast<Measure>(r - 1);
        if (m == Measure::E && !(v > 0))
          throw TargetError(where + "the Young modulus must be > 0 MPa, got " + cell);
        if (m == Measure::Nu && !(v > -1 && v < 0.5))
          throw TargetError(where + "the Poisson ratio must be in (-1, 0.5), got " + cell);
        if (m == Measure::Phi && !(v > 0 && v < 90))
          throw TargetError(where + "the peak friction angle must be in (0, 90) deg, got " + cell);
        if (m == Measure::Psi && !(v > -90 && v < 90))
          throw TargetError(where + "the dilatancy angle must be in (-90, 90) deg, got " + cell);
        row.value[r - 1] = m == Measure::E ? v * 1e6 : v;
        if (!std::isfinite(row.value[r - 1]))
          throw TargetError(where + "the Young modulus " + cell + " MPa is too large");
      } else if (r >= 11 && r <= 14) {
        if (!(v >= 0)) throw TargetError(where + "a weight must be >= 0, got " + cell);
        row.weight[r - 11] = v;
      } else if (r == 20) {
        if (!(v >= 0)) throw TargetError(where + "a weight must be >= 0, got " + cell);
        row_weight = v;
      }
    }
    for (double& w : row.weight) {
      w *= row_weight;
      if (!std::isfinite(w))
        throw TargetError(origin + ":" + std::to_string(line_no) +
                          ": the row's weight times a measure's weight is too large");
    }
    t.rows.push_back(row);
  }
  if (header.empty()) throw TargetError(origin + ": no header line (the file is empty)");
  if (t.rows.empty())
    throw TargetError(origin + ":" + std::to_string(header_line) +
                      ": no data rows after the header");
  return t;
}

TargetTable load_target_table(const std::string& path) {
  std::string text;
  if (!csv::read_file(path, text)) throw TargetError(path + ": cannot read the target file");
  return parse_target_table(text, path);
}

}  // namespace triax::studies
