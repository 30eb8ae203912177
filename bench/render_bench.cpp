// triax-render-bench: ms/frame of the off-screen (OSMesa) renderer for the shared
// 10,648-sphere packing at 1280x720, spheres only and with force chains.
//   triax-render-bench [--packing FILE] [--frames N] [--width W --height H] [--png DIR]
// LP_NUM_THREADS defaults to 2 (the reference figure was measured with 2 threads).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/snapshot.hpp"
#include "render/backend_osmesa.hpp"
#include "render/frame_recorder.hpp"
#include "render/scene.hpp"

#ifndef TRIAX_ASSETS_DIR
#define TRIAX_ASSETS_DIR "assets"
#endif

namespace {

using triax::Snapshot;
using triax::SnapshotContact;
using triax::Vec3;

// The packing format of ../shared/data: '#' comments, one "box xmin xmax ymin ymax zmin
// zmax" line, then "x y z r" per sphere.
bool read_packing(const std::string& path, Snapshot& s) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  bool have_box = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    if (line.rfind("box", 0) == 0) {
      std::string word;
      double b[6];
      ls >> word >> b[0] >> b[1] >> b[2] >> b[3] >> b[4] >> b[5];
      for (int k = 0; k < 6; ++k) {
        s.walls[k].axis = k / 2;
        s.walls[k].side = k % 2;
        s.walls[k].position = b[k];
      }
      have_box = true;
      continue;
    }
    double x, y, z, r;
    if (ls >> x >> y >> z >> r) {
      s.positions.emplace_back(x, y, z);
      s.radii.push_back(r);
    }
  }
  s.orientations.assign(s.positions.size(), triax::Quat::Identity());
  s.velocities.assign(s.positions.size(), Vec3::Zero());
  s.angular_velocities.assign(s.positions.size(), Vec3::Zero());
  return have_box && !s.positions.empty();
}

// Fake contacts where the gap is below 1 % of the radius sum (cell grid search), with an
// exponential-like force distribution: enough to exercise the chain drawing.
void fake_contacts(Snapshot& s) {
  const double rmax = *std::max_element(s.radii.begin(), s.radii.end());
  const double cell = 2.02 * rmax;
  const auto key = [&](const Vec3& p) {
    const long ix = std::lround(std::floor(p.x() / cell)),
               iy = std::lround(std::floor(p.y() / cell)),
               iz = std::lround(std::floor(p.z() / cell));
    return (ix * 73856093L) ^ (iy * 19349663L) ^ (iz * 83492791L);
  };
  std::unordered_map<long, std::vector<uint32_t>> grid;
  for (uint32_t i = 0; i < s.positions.size(); ++i) grid[key(s.positions[i])].push_back(i);
  uint64_t rng = 12345;
  const auto uniform = [&]() {
    rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return ((rng >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  };
  for (uint32_t i = 0; i < s.positions.size(); ++i) {
    const Vec3& p = s.positions[i];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const Vec3 q = p + Vec3(dx, dy, dz) * cell;
          const auto it = grid.find(key(q));
          if (it == grid.end()) continue;
          for (uint32_t j : it->second) {
            if (j <= i) continue;
            const double sum = s.radii[i] + s.radii[j];
            const double gap = (s.positions[j] - p).norm() - sum;
            if (gap >= 0.01 * sum) continue;
            SnapshotContact c;
            c.a = i;
            c.b = j;
            c.normal = (s.positions[j] - p).normalized();
            c.fn = -1000.0 * std::log(uniform());  // mean 1 kN
            c.rolling_ratio = uniform();
            c.sliding = uniform() < 0.1;
            s.contacts.push_back(c);
          }
        }
  }
  // The hash may list a pair twice when cells collide; keep the first.
  std::sort(s.contacts.begin(), s.contacts.end(),
            [](const SnapshotContact& x, const SnapshotContact& y) {
              return x.a != y.a ? x.a < y.a : x.b < y.b;
            });
  s.contacts.erase(std::unique(s.contacts.begin(), s.contacts.end(),
                               [](const SnapshotContact& x, const SnapshotContact& y) {
                                 return x.a == y.a && x.b == y.b;
                               }),
                   s.contacts.end());
}

}  // namespace

int main(int argc, char** argv) {
  std::string packing = std::string(TRIAX_ASSETS_DIR) + "/packings/packing_10648.txt";
  std::string png_dir;
  int frames = 20, width = 1280, height = 720;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "triax-render-bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--packing")
      packing = next();
    else if (a == "--frames")
      frames = std::max(1, std::atoi(next().c_str()));
    else if (a == "--width")
      width = std::atoi(next().c_str());
    else if (a == "--height")
      height = std::atoi(next().c_str());
    else if (a == "--png")
      png_dir = next();
    else {
      std::fprintf(stderr,
                   "usage: triax-render-bench [--packing FILE] [--frames N] [--width W] "
                   "[--height H] [--png DIR]\n");
      return 2;
    }
  }
  if (width <= 0 || height <= 0) {
    std::fprintf(stderr, "triax-render-bench: bad size\n");
    return 2;
  }
  setenv("LP_NUM_THREADS", "2", 0);  // keep the caller's value if set

  Snapshot s;
  if (!read_packing(packing, s)) {
    std::fprintf(stderr, "triax-render-bench: cannot read the packing %s\n", packing.c_str());
    return 2;
  }
  fake_contacts(s);
  s.step = 17000;
  s.test.stage = "isotropic";
  s.test.sigma3 = 100e3;
  s.test.sigma1 = 100e3;
  std::printf("packing: %zu spheres, %zu fake contacts, %dx%d, LP_NUM_THREADS=%s\n",
              s.positions.size(), s.contacts.size(), width, height, std::getenv("LP_NUM_THREADS"));

  using namespace triax::render;
  try {
    OsMesaBackend backend(width, height);
    OrbitCamera cam;
    Vec3f lo, hi;
    snapshot_box(s, lo, hi);
    cam.azimuth_deg = 35;
    cam.elevation_deg = 18;
    cam.fit(lo, hi, static_cast<float>(width) / height);
    struct Case {
      const char* name;
      View view;
    };
    for (const Case& c :
         {Case{"spheres (chains off)", View::Spheres}, Case{"both (chains on)", View::Both},
          Case{"forces (chains only)", View::Forces}}) {
      SceneOptions so;
      so.view = c.view;
      const auto tb = std::chrono::steady_clock::now();
      Scene scene = build_scene(s, &s, so);
      const double build_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tb).count();
      backend.draw(scene, cam);  // warm-up: shader compile, buffer allocation
      backend.read_pixels();
      const auto t0 = std::chrono::steady_clock::now();
      for (int f = 0; f < frames; ++f) {
        backend.draw(scene, cam);
        backend.read_pixels();  // waits for the frame to finish
      }
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
          frames;
      std::printf(
          "%-22s %7.1f ms/frame (draw + read back, %zu spheres, %zu chains; scene build "
          "%.1f ms)\n",
          c.name, ms, scene.spheres.size(), scene.segments.size(), build_ms);
      if (!png_dir.empty()) {
        const std::string path = png_dir + "/bench_" + std::string(to_string(c.view)) + ".png";
        write_png(path, backend.read_pixels());
        std::printf("  wrote %s\n", path.c_str());
      }
    }
  } catch (const RenderError& e) {
    std::fprintf(stderr, "triax-render-bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
