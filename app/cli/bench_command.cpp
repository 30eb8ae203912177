// `triax bench`: engine throughput on a packing in the shear stage (walls moving, lateral
// servo, full MTL law), as particle-steps per second, with the time split per phase.
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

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
  int tile = 1;
  std::string write_tiled;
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

// The packing repeated tile^3 times (box and spheres shifted by whole box sizes).
Packing tiled(const Packing& p, int tile) {
  if (tile <= 1) return p;
  Packing t;
  // Spheres press into the walls of the original box: copies are spaced by twice the
  // deepest penetration so that they meet without overlap (each copy stays in
  // equilibrium; the interfaces become free surfaces).
  double pen = 0;
  for (size_t s = 0; s < p.centers.size(); ++s)
    for (int a = 0; a < 3; ++a)
      pen = std::max({pen, p.radii[s] - (p.centers[s][a] - p.box_lo[a]),
                      p.radii[s] - (p.box_hi[a] - p.centers[s][a])});
  const Vec3 size = (p.box_hi - p.box_lo).array() + 2 * pen;
  t.box_lo = p.box_lo;
  t.box_hi = p.box_lo + tile * size - Vec3::Constant(2 * pen);
  for (int i = 0; i < tile; ++i)
    for (int j = 0; j < tile; ++j)
      for (int k = 0; k < tile; ++k)
        for (size_t s = 0; s < p.centers.size(); ++s) {
          t.centers.push_back(p.centers[s] + Vec3(i * size.x(), j * size.y(), k * size.z()));
          t.radii.push_back(p.radii[s]);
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
  cmd->add_option("--tile", opt->tile, "Repeat the packing tile^3 times (scaling runs)")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  cmd->callback([opt]() {
    Packing pk;
    try {
      pk = tiled(read_packing(opt->packing), opt->tile);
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
    if (opt->stage == "shear") {
      test->skip_to_shear();
      // Same wall speed as the single packing (the strain rate of a tile^3 sample would
      // move its walls tile times faster and rebuild the neighbour list that much more).
      test->set_strain_rate(test->strain_rate() / opt->tile);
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
      std::printf("particles=%zu contacts=%lld candidate_pairs=%zu threads=%d dt=%g stage=%s\n",
                  w.particle_count(), static_cast<long long>(o.contacts), w.contacts().size(),
                  w.threads(), w.dt(), opt->stage.c_str());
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
