#include "app/plots/figure_data.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/formats/results_file.hpp"

namespace fs = std::filesystem;

namespace triax::plots {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A CSV line split on commas, with "quoted, cells" kept whole.
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      out.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  out.push_back(cell);
  for (auto& s : out) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
  }
  return out;
}

std::string pressure_label(double sigma3_pa, bool greek) {
  char b[64];
  std::snprintf(b, sizeof b, "%s = %g kPa", greek ? "σ3" : "sigma3", sigma3_pa / 1e3);
  return b;
}

}  // namespace

int Table::column(const std::string& name) const {
  const std::string n = lower(name);
  for (size_t i = 0; i < header.size(); ++i)
    if (lower(header[i]) == n) return static_cast<int>(i);
  return -1;
}

int Table::column_of(std::initializer_list<const char*> names) const {
  for (const char* n : names)
    if (const int c = column(n); c >= 0) return c;
  return -1;
}

std::vector<double> Table::numbers(int col) const {
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) {
    double x = MacroParameters::nan;
    if (col >= 0 && static_cast<size_t>(col) < r.size() && !r[col].empty()) {
      char* end = nullptr;
      const double d = std::strtod(r[col].c_str(), &end);
      if (end && *end == '\0') x = d;
    }
    v.push_back(x);
  }
  return v;
}

const char* path_kind_name(PathKind k) {
  switch (k) {
    case PathKind::Run:
      return "run";
    case PathKind::Series:
      return "series";
    case PathKind::Sweep:
      return "sweep";
    case PathKind::Calibration:
      return "calibration";
  }
  return "run";
}

std::optional<PathKind> detect_path_kind(const std::string& path) {
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_regular_file(p, ec)) {
    if (p.extension() == ".h5") return PathKind::Run;
    if (p.filename() == "sweep.csv") return PathKind::Sweep;
    if (p.filename() == "calibration.csv") return PathKind::Calibration;
    return std::nullopt;
  }
  if (!fs::is_directory(p, ec)) return std::nullopt;
  if (fs::exists(p / "results.h5")) return PathKind::Run;
  if (fs::exists(p / "sweep.csv")) return PathKind::Sweep;
  if (fs::exists(p / "calibration.csv")) return PathKind::Calibration;
  if (fs::exists(p / "envelope.json")) return PathKind::Series;
  for (const auto& e : fs::directory_iterator(p, ec))
    if (e.is_directory() && e.path().filename().string().rfind("sigma3_", 0) == 0 &&
        fs::exists(e.path() / "results.h5"))
      return PathKind::Series;
  return std::nullopt;
}

RunData read_run(const std::string& path) {
  fs::path file(path);
  if (fs::is_directory(file)) file /= "results.h5";
  RunData r;
  r.path = file.string();
  try {
    ResultsReader rd(r.path);
    r.curve = rd.curve();
    const auto summary = rd.summary();
    if (summary) {
      r.sigma3 = summary->sigma3;
      r.macro = summary->macro;
    } else {
      r.sigma3 = rd.config().test.sigma3;
      r.macro = extract_macro(r.curve, modulus_window(rd.config().test));
    }
    r.fabric_final = rd.fabric("final");
    r.fabric_isotropic = rd.fabric("isotropic");
  } catch (const std::exception& e) {
    throw FigureDataError(std::string("cannot read ") + r.path + ": " + e.what());
  }
  r.label = pressure_label(r.sigma3, true);
  return r;
}

SeriesData as_series(RunData run) {
  SeriesData s;
  s.envelope_phi_deg = run.macro.peak_friction_deg;  // one circle: its own tangent
  s.runs.push_back(std::move(run));
  return s;
}

SeriesData read_series(const std::string& dir) {
  SeriesData s;
  std::error_code ec;
  std::vector<fs::path> subdirs;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory() && e.path().filename().string().rfind("sigma3_", 0) == 0 &&
        fs::exists(e.path() / "results.h5"))
      subdirs.push_back(e.path());
  if (ec) throw FigureDataError("cannot list " + dir + ": " + ec.message());
  if (subdirs.empty())
    throw FigureDataError(dir +
                          ": no sigma3_<P>kPa/results.h5 (is it a `triax series` directory?)");
  for (const auto& d : subdirs) s.runs.push_back(read_run(d.string()));
  std::sort(s.runs.begin(), s.runs.end(),
            [](const RunData& a, const RunData& b) { return a.sigma3 < b.sigma3; });
  const fs::path env = fs::path(dir) / "envelope.json";
  if (fs::exists(env)) {
    try {
      std::ifstream in(env);
      const auto j = nlohmann::json::parse(in);
      if (j.contains("friction_angle_deg") && j["friction_angle_deg"].is_number())
        s.envelope_phi_deg = j["friction_angle_deg"].get<double>();
    } catch (const std::exception& e) {
      throw FigureDataError(env.string() + ": " + e.what());
    }
  }
  if (!std::isfinite(s.envelope_phi_deg)) {
    std::vector<MohrCircle> circles;
    for (const auto& r : s.runs)
      if (std::isfinite(r.macro.peak_friction_deg)) {
        const double sn = std::sin(r.macro.peak_friction_deg * M_PI / 180);
        circles.push_back({r.sigma3 * (1 + sn) / (1 - sn), r.sigma3});
      }
    if (!circles.empty()) s.envelope_phi_deg = fit_envelope(circles).friction_angle_deg;
  }
  return s;
}

Table read_table(const std::string& csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw FigureDataError("cannot open " + csv_path);
  Table t;
  t.path = csv_path;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (t.header.empty())
      t.header = split_csv(line);
    else
      t.rows.push_back(split_csv(line));
  }
  if (t.header.empty()) throw FigureDataError(csv_path + ": no header line");
  return t;
}

namespace {

// A curve.csv (write_curve_csv's columns, stresses in kPa) back into SI curve points.
std::vector<CurvePoint> read_curve_csv(const std::string& path) {
  const Table t = read_table(path);
  auto col = [&](const char* name) {
    const int c = t.column(name);
    if (c < 0) throw FigureDataError(path + ": no column '" + name + "'");
    return t.numbers(c);
  };
  const auto e1 = col("eps1"), ev = col("epsv"), s1 = col("sigma1_kpa"), s3 = col("sigma3_kpa"),
             q = col("q_kpa");
  std::vector<CurvePoint> out;
  for (size_t i = 0; i < e1.size(); ++i) {
    if (!(std::isfinite(e1[i]) && std::isfinite(ev[i]) && std::isfinite(q[i]))) continue;
    CurvePoint p;
    p.eps1 = e1[i];
    p.epsv = ev[i];
    p.sigma1 = s1[i] * 1e3;
    p.sigma3 = s3[i] * 1e3;
    p.q = q[i] * 1e3;
    p.p = (p.sigma1 + 2 * p.sigma3) / 3;
    out.push_back(p);
  }
  return out;
}

}  // namespace

bool CalibrationData::target_is_labenne() const {
  return target.empty() || fs::path(target).filename() == "labenne_sand_experiment.csv";
}

CalibrationData read_calibration(const std::string& dir) {
  CalibrationData d;
  d.dir = dir;
  const fs::path root(dir);
  d.evaluations = read_table((root / "calibration.csv").string());
  if (fs::exists(root / "candidates.csv"))
    d.candidates = read_table((root / "candidates.csv").string());
  if (fs::exists(root / "figures" / "sensitivity.csv"))
    d.sensitivity = read_table((root / "figures" / "sensitivity.csv").string());
  if (fs::exists(root / "report.json")) {
    try {
      std::ifstream in(root / "report.json");
      const nlohmann::json rep = nlohmann::json::parse(in);
      d.target = rep.value("target", std::string());
    } catch (const std::exception&) {
      // an unreadable report: the default references are drawn
    }
    if (!d.target_is_labenne() && fs::exists(d.target)) {
      try {
        d.target_rows = load_reference_csv(d.target, "target");
      } catch (const std::exception&) {
        // a subset of the columns: not drawable as a reference table
      }
    }
  }
  const fs::path v = root / "verification";
  std::error_code ec;
  if (fs::is_directory(v, ec)) {
    for (const auto& e : fs::directory_iterator(v, ec)) {
      const std::string name = e.path().filename().string();
      if (!e.is_directory() || name.rfind("sigma3_", 0) != 0 || !fs::exists(e.path() / "curve.csv"))
        continue;
      RunData r;
      r.path = (e.path() / "curve.csv").string();
      r.curve = read_curve_csv(r.path);
      if (r.curve.empty()) continue;
      r.sigma3 = std::atof(name.substr(7).c_str()) * 1e3;  // sigma3_<P>kPa
      char label[64];
      std::snprintf(label, sizeof label, "verified %.0f kPa", r.sigma3 / 1e3);
      r.label = label;
      r.macro = extract_macro(r.curve);
      if (fs::exists(e.path() / "target_curve.csv")) {  // --target-curves
        const Table tc = read_table((e.path() / "target_curve.csv").string());
        const int ce = tc.column("eps1"), cq = tc.column("q_kpa"), cv = tc.column("epsv");
        if (ce >= 0 && cq >= 0 && cv >= 0) {
          r.measured.eps1 = tc.numbers(ce);
          r.measured.q = tc.numbers(cq);
          for (double& q : r.measured.q) q *= 1e3;
          r.measured.epsv = tc.numbers(cv);
        }
      }
      d.verification.runs.push_back(std::move(r));
    }
    std::sort(d.verification.runs.begin(), d.verification.runs.end(),
              [](const RunData& a, const RunData& b) { return a.sigma3 < b.sigma3; });
  }
  return d;
}

References load_references(const std::string& assets_dir) {
  std::vector<fs::path> roots;
  if (!assets_dir.empty()) roots.emplace_back(assets_dir);
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
    fs::path p = fs::path(exe).parent_path();
    for (int up = 0; up < 4 && !p.empty(); ++up, p = p.parent_path()) roots.push_back(p / "assets");
  }
  roots.push_back(fs::current_path() / "assets");
#ifdef TRIAX_PLOTS_SOURCE_ASSETS
  roots.emplace_back(TRIAX_PLOTS_SOURCE_ASSETS);
#endif
  References r;
  r.lab.name = "Labenne lab";
  r.paper.name = "paper DEM (Table 3)";
  for (const auto& root : roots) {
    const fs::path lab = root / "reference/labenne_sand_experiment.csv";
    const fs::path paper = root / "reference/paper_dem_results.csv";
    if (fs::exists(lab) && fs::exists(paper)) {
      r.lab = load_reference_csv(lab.string(), "Labenne lab");
      r.paper = load_reference_csv(paper.string(), "paper DEM (Table 3)");
      break;
    }
  }
  return r;
}

}  // namespace triax::plots
