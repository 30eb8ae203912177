#include "app/studies/calibration/journal.hpp"

#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/formats/config_file.hpp"
#include "engine/state_hash.hpp"

namespace triax::studies {

namespace {
using json = nlohmann::json;

// JSON has no NaN: measures a test did not reach are written as null.
json num(double v) {
  return v == v ? json(v) : json(nullptr);
}
double from(const json& j, const char* k) {
  if (!j.contains(k) || j[k].is_null()) return MacroParameters::nan;
  return j[k].get<double>();
}

json to_json(const JournalEntry& e) {
  const MacroParameters& m = e.result.summary.macro;
  const TestSummary& s = e.result.summary;
  json j{{"key", e.key},
         {"level", e.level},
         {"sigma3_pa", e.sigma3},
         {"ok", e.result.ok},
         {"error", e.result.error},
         {"young_modulus_pa", num(m.young_modulus)},
         {"secant_modulus_1pct_pa", num(m.secant_modulus_1pct)},
         {"poisson_ratio", num(m.poisson_ratio)},
         {"peak_friction_deg", num(m.peak_friction_deg)},
         {"dilatancy_deg", num(m.dilatancy_deg)},
         {"peak_deviator_pa", num(m.peak_deviator)},
         {"axial_strain_at_peak", num(m.axial_strain_at_peak)},
         {"characteristic_strain", num(m.characteristic_strain)},
         {"characteristic_epsv", num(m.characteristic_epsv)},
         {"initial_porosity", num(s.initial_porosity)},
         {"particles", s.particles},
         {"steps", s.steps},
         {"status", s.status},
         {"wall_seconds", e.result.wall_seconds},
         {"elapsed_s", e.elapsed}};
  if (!e.result.curve.empty()) {
    json c = json::array();
    for (const CurvePoint& p : e.result.curve) c.push_back({p.eps1, num(p.q), num(p.epsv)});
    j["curve"] = std::move(c);
  }
  return j;
}

JournalEntry from_json(const json& j) {
  JournalEntry e;
  e.key = j.at("key").get<std::string>();
  e.level = j.at("level").get<std::string>();
  e.sigma3 = j.at("sigma3_pa").get<double>();
  e.result.ok = j.at("ok").get<bool>();
  e.result.error = j.at("error").get<std::string>();
  MacroParameters& m = e.result.summary.macro;
  m.young_modulus = from(j, "young_modulus_pa");
  m.secant_modulus_1pct = from(j, "secant_modulus_1pct_pa");
  m.poisson_ratio = from(j, "poisson_ratio");
  m.peak_friction_deg = from(j, "peak_friction_deg");
  m.dilatancy_deg = from(j, "dilatancy_deg");
  m.peak_deviator = from(j, "peak_deviator_pa");
  m.axial_strain_at_peak = from(j, "axial_strain_at_peak");
  m.characteristic_strain = from(j, "characteristic_strain");
  m.characteristic_epsv = from(j, "characteristic_epsv");
  TestSummary& s = e.result.summary;
  s.sigma3 = e.sigma3;
  s.initial_porosity = from(j, "initial_porosity");
  s.particles = j.at("particles").get<int64_t>();
  s.steps = j.at("steps").get<int64_t>();
  s.status = j.at("status").get<std::string>();
  e.result.wall_seconds = j.at("wall_seconds").get<double>();
  s.wall_seconds = e.result.wall_seconds;
  e.elapsed = j.at("elapsed_s").get<double>();
  if (j.contains("curve"))
    for (const json& p : j.at("curve")) {
      CurvePoint cp;
      cp.eps1 = p.at(0).get<double>();
      cp.q = p.at(1).is_null() ? MacroParameters::nan : p.at(1).get<double>();
      cp.epsv = p.at(2).is_null() ? MacroParameters::nan : p.at(2).get<double>();
      e.result.curve.push_back(cp);
    }
  return e;
}
}  // namespace

std::string job_key(const std::string& level, const TriaxConfig& cfg,
                    const std::filesystem::path& home) {
  namespace fs = std::filesystem;
  TriaxConfig c = cfg;
  c.test.threads = 0;
  if (!home.empty() && !c.sample.packing_file.empty()) {
    const fs::path rel = fs::absolute(c.sample.packing_file)
                             .lexically_normal()
                             .lexically_relative(fs::absolute(home).lexically_normal());
    if (!rel.empty() && *rel.begin() != "..")
      c.sample.packing_file = "$CALIBRATION/" + rel.generic_string();
  }
  const std::string text = level + "\n" + to_toml(c);
  Fnv1a h;
  h.bytes(text.data(), text.size());
  return hex_digest(h.digest());
}

Journal::Journal(const std::string& path, const std::string& header)
    : home_(std::filesystem::absolute(path).parent_path().lexically_normal()) {
  bool torn_tail = false;
  {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      json j = json::parse(line, nullptr, false);
      if (j.is_discarded() || !j.is_object()) continue;  // a torn line from a kill
      if (first && j.contains("calibration_journal")) {
        resumed_ = true;
        header_matches_ = j.value("arguments", std::string()) == header;
        first = false;
        continue;
      }
      first = false;
      try {
        JournalEntry e = from_json(j);
        e.previous = true;
        last_elapsed_ = std::max(last_elapsed_, e.elapsed);
        entries_[e.key] = std::move(e);
      } catch (const std::exception&) {
        // an incomplete entry: ignored, the test runs again
      }
    }
  }
  {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (in && in.tellg() > 0) {
      in.seekg(-1, std::ios::end);
      torn_tail = in.get() != '\n';
    }
  }
  f_ = std::fopen(path.c_str(), "a");
  if (!f_) throw std::runtime_error("cannot open the journal '" + path + "' for appending");
  if (torn_tail) std::fputs("\n", f_);  // the torn line stays alone on its line
  if (!resumed_) {
    const std::string h = json{{"calibration_journal", 1}, {"arguments", header}}.dump() + "\n";
    std::fputs(h.c_str(), f_);
    std::fflush(f_);
    fsync(fileno(f_));
  }
}

Journal::~Journal() {
  if (f_) std::fclose(f_);
}

const JournalEntry* Journal::find(const std::string& key) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? nullptr : &it->second;
}

std::string Journal::key(const std::string& level, const TriaxConfig& cfg) const {
  return job_key(level, cfg, home_);
}

const JournalEntry* Journal::find(const std::string& key, const std::string& level,
                                  const TriaxConfig& cfg) const {
  if (const JournalEntry* e = find(key)) return e;
  return find(job_key(level, cfg, {}));
}

void Journal::append(const JournalEntry& e) {
  std::lock_guard<std::mutex> lock(m_);
  const std::string line = to_json(e).dump() + "\n";
  std::fputs(line.c_str(), f_);
  std::fflush(f_);
  fsync(fileno(f_));
  entries_[e.key] = e;  // with the curve where the caller kept one (target curves)
  entries_[e.key].previous = false;
}

}  // namespace triax::studies
