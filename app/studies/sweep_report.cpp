#include "app/studies/sweep_report.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/formats/config_file.hpp"
#include "app/formats/hdf5/easy.hpp"
#include "app/studies/job_record.hpp"
#include "engine/macro.hpp"

namespace triax::studies {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

std::string normalized(const std::string& toml) {
  try {
    TriaxConfig c = parse_config(toml, "record");
    c.test.threads = 0;
    return to_toml(c);
  } catch (const ConfigError&) {
    return toml;
  }
}

// The series group of a config: everything but sigma3 (and the thread count).
std::string group_key(const std::string& toml) {
  try {
    TriaxConfig c = parse_config(toml, "record");
    c.test.threads = 0;
    c.test.sigma3 = 0;
    return to_toml(c);
  } catch (const ConfigError&) {
    return toml;
  }
}

std::string num(double v, const char* fmt = "%.10g") {
  if (!std::isfinite(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c == '\n' ? ' ' : c;
  }
  return q + "\"";
}

}  // namespace

SweepManifest make_manifest(const SweepTable& table, const std::vector<SweepRow>& rows) {
  SweepManifest m;
  m.keys = table.keys;
  for (const SweepRow& r : rows)
    m.rows.push_back({r.index, table.values[static_cast<size_t>(r.index)], to_toml(r.config)});
  return m;
}

void write_manifest(const std::string& dir, const SweepManifest& m) {
  json j;
  j["keys"] = m.keys;
  j["rows"] = json::array();
  for (const auto& r : m.rows)
    j["rows"].push_back({{"index", r.index}, {"values", r.values}, {"config_toml", r.config_toml}});
  write_file_atomically((fs::path(dir) / "sweep.json").string(), j.dump(1) + "\n");
}

SweepManifest read_manifest(const std::string& dir) {
  const fs::path p = fs::path(dir) / "sweep.json";
  std::ifstream in(p);
  if (!in)
    throw std::runtime_error(p.string() + ": not found (is '" + dir +
                             "' the output directory of a sweep?)");
  SweepManifest m;
  try {
    const json j = json::parse(in);
    m.keys = j.at("keys").get<std::vector<std::string>>();
    for (const auto& r : j.at("rows"))
      m.rows.push_back({r.at("index").get<int>(), r.at("values").get<std::vector<std::string>>(),
                        r.at("config_toml").get<std::string>()});
  } catch (const json::exception& e) {
    throw std::runtime_error(p.string() + ": malformed: " + e.what());
  }
  return m;
}

bool same_config(const std::string& a, const std::string& b) {
  return normalized(a) == normalized(b);
}

SweepReport collect_report(const std::string& dir, const SweepManifest& m) {
  SweepReport rep;
  rep.keys = m.keys;
  std::map<std::string, int> groups;
  for (const auto& row : m.rows) {
    SweepLine l;
    l.index = row.index;
    l.values = row.values;
    const auto rec = read_job_record((fs::path(dir) / row_dir_name(row.index)).string());
    if (rec && same_config(rec->config_toml, row.config_toml)) {
      l.status = rec->result.status;
      l.error = rec->result.error;
      l.summary = rec->result.summary;
      l.wall_seconds = rec->result.wall_seconds;
    }
    if (l.status == JobStatus::Pending) {
      try {
        l.summary.sigma3 = parse_config(row.config_toml, "manifest").test.sigma3;
      } catch (const ConfigError&) {
      }
    }
    const auto [it, inserted] = groups.emplace(group_key(row.config_toml), row.index);
    l.group = it->second;
    rep.lines.push_back(std::move(l));
  }
  // The envelope of each group's done rows, when they span two pressures or more.
  std::map<int, std::vector<MohrCircle>> circles;
  std::map<int, std::vector<double>> pressures;
  for (const SweepLine& l : rep.lines) {
    const double phi = l.summary.macro.peak_friction_deg;
    if (l.status != JobStatus::Done || !std::isfinite(phi)) continue;
    const double s = std::sin(phi * M_PI / 180), s3 = l.summary.sigma3;
    circles[l.group].push_back({s3 * (1 + s) / (1 - s), s3});
    pressures[l.group].push_back(s3);
  }
  for (SweepLine& l : rep.lines) {
    auto& p = pressures[l.group];
    std::sort(p.begin(), p.end());
    if (std::unique(p.begin(), p.end()) - p.begin() >= 2)
      l.envelope_phi_deg = fit_envelope(circles[l.group]).friction_angle_deg;
  }
  return rep;
}

std::string report_csv(const SweepReport& r) {
  std::string s = "row";
  // Appended piece by piece (GCC 12 warns, falsely, on "," + std::string chains).
  auto add = [&s](const std::string& cell) {
    s += ',';
    s += cell;
  };
  for (const auto& k : r.keys) add(csv_cell(k));
  s += ",status,error,sigma3_kpa,young_modulus_mpa,poisson_ratio,peak_friction_angle_deg,"
       "dilatancy_angle_deg,peak_deviator_kpa,axial_strain_at_peak,wall_seconds,series_group,"
       "envelope_friction_angle_deg\n";
  for (const SweepLine& l : r.lines) {
    const MacroParameters& m = l.summary.macro;
    s += std::to_string(l.index);
    for (const auto& v : l.values) add(csv_cell(v));
    add(job_status_name(l.status));
    add(csv_cell(l.error));
    add(num(l.summary.sigma3 / 1e3));
    add(num(m.young_modulus / 1e6));
    add(num(m.poisson_ratio));
    add(num(m.peak_friction_deg));
    add(num(m.dilatancy_deg));
    add(num(m.peak_deviator / 1e3));
    add(num(m.axial_strain_at_peak));
    add(l.status == JobStatus::Pending ? std::string() : num(l.wall_seconds, "%.3f"));
    add(std::to_string(l.group));
    add(num(l.envelope_phi_deg));
    s += '\n';
  }
  return s;
}

namespace {
void write_h5(const std::string& path, const SweepReport& r) {
  h5::File f = h5::File::create(path);
  h5::Group rows = f.create_group("/rows");
  auto strings = [&](const std::string& name, auto&& get) {
    std::vector<std::string> v;
    for (const SweepLine& l : r.lines) v.push_back(get(l));
    h5::write_texts(rows, name, v, h5::Mode::Create);
  };
  auto numbers = [&](const std::string& name, auto&& get) {
    std::vector<double> v;
    for (const SweepLine& l : r.lines) v.push_back(get(l));
    h5::write(rows, name, std::span<const double>(v), h5::Mode::Create, h5::kContiguous);
  };
  numbers("row", [](const SweepLine& l) { return double(l.index); });
  for (size_t c = 0; c < r.keys.size(); ++c)
    strings(r.keys[c], [c](const SweepLine& l) { return l.values[c]; });
  strings("status", [](const SweepLine& l) { return std::string(job_status_name(l.status)); });
  strings("error", [](const SweepLine& l) { return l.error; });
  numbers("sigma3_kpa", [](const SweepLine& l) { return l.summary.sigma3 / 1e3; });
  numbers("young_modulus_mpa",
          [](const SweepLine& l) { return l.summary.macro.young_modulus / 1e6; });
  numbers("poisson_ratio", [](const SweepLine& l) { return l.summary.macro.poisson_ratio; });
  numbers("peak_friction_angle_deg",
          [](const SweepLine& l) { return l.summary.macro.peak_friction_deg; });
  numbers("dilatancy_angle_deg", [](const SweepLine& l) { return l.summary.macro.dilatancy_deg; });
  numbers("peak_deviator_kpa",
          [](const SweepLine& l) { return l.summary.macro.peak_deviator / 1e3; });
  numbers("axial_strain_at_peak",
          [](const SweepLine& l) { return l.summary.macro.axial_strain_at_peak; });
  numbers("wall_seconds", [](const SweepLine& l) { return l.wall_seconds; });
  numbers("series_group", [](const SweepLine& l) { return double(l.group); });
  numbers("envelope_friction_angle_deg", [](const SweepLine& l) { return l.envelope_phi_deg; });
  // One line per group with its envelope.
  std::vector<double> g, phi;
  for (const SweepLine& l : r.lines)
    if (l.group == l.index) {
      g.push_back(l.group);
      phi.push_back(l.envelope_phi_deg);
    }
  h5::Group env = f.create_group("/envelopes");
  h5::write(env, "series_group", std::span<const double>(g), h5::Mode::Create, h5::kContiguous);
  h5::write(env, "friction_angle_deg", std::span<const double>(phi), h5::Mode::Create,
            h5::kContiguous);
}
}  // namespace

void write_report(const std::string& dir, const SweepReport& r) {
  write_file_atomically((fs::path(dir) / "sweep.csv").string(), report_csv(r));
  const std::string h5 = (fs::path(dir) / "sweep.h5").string();
  const std::string tmp = h5 + ".tmp";
  try {
    write_h5(tmp, r);
  } catch (const triax::h5::Error& e) {
    throw std::runtime_error(h5 + ": " + e.what());
  }
  if (std::rename(tmp.c_str(), h5.c_str()) != 0) throw std::runtime_error(h5 + ": rename failed");
}

}  // namespace triax::studies
