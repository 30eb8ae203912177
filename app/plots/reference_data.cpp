#include "app/plots/reference_data.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace triax::plots {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    cell.erase(0, cell.find_first_not_of(" \t\r"));
    cell.erase(cell.find_last_not_of(" \t\r") + 1);
    out.push_back(cell);
  }
  return out;
}
}  // namespace

ReferenceSet parse_reference_csv(const std::string& text, const std::string& name,
                                 const std::string& origin) {
  ReferenceSet set;
  set.name = name;
  std::stringstream in(text);
  std::string line;
  std::vector<std::string> header;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos)
      continue;
    auto cells = split(line);
    if (header.empty()) {
      header = cells;
      for (const char* need : {"sigma3_kPa", "young_modulus_MPa", "poisson_ratio",
                               "peak_friction_angle_deg", "dilatancy_angle_deg"})
        if (std::find(header.begin(), header.end(), need) == header.end())
          throw std::runtime_error(origin + ": header lacks column " + need);
      continue;
    }
    if (cells.size() != header.size())
      throw std::runtime_error(origin + ":" + std::to_string(line_no) + ": expected " +
                               std::to_string(header.size()) + " values");
    std::map<std::string, double> v;
    for (size_t i = 0; i < cells.size(); ++i) {
      try {
        v[header[i]] = std::stod(cells[i]);
      } catch (const std::exception&) {
        throw std::runtime_error(origin + ":" + std::to_string(line_no) + ": '" + cells[i] +
                                 "' is not a number");
      }
    }
    set.rows.push_back({v["sigma3_kPa"], v["young_modulus_MPa"], v["poisson_ratio"],
                        v["peak_friction_angle_deg"], v["dilatancy_angle_deg"]});
  }
  std::sort(set.rows.begin(), set.rows.end(),
            [](const auto& a, const auto& b) { return a.sigma3_kpa < b.sigma3_kpa; });
  return set;
}

ReferenceSet load_reference_csv(const std::string& path, const std::string& name) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_reference_csv(ss.str(), name, path);
}

std::optional<ReferenceRow> ReferenceSet::at(double s3, bool* exact) const {
  if (exact) *exact = false;
  if (rows.empty()) return std::nullopt;
  for (const auto& r : rows)
    if (std::abs(r.sigma3_kpa - s3) <= 0.01 * std::max(std::abs(s3), 1.0)) {
      if (exact) *exact = true;
      return r;
    }
  if (s3 <= rows.front().sigma3_kpa) return rows.front();
  if (s3 >= rows.back().sigma3_kpa) return rows.back();
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto &a = rows[i - 1], &b = rows[i];
    if (s3 <= b.sigma3_kpa) {
      const double t = (s3 - a.sigma3_kpa) / (b.sigma3_kpa - a.sigma3_kpa);
      auto lerp = [t](double x, double y) { return x + t * (y - x); };
      return ReferenceRow{s3, lerp(a.young_mpa, b.young_mpa), lerp(a.poisson, b.poisson),
                          lerp(a.phi_deg, b.phi_deg), lerp(a.psi_deg, b.psi_deg)};
    }
  }
  return rows.back();
}

double peak_deviator_from_phi(double phi_deg, double sigma3) {
  const double s = std::sin(phi_deg * std::numbers::pi / 180.0);
  return 2.0 * s / (1.0 - s) * sigma3;
}

double dilatant_slope_from_psi(double psi_deg) {
  const double s = std::sin(psi_deg * std::numbers::pi / 180.0);
  return -2.0 * s / (1.0 - s);
}

}  // namespace triax::plots
