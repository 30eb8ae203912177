// `triax render --with-plots` and `--side-by-side`: movies that explain themselves. Each
// frame is a stored snapshot (none invented in between) rendered off-screen, with the
// q-eps1 and epsv-eps1 panels drawn by the studio's plot code (app/plots) through the
// software rasteriser, a marker at the snapshot's own eps1, q and epsv.
//   --with-plots:    [ 3-D view | q over epsv ]
//   --side-by-side:  [ A's view | B's view ] over [ q | epsv ] with both runs; B's frame is
//                    its snapshot nearest in axial strain to A's (the runs in step).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/render_command.hpp"
#include "app/formats/results_file.hpp"
#include "app/plots/figure_raster.hpp"
#include "app/plots/figures.hpp"
#include "render/frame_recorder.hpp"

namespace fs = std::filesystem;

namespace triax {
namespace {

int fail(int code, const std::string& msg) {
  std::fprintf(stderr, "triax render: error: %s\n", msg.c_str());
  return code;
}

// Copies `src` (either row order) into `dst` (top row first) at (x0, y0).
void blit(render::Image& dst, const render::Image& src, int x0, int y0) {
  for (int y = 0; y < src.height && y0 + y < dst.height; ++y) {
    const int sr = src.bottom_up ? src.height - 1 - y : y;
    const int w = std::min(src.width, dst.width - x0);
    if (w <= 0) return;
    std::copy_n(src.rgba.data() + 4 * static_cast<size_t>(sr) * src.width, 4 * w,
                dst.rgba.data() + 4 * (static_cast<size_t>(y0 + y) * dst.width + x0));
  }
}

struct Input {
  std::string path;
  std::unique_ptr<ResultsReader> reader;
  size_t n = 0;
  plots::RunData run;
  std::vector<double> strains;  // axial strain of each snapshot
};

std::string run_label(const std::string& tag, const Input& in, double beta, bool greek) {
  const std::string dir = fs::path(in.path).parent_path().filename().string();
  char b[200];
  std::snprintf(b, sizeof b, "%s%s (%s = %g, %s = %g kPa)", tag.c_str(),
                dir.empty() ? in.path.c_str() : dir.c_str(), greek ? "β" : "beta", beta,
                greek ? "σ3" : "sigma3", in.run.sigma3 / 1e3);
  return b;
}

}  // namespace

void apply_chains_look(render::SceneOptions& sc, const render::Theme& theme) {
  // Chosen on frames at eps1 = 12 % of the 10,648-sphere default test and of quick.toml's
  // 1,500 at 1280x720: spheres as small dots (they would hide the network at 10,648), only
  // the contacts above 1.3 x the mean force, up to 1.5 mean radii wide.
  sc.both_sphere_scale = 0.2f;
  sc.sphere_tint = theme.muted_sphere;
  sc.chain_width = 1.5f;
  sc.chain_min_width = 0.2f;
  sc.chain_threshold = 1.3;
}

int run_render_panels(const RenderCommandOptions& o) {
  using namespace triax::render;
  const bool two = o.side_by_side;
  std::vector<Input> in(two ? 2 : 1);
  in[0].path = o.results;
  if (two) in[1].path = o.second;
  std::vector<double> betas;
  const render::Theme& theme = render::theme_by_name(o.theme);  // checked by the caller
  const plots::Color page = plots::packed(theme.background);
  try {
    for (auto& x : in) {
      x.reader = std::make_unique<ResultsReader>(x.path);
      x.n = x.reader->snapshot_count();
      if (x.n == 0) return fail(2, x.path + " holds no snapshots (the run stored none)");
      x.run = plots::read_run(x.path);
      betas.push_back(x.reader->config().material.beta);
    }
  } catch (const std::exception& e) {
    return fail(2, std::string("cannot read the results: ") + e.what());
  }
  // Frame picks: every N-th snapshot of A, the last one always; B in step by strain.
  std::vector<size_t> picks;
  for (size_t k = 0; k < in[0].n; k += static_cast<size_t>(o.every)) picks.push_back(k);
  if (picks.back() != in[0].n - 1) picks.push_back(in[0].n - 1);

  const int W = o.width, H = o.height;
  const int view_w = two ? W / 2 : (W * 11 / 20) & ~1;
  const int view_h = two ? (H * 3 / 5) & ~1 : H;
  plots::FigureContext fig(std::max(13.0f, std::round(H / 48.0f)));
  plots::Symbols sym;
  sym.greek = fig.has_greek();
  const float lh = fig.font_size();
  const int caption_h = two ? static_cast<int>(lh * 1.6f) : 0;
  plots::SeriesData series;
  for (size_t i = 0; i < in.size(); ++i) {
    plots::RunData r = in[i].run;
    r.label = two ? run_label(i == 0 ? "A: " : "B: ", in[i], betas[i], sym.greek) : r.label;
    series.runs.push_back(std::move(r));
  }
  const plots::References refs = plots::load_references();

  std::vector<std::unique_ptr<FrameRecorder>> recs;
  try {
    for (size_t i = 0; i < in.size(); ++i) {
      RecorderOptions ro;
      ro.view = o.chains ? View::Both : *parse_view(o.view);
      ro.color = *parse_color_mode(o.color);
      ro.width = W;
      ro.height = H;
      ro.view_width = view_w;
      ro.view_height = view_h - caption_h;
      ro.fps = o.fps;
      ro.backend = *parse_backend(o.backend);
      ro.scene.theme = &theme;
      if (o.chains) apply_chains_look(ro.scene, theme);
      ro.render_only = i > 0;  // the first recorder writes the composed frames
      ro.out_dir = i == 0 && !o.no_png ? o.out_dir : std::string();
      ro.movie_path = i == 0 ? o.movie : std::string();
      if (o.cut) ro.cut = static_cast<float>(*o.cut);
      ro.orbit_deg_per_frame =
          static_cast<float>(picks.size() > 1 ? o.orbit_deg / (picks.size() - 1) : 0.0);
      ro.reference = in[i].reader->snapshot(0);  // snapshots start with the shear
      // As the plain render: a displacement/rotation range fixed from the final state, so
      // a colour means the same in every frame.
      if (ro.color == ColorMode::Displacement || ro.color == ColorMode::Rotation) {
        const auto last =
            sphere_scalars(in[i].reader->snapshot(in[i].n - 1), &*ro.reference, ro.color);
        const double top = last.empty() ? 0 : *std::max_element(last.begin(), last.end());
        if (top > 0) ro.scene.color_max = top;
      }
      recs.push_back(std::make_unique<FrameRecorder>(ro));
    }
  } catch (const std::exception& e) {
    return fail(2, e.what());
  }
  const bool tty = ::isatty(STDERR_FILENO);
  if (!o.quiet)
    std::fprintf(stderr, "triax render: %zu frames from %zu snapshots%s, %dx%d, %s%s%s\n",
                 picks.size(), in[0].n, two ? " (B in step by axial strain)" : "", W, H,
                 two ? "side by side" : "with plots", o.movie.empty() ? "" : ", movie ",
                 o.movie.c_str());
  const auto t0 = std::chrono::steady_clock::now();
  try {
    for (size_t f = 0; f < picks.size(); ++f) {
      std::vector<Snapshot> snaps;
      snaps.push_back(in[0].reader->snapshot(picks[f]));
      if (two) {
        // B's snapshot nearest in axial strain to A's (no frame invented in between).
        const double e = snaps[0].test.axial_strain;
        size_t best = 0;
        double bd = 1e300;
        for (size_t k = 0; k < in[1].n; ++k) {
          if (in[1].strains.size() < in[1].n)
            in[1].strains.push_back(in[1].reader->snapshot(k).test.axial_strain);
          if (std::abs(in[1].strains[k] - e) < bd) bd = std::abs(in[1].strains[k] - e), best = k;
        }
        snaps.push_back(in[1].reader->snapshot(best));
      }
      Image frame = plots::blank_image(W, H, page);
      std::vector<std::optional<plots::CurveMarker>> markers;
      for (size_t i = 0; i < snaps.size(); ++i) {
        const Image view = recs[i]->render(snaps[i]);
        blit(frame, view, static_cast<int>(i) * view_w, caption_h);
        markers.push_back(plots::CurveMarker{snaps[i].test.axial_strain, snaps[i].test.deviator,
                                             snaps[i].test.volumetric_strain});
      }
      const int px = two ? 0 : view_w, py = two ? view_h : 0;
      const int pw = W - px, ph = H - py;
      plots::CurvesOptions co;
      co.stacked = !two;
      co.markers = markers;
      const Image panel = fig.raster(pw, ph, page, [&](plots::Canvas& cv) {
        plots::draw_curves(cv, {lh * 0.4f, lh * 0.4f, pw - lh * 0.4f, ph - lh * 0.4f}, series, refs,
                           sym, co, theme);
      });
      blit(frame, panel, px, py);
      if (two) {  // the captions above the views
        const Image cap = fig.raster(W, caption_h, page, [&](plots::Canvas& cv) {
          for (size_t i = 0; i < 2; ++i) {
            const std::string& s = series.runs[i].label;
            const float x = static_cast<float>(i * view_w) + (view_w - cv.text_size(s).x) * 0.5f;
            cv.text({x, lh * 0.3f}, plots::palette_color(theme, static_cast<int>(i)), s);
          }
        });
        blit(frame, cap, 0, 0);
      }
      recs[0]->write(frame);
      if (!o.quiet && (tty || f + 1 == picks.size() || f % 10 == 0))
        std::fprintf(stderr, "%sframe %zu/%zu  eps1 %.2f %%%s", tty ? "\r" : "", f + 1,
                     picks.size(), 100 * snaps[0].test.axial_strain, tty ? "   " : "\n");
    }
    if (tty && !o.quiet) std::fprintf(stderr, "\n");
    recs[0]->finish();
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.quiet)
    std::fprintf(stderr, "triax render: wrote %zu frames in %.1f s%s%s%s%s\n", recs[0]->frames(),
                 secs, o.out_dir.empty() || o.no_png ? "" : " to ",
                 o.no_png ? "" : o.out_dir.c_str(), o.movie.empty() ? "" : " and ",
                 o.movie.c_str());
  return 0;
}

}  // namespace triax
