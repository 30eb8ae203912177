#include "app/studies/calibration/target_curves.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "app/studies/calibration/csv_fields.hpp"

namespace triax::studies {

namespace {
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kColumns[kCurveQuantities] = {"deviator_kPa", "volumetric_strain"};
constexpr const char* kNames[kCurveQuantities] = {"q", "epsv"};

double dem_value(const CurvePoint& p, CurveQuantity c) {
  return c == CurveQuantity::Deviator ? p.q : p.epsv;
}
}  // namespace

const char* curve_quantity_name(CurveQuantity c) {
  return kNames[static_cast<int>(c)];
}
const char* curve_quantity_column(CurveQuantity c) {
  return kColumns[static_cast<int>(c)];
}

int TargetCurve::count(CurveQuantity c, double up_to) const {
  const std::vector<double>& v = value[static_cast<int>(c)];
  int n = 0;
  for (size_t i = 0; i < v.size(); ++i) n += std::isfinite(v[i]) && eps1[i] <= up_to ? 1 : 0;
  return n;
}

double TargetCurve::scale(CurveQuantity c) const {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, big = 0;
  for (double v : value[static_cast<int>(c)]) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    big = std::max(big, std::abs(v));
  }
  if (c == CurveQuantity::Deviator) return big;
  return hi > lo ? hi - lo : 0;
}

const TargetCurve* TargetCurves::at(double sigma3) const {
  for (const TargetCurve& c : curves)
    if (c.sigma3 == sigma3) return &c;
  return nullptr;
}

TargetCurves parse_target_curves(const std::string& text, const std::string& origin) {
  TargetCurves t;
  t.origin = origin;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0, header_line = 0;
  std::vector<std::string> header;
  int c_sigma3 = -1, c_eps1 = -1, c_q[kCurveQuantities] = {-1, -1};
  std::map<double, size_t> index;  // sigma3 (Pa) -> curve
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = csv::trim(raw);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f = csv::split(line);
    if (header.empty()) {
      header = f;
      header_line = line_no;
      for (size_t c = 0; c < f.size(); ++c) {
        const std::string& name = f[c];
        int* slot = name == "sigma3_kPa"     ? &c_sigma3
                    : name == "axial_strain" ? &c_eps1
                    : name == kColumns[0]    ? &c_q[0]
                    : name == kColumns[1]    ? &c_q[1]
                                             : nullptr;
        if (!slot) continue;
        if (*slot >= 0)
          throw TargetError(csv::at(origin, line_no, int(c) + 1, name) +
                            "column named twice (also column " + std::to_string(*slot + 1) + ")");
        *slot = int(c);
      }
      const std::string cols =
          " (columns: sigma3_kPa, axial_strain, deviator_kPa and/or volumetric_strain)";
      if (c_sigma3 < 0)
        throw TargetError(origin + ":" + std::to_string(line_no) +
                          ": the header has no column 'sigma3_kPa'" + cols);
      if (c_eps1 < 0)
        throw TargetError(origin + ":" + std::to_string(line_no) +
                          ": the header has no column 'axial_strain' (eps1, a fraction)" + cols);
      if (c_q[0] < 0 && c_q[1] < 0)
        throw TargetError(origin + ":" + std::to_string(line_no) +
                          ": the header has neither 'deviator_kPa' nor 'volumetric_strain'" + cols);
      continue;
    }
    if (const std::string m = csv::ragged(origin, line_no, f.size(), header_line, header.size());
        !m.empty())
      throw TargetError(m);
    auto cell = [&](int c, bool required, double& v) {
      const std::string where = csv::at(origin, line_no, c + 1, header[c]);
      if (f[c].empty()) {
        if (required) throw TargetError(where + "empty: every row needs it");
        v = kNan;
        return where;
      }
      if (!csv::number(f[c], v)) throw TargetError(where + "expected a number, got '" + f[c] + "'");
      return where;
    };
    double s3 = 0, e1 = 0;
    const std::string ws = cell(c_sigma3, true, s3);
    if (!(s3 > 0)) throw TargetError(ws + "sigma3 must be > 0 kPa, got " + f[c_sigma3]);
    s3 *= 1e3;
    if (!std::isfinite(s3)) throw TargetError(ws + "sigma3 = " + f[c_sigma3] + " kPa is too large");
    const std::string we = cell(c_eps1, true, e1);
    if (!(e1 >= 0 && e1 < 1))
      throw TargetError(we + "the axial strain must be in [0, 1) (a fraction, not %), got " +
                        f[c_eps1]);
    auto [it, fresh] = index.try_emplace(s3, t.curves.size());
    if (fresh) {
      TargetCurve nc;
      nc.sigma3 = s3;
      nc.first_line = line_no;
      t.curves.push_back(nc);
    }
    TargetCurve& tc = t.curves[it->second];
    if (!tc.eps1.empty() && !(e1 > tc.eps1.back()))
      throw TargetError(we + "the axial strain must rise within sigma3 = " + f[c_sigma3] +
                        " kPa: " + f[c_eps1] + " after " + std::to_string(tc.eps1.back()));
    double v[kCurveQuantities] = {kNan, kNan};
    for (int q = 0; q < kCurveQuantities; ++q) {
      if (c_q[q] < 0) continue;
      const std::string where = cell(c_q[q], false, v[q]);
      // Finite in SI units too, and a strain as a fraction.
      if (q == 0 && std::isfinite(v[q]) && !std::isfinite(v[q] * 1e3))
        throw TargetError(where + "the deviator " + f[c_q[q]] + " kPa is too large");
      if (q == 1 && !(std::abs(v[q]) < 1) && std::isfinite(v[q]))
        throw TargetError(where +
                          "the volumetric strain must be in (-1, 1) (a fraction, not %), got " +
                          f[c_q[q]]);
    }
    if (!std::isfinite(v[0]) && !std::isfinite(v[1]))
      throw TargetError(origin + ":" + std::to_string(line_no) +
                        ": a point with neither a deviator nor a volumetric strain");
    tc.eps1.push_back(e1);
    tc.value[0].push_back(std::isfinite(v[0]) ? v[0] * 1e3 : kNan);
    tc.value[1].push_back(v[1]);
  }
  if (header.empty()) throw TargetError(origin + ": no header line (the file is empty)");
  if (t.curves.empty())
    throw TargetError(origin + ":" + std::to_string(header_line) +
                      ": no data rows after the header");
  for (const TargetCurve& tc : t.curves)
    for (int q = 0; q < kCurveQuantities; ++q) {
      const CurveQuantity cq = static_cast<CurveQuantity>(q);
      const int n = tc.count(cq);
      if (n == 0) continue;
      const std::string where = origin + ":" + std::to_string(tc.first_line) + ": column " +
                                std::to_string(c_q[q] + 1) + " (" + kColumns[q] + "): ";
      char s3[32];
      std::snprintf(s3, sizeof s3, "%g", tc.sigma3 / 1e3);
      if (n < 2)
        throw TargetError(where + "the curve at sigma3 = " + s3 +
                          " kPa has one point: a curve needs at least two");
      if (!(tc.scale(cq) > 0))
        throw TargetError(where + "the curve at sigma3 = " + s3 + " kPa is " +
                          (q == 0 ? "zero everywhere" : "flat") +
                          ": there is no scale to measure the error against");
    }
  return t;
}

TargetCurves load_target_curves(const std::string& path) {
  std::string text;
  if (!csv::read_file(path, text)) throw TargetError(path + ": cannot read the target curves file");
  return parse_target_curves(text, path);
}

double curve_misfit(const TargetCurve& target, CurveQuantity c, const std::vector<CurvePoint>& dem,
                    int* points) {
  if (points) *points = 0;
  const std::vector<double>& val = target.value[static_cast<int>(c)];
  const double scale = target.scale(c);
  if (dem.size() < 2 || !(scale > 0)) return kNan;
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < target.eps1.size(); ++i) {
    const double x = target.eps1[i];
    if (!std::isfinite(val[i]) || x > dem.back().eps1) continue;
    // The first DEM point at or past x (eps1 rises through a strain-controlled shear).
    const auto hi = std::lower_bound(dem.begin(), dem.end(), x,
                                     [](const CurvePoint& p, double e) { return p.eps1 < e; });
    double y;
    if (hi == dem.begin()) {
      y = dem_value(*hi, c);
    } else {
      const CurvePoint& b = *hi;
      const CurvePoint& a = *(hi - 1);
      const double t = b.eps1 > a.eps1 ? (x - a.eps1) / (b.eps1 - a.eps1) : 1.0;
      y = (1 - t) * dem_value(a, c) + t * dem_value(b, c);
    }
    const double d = (y - val[i]) / scale;
    sum += d * d;
    ++n;
  }
  if (points) *points = n;
  return n >= 2 ? std::sqrt(sum / n) : kNan;
}

void write_target_curve(const std::string& path, const TargetCurve& c) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "# target curve at sigma3 = " << c.sigma3 / 1e3 << " kPa (from --target-curves)\n"
      << "eps1,q_kpa,epsv\n";
  out.precision(17);
  for (size_t i = 0; i < c.eps1.size(); ++i) {
    out << c.eps1[i] << ",";
    if (std::isfinite(c.value[0][i])) out << c.value[0][i] / 1e3;
    out << ",";
    if (std::isfinite(c.value[1][i])) out << c.value[1][i];
    out << "\n";
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

void add_curve_pressures(TargetTable& table, const TargetCurves& curves) {
  for (const TargetCurve& c : curves.curves) {
    bool found = false;
    for (const TargetRow& r : table.rows) found = found || r.sigma3 == c.sigma3;
    if (found) continue;
    TargetRow row;
    row.sigma3 = c.sigma3;
    row.line = c.first_line;
    table.rows.push_back(row);
  }
}

}  // namespace triax::studies
