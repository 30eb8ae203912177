// `triax bench`: engine throughput on a packing in the shear stage (walls moving, lateral
// servo, full MTL law), as particle-steps per second, with the time split per phase.
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/commands.hpp"
#include "engine/error.hpp"
#include "engine/packing_io.hpp"
#include "engine/state_hash.hpp"
#include "engine/triaxial_test.hpp"
#include "engine/world.hpp"

namespace triax {

namespace {
struct BenchOptions {
  std::string packing;
  int64_t steps = 2000;
  int64_t warmup = 200;
  int threads = 0;
  std::string stage = "shear";
  double dt = 1e-4;
  std::string tile = "1";  // N or NX,NY,NZ
  std::string isa = "auto";
};

// Peak resident memory of this process (kB), from /proc.
long peak_rss_kb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  long value = -1;
  while (in >> key) {
    if (key == "VmHWM:") {
      in >> value;
      break;
    }
    std::getline(in, key);
  }
  return value;
}

// Gap between two mirrored faces that gives the force their wall contacts had: a sphere
// overlapping a wall by d (a contact of two like spheres, Kn ~ r) faces its own image
// across the interface with an overlap of 2 d - gap. Solves, by bisection,
//   sum r max(2 d - gap, 0) = sum r d   over the spheres touching that wall.
double mirror_gap(const std::vector<std::pair<double, double>>& overlaps) {  // (d, r)
  double target = 0, hi = 0;
  for (const auto& [d, r] : overlaps) {
    target += r * d;
    hi = std::max(hi, 2 * d);
  }
  double lo = 0;
  for (int it = 0; it < 100; ++it) {
    const double g = 0.5 * (lo + hi);
    double f = 0;
    for (const auto& [d, r] : overlaps) f += r * std::max(2 * d - g, 0.0);
    (f > target ? lo : hi) = g;
  }
  return 0.5 * (lo + hi);
}

// "N" or "NX,NY,NZ" (each 1..20), or nullopt.
std::optional<std::array<int, 3>> parse_tiles(const std::string& s) {
  std::array<int, 3> t{};
  int n = 0;
  size_t at = 0;
  while (n < 3) {
    size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(s.substr(at), &used);
    } catch (const std::exception&) {
      return std::nullopt;
    }
    if (used == 0 || v < 1 || v > 20) return std::nullopt;
    t[n++] = v;
    at += used;
    if (at == s.size()) break;
    if (n == 3 || s[at] != ',') return std::nullopt;  // more after the third, or no comma
    ++at;
  }
  if (n == 1) return std::array<int, 3>{t[0], t[0], t[0]};
  if (n == 3) return t;
  return std::nullopt;
}

// The packing repeated tile[a] times along each axis a, every other tile mirrored: each
// interface then joins a face of the box with its own mirror image, so the spheres that
// pressed on a wall press about as hard on their images and the copies start close to
// equilibrium (translated copies meet at free surfaces, which relax for thousands of
// steps and rebuild the neighbour list several times as often).
Packing tiled(const Packing& p, const std::array<int, 3>& tile) {
  if (tile[0] * tile[1] * tile[2] == 1) return p;
  // gap[a][side]: between two min (side 0) or two max (side 1) faces along axis a.
  double gap[3][2];
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      std::vector<std::pair<double, double>> overlaps;
      for (size_t s = 0; s < p.centers.size(); ++s) {
        const double dist =
            side == 0 ? p.centers[s][a] - p.box_lo[a] : p.box_hi[a] - p.centers[s][a];
        if (p.radii[s] > dist) overlaps.push_back({p.radii[s] - dist, p.radii[s]});
      }
      gap[a][side] = mirror_gap(overlaps);
    }
  const Vec3 size = p.box_hi - p.box_lo;
  // offset[i][a]: where tile i starts along axis a, relative to box_lo.
  const int most = std::max({tile[0], tile[1], tile[2]});
  std::vector<std::array<double, 3>> offset(most);
  for (int a = 0; a < 3; ++a) {
    offset[0][a] = 0;
    // Tile i (even: as is, odd: mirrored) meets tile i + 1 at its max face if i is even.
    for (int i = 0; i + 1 < tile[a]; ++i)
      offset[i + 1][a] = offset[i][a] + size[a] + gap[a][i % 2 == 0 ? 1 : 0];
  }
  Packing t;
  t.box_lo = p.box_lo;
  for (int a = 0; a < 3; ++a) t.box_hi[a] = p.box_lo[a] + offset[tile[a] - 1][a] + size[a];
  for (int i = 0; i < tile[0]; ++i)
    for (int j = 0; j < tile[1]; ++j)
      for (int k = 0; k < tile[2]; ++k) {
        const int at[3] = {i, j, k};
        for (size_t s = 0; s < p.centers.size(); ++s) {
          Vec3 x;
          for (int a = 0; a < 3; ++a) {
            const double u =
                at[a] % 2 == 0 ? p.centers[s][a] - p.box_lo[a] : p.box_hi[a] - p.centers[s][a];
            x[a] = p.box_lo[a] + offset[at[a]][a] + u;
          }
          t.centers.push_back(x);
          t.radii.push_back(p.radii[s]);
        }
      }
  return t;
}
}  // namespace

void add_bench_command(CLI::App& app) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Measure engine throughput on a packing at sigma3 = 100 kPa with Table 2 parameters. "
      "--stage shear: top/bottom walls moving at the strain rate of I = 1e-3, lateral walls "
      "servo-controlled, full MTL law. The last line is particle_steps_per_s=...");
  cmd->add_option("--packing", opt->packing, "Packing file (shared/data format)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--steps", opt->steps, "Timed steps")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--warmup", opt->warmup, "Untimed steps first")->capture_default_str();
  cmd->add_option("-j,--threads", opt->threads, "Threads (0: all cores)")->check(CLI::Range(0, 64));
  cmd->add_option("--stage", opt->stage, "shear (walls moving, servo) or static (walls fixed)")
      ->check(CLI::IsMember({"shear", "static"}))
      ->capture_default_str();
  cmd->add_option("--dt", opt->dt, "Time step (s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--tile", opt->tile,
                  "Repeat the packing N times along each axis, or NX,NY,NZ times (scaling "
                  "runs: 5 gives 1,331,000 spheres, 5,5,4 gives 1,064,800), each 1..20")
      ->check(
          [](const std::string& s) {
            return parse_tiles(s) ? std::string()
                                  : "expected N or NX,NY,NZ with each in 1..20, got '" + s + "'";
          },
          "N or NX,NY,NZ")
      ->capture_default_str();
  cmd->add_option("--isa", opt->isa,
                  "Instruction set of the step kernels (force and integration passes): auto (the "
                  "widest this CPU runs), "
                  "baseline (SSE2), v3 (AVX2), v4 (AVX-512). Results are the same bits")
      ->check(CLI::IsMember({"auto", "baseline", "v3", "v4"}))
      ->capture_default_str();
  cmd->callback([opt]() {
    Isa isa = best_isa();
    if (opt->isa != "auto") {
      isa = *parse_isa(opt->isa);
      if (!isa_supported(isa)) {
        std::fprintf(stderr, "triax: --isa %s: this CPU or build does not run it (best: %s)\n",
                     opt->isa.c_str(), isa_name(best_isa()));
        throw CLI::RuntimeError(2);
      }
    }
    const std::array<int, 3> tiles = *parse_tiles(opt->tile);  // checked by the option
    Packing pk;
    try {
      pk = tiled(read_packing(opt->packing), tiles);
    } catch (const PackingError& e) {
      std::fprintf(stderr, "triax: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
    TriaxConfig cfg;
    cfg.test.threads = opt->threads;
    cfg.test.dt = opt->dt;
    cfg.test.snapshot_interval = 0;
    const std::string tmp = "/tmp/triax_bench_packing_" + std::to_string(getpid()) + ".txt";
    write_packing(tmp, pk, "bench");
    Packing().centers.swap(pk.centers);  // not held while the sample runs (peak_rss_mb)
    Packing().radii.swap(pk.radii);
    cfg.sample.packing_file = tmp;
    std::unique_ptr<TriaxialTest> test;
    try {
      test = std::make_unique<TriaxialTest>(cfg);
    } catch (const std::exception& e) {
      std::remove(tmp.c_str());
      std::fprintf(stderr, "triax: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
    std::remove(tmp.c_str());
    World& w = test->world();
    w.set_isa(isa);
    if (opt->stage == "shear") {
      test->skip_to_shear();
      // Same wall speed as the single packing (the strain rate of a sample NY tiles high would
      // move its walls NY times faster and rebuild the neighbour list that much more).
      test->set_strain_rate(test->strain_rate() / tiles[1]);  // y: axial
    }
    auto run = [&](int64_t n) {
      if (opt->stage == "shear") {
        test->advance(n);
      } else {
        w.steps(n);
      }
    };
    try {
      run(opt->warmup);
      w.reset_timings();
      const auto t0 = std::chrono::steady_clock::now();
      run(opt->steps);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const StepTimings& t = w.timings();
      const SnapshotObservables o = w.observables();
      const MemoryUse mem = w.memory_use();
      const double n = static_cast<double>(w.particle_count());
      const double per = 1e3 / opt->steps;
      std::printf(
          "particles=%zu contacts=%lld candidate_pairs=%zu threads=%d dt=%g stage=%s isa=%s "
          "deferred=%zu ring_span=%u\n",
          w.particle_count(), static_cast<long long>(o.contacts), w.contacts().size(), w.threads(),
          w.dt(), opt->stage.c_str(), isa_name(w.isa()), w.contacts().deferred.size(),
          w.contacts().ring_span);
      std::printf(
          "ms_per_step=%.4f detection_ms=%.4f forces_ms=%.4f integration_ms=%.4f "
          "walls_ms=%.4f driver_ms=%.4f rebuilds=%lld\n",
          s * per, t.detection * per, t.forces * per, t.integration * per, t.walls * per,
          s * per - (t.detection + t.forces + t.integration + t.walls) * per,
          static_cast<long long>(t.rebuilds));
      // Mean time of one rebuild, per phase.
      const double per_rebuild = t.rebuilds ? 1e3 / t.rebuilds : 0.0;
      const StepTimings::Rebuild& tr = t.rebuild;
      std::printf(
          "rebuild_ms=%.2f order_ms=%.2f history_ms=%.2f permute_ms=%.2f pairs_ms=%.2f "
          "adjacency_ms=%.2f wall_candidates_ms=%.2f\n",
          t.detection * per_rebuild, tr.order * per_rebuild, tr.history * per_rebuild,
          tr.permute * per_rebuild, tr.pairs * per_rebuild, tr.adjacency * per_rebuild,
          tr.walls * per_rebuild);
      std::printf("sigma_lateral_kpa=%.2f,%.2f sigma_axial_kpa=%.2f state_hash=%016llx\n",
                  0.5e-3 * (w.walls().stress(0) + w.walls().stress(1)),
                  0.5e-3 * (w.walls().stress(4) + w.walls().stress(5)),
                  0.5e-3 * (w.walls().stress(2) + w.walls().stress(3)),
                  static_cast<unsigned long long>(state_hash(w)));
      std::printf(
          "memory_bytes=%zu bytes_per_particle=%.1f bytes_per_contact=%.1f "
          "peak_rss_mb=%.1f\n",
          mem.total(), (mem.particles + mem.walls + mem.grid) / n,
          o.contacts ? mem.contacts / static_cast<double>(o.contacts) : 0.0,
          peak_rss_kb() / 1024.0);
      std::printf("particle_steps_per_s=%.0f\n", n * opt->steps / s);
    } catch (const SimulationError& e) {
      std::fprintf(stderr, "triax: %s\n", e.what());
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace triax
