#include "app/studies/job_record.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/formats/config_file.hpp"
#include "app/formats/summary_fields.hpp"

namespace triax::studies {

namespace {
using json = nlohmann::ordered_json;

json num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}
double get_num(const json& j, const char* k) {
  const auto it = j.find(k);
  return (it == j.end() || !it->is_number()) ? MacroParameters::nan : it->get<double>();
}
}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  // Unique per host and process: array tasks on several nodes may write the same file.
  char host[64] = "host";
  ::gethostname(host, sizeof host - 1);
  const std::string tmp = path + ".tmp." + host + "." + std::to_string(::getpid());
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(tmp + ": cannot write: " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() &&
                  std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error(tmp + ": write failed: " + std::strerror(errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": rename failed: " + std::strerror(errno));
  }
}

std::string job_record_json(const FarmResult& r, const TriaxConfig& cfg) {
  json j;
  j["status"] = job_status_name(r.status);
  j["error"] = r.error;
  j["wall_seconds"] = num(r.wall_seconds);
  j["prepare_seconds"] = num(r.prepare_seconds);
  j["worker"] = r.worker;
  // The summary's own fields (summary.json's), its wall time and status named as the test's
  // beside the row's own.
  const nlohmann::ordered_json summary = summary_fields(r.summary);
  for (const auto& [key, value] : summary.items())
    j[key == "wall_seconds" ? "test_wall_seconds" : key == "status" ? "test_status" : key] = value;
  j["resumed_from_step"] = r.resumed_from_step;  // -1: run from the start
  j["checkpoints"] = r.checkpoints;
  j["config_toml"] = to_toml(cfg);
  return j.dump(2) + "\n";
}

void write_job_record(const std::string& dir, const FarmResult& r, const TriaxConfig& cfg) {
  write_file_atomically((std::filesystem::path(dir) / "row.json").string(),
                        job_record_json(r, cfg));
}

std::optional<JobRecord> read_job_record(const std::string& dir) {
  std::ifstream in(std::filesystem::path(dir) / "row.json");
  if (!in) return std::nullopt;
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception&) {
    return std::nullopt;
  }
  JobRecord rec;
  FarmResult& r = rec.result;
  const std::string st = j.value("status", "");
  r.status = st == "done"      ? JobStatus::Done
             : st == "failed"  ? JobStatus::Failed
             : st == "stopped" ? JobStatus::Stopped
                               : JobStatus::Pending;
  r.error = j.value("error", "");
  r.wall_seconds = get_num(j, "wall_seconds");
  r.prepare_seconds = get_num(j, "prepare_seconds");
  r.worker = j.value("worker", 0);
  TestSummary& s = r.summary;
  MacroParameters& m = s.macro;
  s.sigma3 = get_num(j, "sigma3_kpa") * 1e3;
  m.young_modulus = get_num(j, "young_modulus_mpa") * 1e6;
  m.secant_modulus_1pct = get_num(j, "secant_modulus_1pct_mpa") * 1e6;
  m.poisson_ratio = get_num(j, "poisson_ratio");
  m.peak_friction_deg = get_num(j, "peak_friction_angle_deg");
  m.dilatancy_deg = get_num(j, "dilatancy_angle_deg");
  m.peak_deviator = get_num(j, "peak_deviator_kpa") * 1e3;
  m.axial_strain_at_peak = get_num(j, "axial_strain_at_peak");
  m.characteristic_strain = get_num(j, "characteristic_axial_strain");
  m.characteristic_epsv = get_num(j, "characteristic_volumetric_strain");
  s.initial_porosity = get_num(j, "initial_porosity");
  s.particles = j.value("particles", int64_t{0});
  s.steps = j.value("steps", int64_t{0});
  s.wall_seconds = get_num(j, "test_wall_seconds");
  s.status = j.value("test_status", "");
  r.resumed_from_step = j.value("resumed_from_step", int64_t{-1});
  r.checkpoints = j.value("checkpoints", 0);
  rec.config_toml = j.value("config_toml", "");
  return rec;
}

}  // namespace triax::studies
