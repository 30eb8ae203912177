// `triax render RESULTS.h5 --out DIR ...`: replays the snapshots stored in a results file
// into PNG frames and/or an H.264 movie, off-screen (OSMesa), with DISPLAY unset.
#pragma once
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace triax {

struct RenderCommandOptions {
  std::string results;           // RESULTS.h5
  std::string out_dir;           // PNG frames DIR/frame_00000.png ...
  std::string view = "spheres";  // spheres | forces | both
  std::string color = "radius";  // radius | displacement | rotation | rolling
  int width = 1280, height = 720;
  int fps = 30;
  std::string movie;               // optional DIR/movie.mp4
  int every = 1;                   // every N-th snapshot
  double orbit_deg = 0;            // camera azimuth turned across all frames
  bool no_png = false;             // movie only
  std::string backend = "osmesa";  // osmesa | null (tests)
  // Movies that explain themselves (render_panels.cpp):
  std::string second;          // B.h5 of --side-by-side
  bool with_plots = false;     // q-eps1 and epsv-eps1 beside the view, a marker on the curve
  bool side_by_side = false;   // two runs in step (by axial strain), each labelled
  std::optional<double> cut;   // the studio's cut-away (-1..1, 0: through the centre)
  std::string theme = "dark";  // light | dark (render/theme.hpp): view, overlay and plots
  // The look of `triax run --movie` (the "both" view): small spheres in the theme's quiet
  // colour under wide force chains coloured by |Fn|, so the chains read at 1280x720.
  bool chains = false;
  bool quiet = false;  // no progress lines (the composed movies)
};

// The scene styling of RenderCommandOptions::chains (render_panels.cpp).
namespace render {
struct SceneOptions;
struct Theme;
}  // namespace render
void apply_chains_look(render::SceneOptions& scene, const render::Theme& theme);

// The composed movies (--with-plots, --side-by-side); same codes as run_render_command.
int run_render_panels(const RenderCommandOptions& options);

// Runs the command; messages and progress on stderr. Returns the exit code: 0 done,
// 2 bad input (options, unreadable file, no snapshots, missing ffmpeg, unwritable
// directory), 1 a failure while rendering or encoding.
int run_render_command(const RenderCommandOptions& options);

// Registers the `render` subcommand. On failure its callback throws
// CLI::RuntimeError(code) after printing the message, so `return app.exit(e)` in main
// yields the code.
void add_render_command(CLI::App& app);

}  // namespace triax
