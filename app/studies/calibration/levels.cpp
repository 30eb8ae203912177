#include "app/studies/calibration/levels.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "app/studies/calibration/parameter_space.hpp"
#include "engine/error.hpp"
#include "engine/packing_io.hpp"
#include "engine/particles.hpp"
#include "engine/triaxial_test.hpp"
#include "engine/world.hpp"

namespace triax::studies::calibration {

namespace fs = std::filesystem;

namespace {
std::string fmtg(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}
}  // namespace

Levels::Levels(const TriaxConfig& base, LevelSettings settings, fs::path dir, bool reuse, Log log)
    : base_(base), set_(std::move(settings)), dir_(std::move(dir)), reuse_(reuse), log_(log) {}

int Levels::threads() const {
  return set_.threads_per_test > 0 ? set_.threads_per_test : base_.test.threads;
}

int Levels::growth_threads() const {
  return set_.growth_threads > 0 ? set_.growth_threads : threads();
}

// Generates a level's sample once (the base config's generation: frictionless growth, so
// only the stiffness scale and density enter, and those only through round-off) and writes
// it as a packing; every candidate of the level starts from it.
std::string Levels::prepare_sample(const std::string& name, const TriaxConfig& cfg) {
  const fs::path path = dir_ / "samples" / (name + ".txt");
  if (reuse_ && fs::exists(path)) {
    log_("%s sample: reusing %s", name.c_str(), path.c_str());
    return path.string();
  }
  fs::create_directories(path.parent_path());
  ++growths_;
  log_("%s sample: generating %lld spheres (seed %llu)", name.c_str(),
       static_cast<long long>(cfg.sample.count), static_cast<unsigned long long>(cfg.sample.seed));
  // The tests wait for this sample: it grows on the cores they would use (the same bits at
  // any thread count).
  TriaxConfig grow = cfg;
  grow.test.threads = growth_threads();
  TriaxialTest prep(grow);
  prep.run_generation();
  const World& w = prep.world();
  const Particles& p = w.particles();
  Packing pk;
  for (int a = 0; a < 3; ++a) {
    pk.box_lo[a] = w.walls()[2 * a].position;
    pk.box_hi[a] = w.walls()[2 * a + 1].position;
  }
  pk.centers.resize(p.size());
  pk.radii.resize(p.size());
  for (size_t s = 0; s < p.size(); ++s) {
    pk.centers[p.id[s]] = p.x[s];
    pk.radii[p.id[s]] = p.r[s];
  }
  const std::string tmp = path.string() + ".tmp";
  write_packing(tmp, pk,
                "triax calibrate: the " + name + " level's sample (" + std::to_string(p.size()) +
                    " spheres, porosity " + fmtg(w.porosity(), 4) + "), common to every candidate" +
                    (set_.sample_keys.empty() ? "" : " with these sample keys"));
  fs::rename(tmp, path);
  return path.string();
}

void Levels::prepare() {
  TriaxConfig cfg = base_;
  cfg.test.threads = threads();
  const bool has_packing = !base_.sample.packing_file.empty();
  int64_t n_screen = set_.screen_count;
  if (n_screen < 0) n_screen = base_.sample.count / 5 >= 1000 ? base_.sample.count / 5 : 0;
  screening_ = !has_packing && n_screen > 0 && n_screen < base_.sample.count;
  screen_count_ = screening_ ? n_screen : 0;
  full_ = {"full", false, true, "", "full", cfg.sample};
  full_elastic_ = {"full_elastic", true, true, "", "full", cfg.sample};
  full_.packing = full_elastic_.packing =
      has_packing ? base_.sample.packing_file : prepare_sample("full", cfg);
  if (screening_) {
    TriaxConfig s = cfg;
    s.sample.count = n_screen;
    // Same porosity, radii and slenderness: the box scales with the cube root of the count.
    s.sample.size *= std::cbrt(static_cast<double>(n_screen) / base_.sample.count);
    try {
      screen_ = {"screen", false, false, prepare_sample("screen", s), "screen", s.sample};
      screen_elastic_ = {"screen_elastic", true, false, screen_.packing, "screen", s.sample};
    } catch (const SimulationError& e) {
      log_("no screening: the %lld-sphere screen sample could not be made (%s)",
           static_cast<long long>(n_screen), e.what());
      screening_ = false;
      screen_count_ = 0;
    }
  }
  if (!screening_) {
    screen_ = full_;
    screen_elastic_ = full_elastic_;
  }
  if (!set_.sample_keys.empty())
    log_(
        "%s free: every candidate grows its own sample (the level's seed, count and box, the "
        "base material), once per distinct value, kept in samples/",
        set_.sample_keys[0].c_str());
  if (!set_.need_strength) {
    screen_ = screen_elastic_;
    full_ = full_elastic_;
  }
}

std::string Levels::candidate_sample(const Level& L, const TriaxConfig& applied) {
  TriaxConfig g = base_;
  g.test.threads = threads();
  // The candidate's sample keys with the level's count and box (count and seed are never
  // free: ParameterSpace refuses them).
  g.sample = applied.sample;
  g.sample.count = L.sample.count;
  g.sample.size = L.sample.size;
  g.sample.packing_file.clear();
  // At the base config's values it is the level's own sample (the same generation).
  const std::vector<double> v = config_numbers(applied, set_.sample_keys);
  if (v == config_numbers(base_, set_.sample_keys)) return L.packing;
  std::string name = L.sample_name;
  for (size_t k = 0; k < v.size(); ++k)
    name.append("_").append(set_.sample_keys[k], std::strlen("sample.")).append(fmtg(v[k], 10));
  auto it = samples_.find(name);
  if (it != samples_.end()) return it->second;
  // A growth that failed once fails again (the same seed, count, box and material): it is
  // not tried a second time, in this session or a resumed one.
  const fs::path marker = dir_ / "samples" / (name + ".failed");
  if (!failed_.count(name) && reuse_ && fs::exists(marker)) {
    std::ifstream in(marker);
    std::stringstream why;
    why << in.rdbuf();
    failed_[name] = why.str();
    log_("%s sample: could not be grown in an earlier session (%s): not tried again", name.c_str(),
         marker.c_str());
  }
  if (auto f = failed_.find(name); f != failed_.end()) throw SimulationError(f->second, 0, -1);
  try {
    const std::string path = prepare_sample(name, g);
    samples_[name] = path;
    grown_[L.sample_name].push_back(v);
    return path;
  } catch (const SimulationError& e) {
    failed_[name] = e.what();
    log_(
        "%s sample: cannot be grown (%s); tried once, not again: candidates with these values "
        "go to the %s level",
        name.c_str(), e.what(), above(L).name.c_str());
    std::ofstream(marker) << e.what();
    throw;
  }
}

std::string Levels::sample_path(const Level& L, const TriaxConfig& applied) {
  return set_.sample_keys.empty() ? L.packing : candidate_sample(L, applied);
}

std::vector<std::vector<double>> Levels::grown(const Level& L) const {
  std::vector<std::vector<double>> out;
  if (set_.sample_keys.empty()) return out;
  // The level's own sample, at the base config's values, when it was made.
  if (!L.packing.empty()) out.push_back(config_numbers(base_, set_.sample_keys));
  if (auto it = grown_.find(L.sample_name); it != grown_.end())
    out.insert(out.end(), it->second.begin(), it->second.end());
  return out;
}

bool Levels::reaches(const Level& L, const TriaxConfig& applied) {
  try {
    sample_path(L, applied);
    return true;
  } catch (const SimulationError&) {
    return false;
  }
}

const Level& Levels::reachable(const Level& L, const TriaxConfig& applied) {
  return L.full || reaches(L, applied) ? L : above(L);
}

TriaxConfig Levels::config(const Level& L, const TriaxConfig& applied) {
  TriaxConfig c = applied;
  c.sample.packing_file = sample_path(L, c);
  if (L.elastic)
    c.test.axial_strain_max = std::max(set_.elastic_strain, c.test.small_strain);
  else if (set_.stop_past_peak)
    c.test.stop_past_peak = true;
  c.test.snapshot_interval = 0;
  c.test.threads = threads();
  return c;
}

}  // namespace triax::studies::calibration
