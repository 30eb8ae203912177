#include "app/cli/render_command.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>

#include "app/cli/child_probe.hpp"
#include "app/formats/results_file.hpp"
#include "render/frame_recorder.hpp"

namespace triax {
namespace {

int fail(int code, const std::string& msg) {
  std::fprintf(stderr, "triax render: error: %s\n", msg.c_str());
  return code;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// Stages come in order, so the first snapshot of the shear stage is found by bisection
// (each look is a full snapshot read).
size_t first_shear_snapshot(const ResultsReader& r, size_t n) {
  const auto sheared = [&](size_t k) {
    const std::string st = r.snapshot(k).test.stage;
    return st == "shear" || st == "done";
  };
  if (!sheared(n - 1)) return 0;
  size_t lo = 0, hi = n - 1;  // answer in [lo, hi]
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (sheared(mid))
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo;
}

}  // namespace

int run_render_command(const RenderCommandOptions& o) {
  using namespace triax::render;
  const std::optional<View> view = parse_view(o.view);
  if (!view) return fail(2, "unknown --view '" + o.view + "' (spheres, forces, both)");
  const std::optional<ColorMode> color = parse_color_mode(o.color);
  if (!color) {
    return fail(2, "unknown --color '" + o.color + "' (" + join(color_mode_names()) + ")");
  }
  const std::optional<BackendKind> backend = parse_backend(o.backend);
  if (!backend || *backend == BackendKind::Glfw) {
    return fail(2, "unknown --backend '" + o.backend + "' (osmesa, null)");
  }
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192) {
    return fail(2, "--width and --height must be in 16..8192");
  }
  if (o.fps < 1 || o.fps > 240) return fail(2, "--fps must be in 1..240");
  if (o.every < 1) return fail(2, "--every must be at least 1");
  if (o.out_dir.empty() && o.movie.empty()) return fail(2, "give --out DIR and/or --movie FILE");
  if (o.no_png && o.movie.empty()) return fail(2, "--no-png needs --movie");
  if (!o.second.empty() && !o.side_by_side) return fail(2, "two results files need --side-by-side");
  if (o.side_by_side && o.second.empty()) return fail(2, "--side-by-side needs A.h5 and B.h5");
  if (o.cut && (*o.cut < -1 || *o.cut > 1)) return fail(2, "--cut must be in -1..1");
  const Theme* theme = find_theme(o.theme);
  if (!theme) return fail(2, "unknown --theme '" + o.theme + "' (" + theme_names() + ")");
  if (o.with_plots || o.side_by_side) return run_render_panels(o);

  // Every read this command will make, first in a child process: a file that crashes the
  // HDF5 library there is refused (exit 2) instead of ending this one.
  const std::string unreadable = run_in_child([&] {
    ResultsReader probe(o.results);
    probe.verify();
    for (size_t k = 0; k < probe.snapshot_count(); ++k) (void)probe.snapshot(k);
  });
  if (!unreadable.empty()) return fail(2, "cannot read " + o.results + ": " + unreadable);
  std::unique_ptr<ResultsReader> reader;
  size_t n = 0;
  try {
    reader = std::make_unique<ResultsReader>(o.results);
    reader->verify();  // a damaged file is refused whole, never drawn in part
    n = reader->snapshot_count();
  } catch (const std::exception& e) {
    return fail(2, "cannot read " + o.results + ": " + e.what());
  }
  if (n == 0) {
    return fail(
        2, o.results + " holds no snapshots (the run stored none: check its snapshot interval)");
  }
  std::vector<size_t> picks;
  for (size_t k = 0; k < n; k += static_cast<size_t>(o.every)) picks.push_back(k);
  if (picks.back() != n - 1) picks.push_back(n - 1);  // always end on the final state

  RecorderOptions ro;
  ro.view = *view;
  ro.color = *color;
  ro.width = o.width;
  ro.height = o.height;
  ro.fps = o.fps;
  ro.out_dir = o.no_png ? std::string() : o.out_dir;
  ro.movie_path = o.movie;
  ro.backend = *backend;
  ro.scene.theme = theme;
  if (o.chains) {
    apply_chains_look(ro.scene, *theme);
    ro.view = View::Both;
  }
  if (o.cut) ro.cut = static_cast<float>(*o.cut);
  ro.orbit_deg_per_frame =
      static_cast<float>(picks.size() > 1 ? o.orbit_deg / (picks.size() - 1) : 0.0);
  try {
    // Displacement and rotation count from the start of shear; the colour range is fixed
    // from the final state so the movie's colours mean the same throughout.
    if (*color == ColorMode::Displacement || *color == ColorMode::Rotation) {
      const Snapshot ref = reader->snapshot(first_shear_snapshot(*reader, n));
      const std::vector<double> last = sphere_scalars(reader->snapshot(n - 1), &ref, *color);
      const double top = last.empty() ? 0 : *std::max_element(last.begin(), last.end());
      if (top > 0) ro.scene.color_max = top;
      ro.reference = ref;
    }
  } catch (const std::exception& e) {
    return fail(2, "cannot read the snapshots of " + o.results + ": " + e.what());
  }

  std::unique_ptr<FrameRecorder> rec;
  try {
    rec = std::make_unique<FrameRecorder>(ro);
  } catch (const RenderError& e) {
    return fail(2, e.what());
  }
  const bool tty = ::isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  std::fprintf(stderr, "triax render: %zu of %zu snapshots, %dx%d, view %s, colour %s%s%s\n",
               picks.size(), n, o.width, o.height, o.view.c_str(), o.color.c_str(),
               o.movie.empty() ? "" : ", movie ", o.movie.c_str());
  try {
    for (size_t i = 0; i < picks.size(); ++i) {
      const Snapshot s = reader->snapshot(picks[i]);
      rec->add(s);
      if (tty || i + 1 == picks.size() || i % 10 == 0) {
        std::fprintf(stderr, "%sframe %zu/%zu  snapshot %zu  step %lld  %s  %.0f ms/frame%s",
                     tty ? "\r" : "", i + 1, picks.size(), picks[i], static_cast<long long>(s.step),
                     s.test.stage.c_str(), rec->last_frame_ms(), tty ? "   " : "\n");
      }
    }
    if (tty) std::fprintf(stderr, "\n");
    rec->finish();
  } catch (const ResultsError& e) {
    // verify() walks what the link tables list; libhdf5 1.10.8 can still fail a later read
    // of a damaged file (its metadata cache re-reads a block): the input is bad, exit 2.
    if (tty) std::fprintf(stderr, "\n");
    return fail(2, "cannot read " + o.results + ": " + e.what());
  } catch (const std::exception& e) {
    if (tty) std::fprintf(stderr, "\n");
    return fail(1, e.what());
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "triax render: wrote %zu frames in %.1f s%s%s%s%s\n", rec->frames(), secs,
               ro.out_dir.empty() ? "" : " to ", ro.out_dir.c_str(), o.movie.empty() ? "" : " and ",
               o.movie.c_str());
  return 0;
}

void add_render_command(CLI::App& app) {
  auto opts = std::make_shared<RenderCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "render",
      "Render the snapshots of a results file to PNG frames and/or an H.264 movie "
      "(off-screen, no display needed)");
  auto inputs = std::make_shared<std::vector<std::string>>();
  sub->add_option("results", *inputs,
                  "results.h5 written by `triax run` (two with --side-by-side: A.h5 B.h5)")
      ->required()
      ->expected(1, 2);
  sub->add_option("--out", opts->out_dir, "directory for frame_00000.png ...");
  sub->add_option("--view", opts->view, "spheres | forces | both")->capture_default_str();
  sub->add_option("--color", opts->color, "radius | displacement | rotation | rolling")
      ->capture_default_str();
  sub->add_option("--width", opts->width, "frame width (pixels)")->capture_default_str();
  sub->add_option("--height", opts->height, "frame height (pixels)")->capture_default_str();
  sub->add_option("--fps", opts->fps, "movie frame rate")->capture_default_str();
  sub->add_option("--movie", opts->movie, "also encode DIR/movie.mp4 with ffmpeg (H.264)");
  sub->add_option("--every", opts->every, "use every N-th snapshot (the last one always)")
      ->capture_default_str();
  sub->add_option("--orbit", opts->orbit_deg, "turn the camera by DEG degrees across the frames")
      ->capture_default_str();
  sub->add_flag("--no-png", opts->no_png, "with --movie: write no PNG frames");
  sub->add_option("--backend", opts->backend, "osmesa (default) | null (no GL, for tests)")
      ->capture_default_str();
  sub->add_flag("--with-plots", opts->with_plots,
                "lay the q-eps1 and epsv-eps1 panels beside the 3-D view, with a marker at "
                "each frame's state (the studio's plot code, off-screen)");
  sub->add_flag("--side-by-side", opts->side_by_side,
                "two runs A.h5 B.h5 in step (frames matched by axial strain), each with its "
                "label, and both curves below");
  sub->add_option("--cut", opts->cut,
                  "the studio's cut-away: leave out the spheres in front of a plane facing the "
                  "camera, moved by F in -1..1 (0: through the centre)")
      ->expected(0, 1)
      ->default_str("0");
  sub->add_flag("--chains", opts->chains,
                "the look of `triax run --movie`: the spheres small and in one quiet colour "
                "under wide force chains coloured by |Fn| (implies --view both)");
  sub->add_option("--theme", opts->theme,
                  "light (dark ink on white: papers, slides) | dark (the studio's): the view's "
                  "background, its text and colour bars, and the plots of --with-plots")
      ->capture_default_str();
  sub->callback([opts, inputs]() {
    opts->results = inputs->at(0);
    if (inputs->size() > 1) opts->second = inputs->at(1);
    const int code = run_render_command(*opts);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace triax
