// `triax plot PATH --out FIG.png|FIG.svg [--what ...] [--size WxH] [--theme light|dark]`: the
// studio's plots of a run, a series, a sweep or a calibration as a figure file, drawn off-screen
// with the studio's plot code (no display, no GL): PNG through the software rasteriser of
// app/plots/figure_raster.hpp, SVG with one <polyline> per curve.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <regex>

#include "app/cli/commands.hpp"
#include "app/formats/results_file.hpp"
#include "app/plots/figure_raster.hpp"
#include "app/plots/figures.hpp"
#include "app/plots/figures_reach.hpp"
#include "render/image.hpp"
#include "render/theme.hpp"

namespace fs = std::filesystem;

namespace triax {
namespace {

struct PlotCommandOptions {
  std::string path, out, what, size = "1600x1000", assets, theme = "dark";
  std::vector<std::string> with;  // --what progress: more calibration folders on the figure
};

int fail(int code, const std::string& msg) {
  std::fprintf(stderr, "triax plot: error: %s\n", msg.c_str());
  return code;
}

int run_plot(const PlotCommandOptions& o) {
  using namespace triax::plots;
  int w = 0, h = 0;
  {
    std::smatch m;
    static const std::regex re(R"(^(\d{2,5})[xX](\d{2,5})$)");
    if (!std::regex_match(o.size, m, re))
      return fail(2, "--size '" + o.size + "': expected WxH in pixels, e.g. 1600x1000");
    w = std::stoi(m[1]);
    h = std::stoi(m[2]);
    if (w < 200 || h < 150 || w > 8192 || h > 8192)
      return fail(2, "--size '" + o.size + "': width in 200..8192 and height in 150..8192");
  }
  const render::Theme* theme = render::find_theme(o.theme);
  if (!theme) return fail(2, "--theme '" + o.theme + "': expected one of " + render::theme_names());
  const std::string ext = fs::path(o.out).extension().string();
  if (ext != ".png" && ext != ".svg")
    return fail(2, "--out '" + o.out + "': the file name must end in .png or .svg");
  // A reach folder (`triax reach`, or a calibration's reach.json): its own figure.
  if (o.what == "reach") {
    try {
      const std::string out = write_reach_figure(o.path, o.out, w, h, *theme);
      std::fprintf(stderr, "triax plot: wrote %s (%dx%d, reach)\n", out.c_str(), w, h);
      return 0;
    } catch (const FigureDataError& e) {
      return fail(2, e.what());
    } catch (const std::exception& e) {
      return fail(1, std::string("cannot write ") + o.out + ": " + e.what());
    }
  }
  const auto kind = detect_path_kind(o.path);
  if (!kind)
    return fail(2, "'" + o.path +
                       "' is not a run (DIR/results.h5), a series (DIR/envelope.json, "
                       "DIR/sigma3_<P>kPa/), a sweep (DIR/sweep.csv) or a calibration "
                       "(DIR/calibration.csv); for a reach, --what reach");
  std::string what = o.what;
  if (what.empty())
    what = *kind == PathKind::Sweep         ? "sweep"
           : *kind == PathKind::Calibration ? "calibration"
                                            : "curves";
  static const char* kinds[] = {"curves", "mohr",        "macro",    "fabric",
                                "sweep",  "calibration", "progress", "identifiability"};
  if (std::find(std::begin(kinds), std::end(kinds), what) == std::end(kinds))
    return fail(2, "--what '" + what +
                       "' (curves, mohr, macro, fabric, sweep, calibration, progress, "
                       "identifiability)");
  const bool identifiability = what == "identifiability";
  if (!o.with.empty() && what != "progress") return fail(2, "--with needs --what progress");
  // The best objective against wall time of this calibration and those of --with.
  std::vector<ProgressRun> progress;
  if (what == "progress") {
    if (*kind != PathKind::Calibration)
      return fail(2, "--what progress does not apply to a " + std::string(path_kind_name(*kind)) +
                         " ('" + o.path + "')");
    std::vector<std::string> dirs{o.path};
    dirs.insert(dirs.end(), o.with.begin(), o.with.end());
    for (const std::string& d : dirs) {
      const fs::path c = fs::path(d) / "candidates.csv";
      if (!fs::is_regular_file(c))
        return fail(2, "'" + d + "' is not a calibration directory (no candidates.csv)");
      try {
        progress.push_back({fs::path(d).lexically_normal().string(), read_table(c.string())});
      } catch (const std::exception& e) {
        return fail(2, e.what());
      }
    }
  }
  const bool table =
      what == "sweep" || what == "calibration" || what == "progress" || identifiability;
  const bool table_path = *kind == PathKind::Sweep || *kind == PathKind::Calibration;
  if (table != table_path || (what == "sweep" && *kind != PathKind::Sweep) ||
      ((what == "calibration" || what == "progress" || identifiability) &&
       *kind != PathKind::Calibration))
    return fail(2, "--what " + what + " does not apply to a " + path_kind_name(*kind) + " ('" +
                       o.path + "')");

  SeriesData series;
  Table tab;
  std::optional<CalibrationData> cal;  // a calibration directory (not a bare .csv)
  IdentifiabilityData ident;
  try {
    if (identifiability) ident = read_identifiability(o.path);
    if (*kind == PathKind::Run) series = as_series(read_run(o.path));
    if (*kind == PathKind::Series) series = read_series(o.path);
    if (table && what != "progress" && !identifiability) {
      const fs::path p(o.path);
      if (what == "calibration" && fs::is_directory(p))
        cal = read_calibration(p.string());
      else
        tab = read_table(fs::is_directory(p) ? (p / (what + ".csv")).string() : p.string());
    }
  } catch (const std::exception& e) {
    return fail(2, e.what());
  }
  const References refs = load_references(o.assets);
  if ((!table || cal) && refs.lab.rows.empty())
    std::fprintf(stderr,
                 "triax plot: note: assets/reference/*.csv not found; no references drawn\n");

  FigureContext fig(figure_font_px(w, h));
  Symbols sym;
  sym.greek = fig.has_greek();
  std::string error;
  const auto draw = [&](Canvas& cv) {
    const float m = fig.font_size();
    const Rect r{m * 0.6f, m * 0.6f, w - m * 0.6f, h - m * 0.6f};
    try {
      if (what == "curves") draw_curves(cv, r, series, refs, sym, {}, *theme);
      if (what == "mohr") draw_mohr(cv, r, series, refs, sym, *theme);
      if (what == "macro") draw_macro(cv, r, series, refs, sym, *theme);
      if (what == "fabric") draw_fabric(cv, r, series, sym, *theme);
      if (what == "sweep") draw_sweep(cv, r, tab, sym, *theme);
      if (identifiability) draw_identifiability(cv, r, ident, *theme);
      if (what == "progress") draw_progress(cv, r, progress, sym, *theme);
      if (what == "calibration") {
        if (cal)
          draw_calibration(cv, r, *cal, refs, sym, *theme);
        else
          draw_calibration(cv, r, tab, sym, *theme);
      }
    } catch (const std::exception& e) {
      error = e.what();
    }
  };
  try {
    if (!fs::path(o.out).parent_path().empty())
      fs::create_directories(fs::path(o.out).parent_path());
    if (ext == ".png") {
      const render::Image img = fig.raster(w, h, packed(theme->background), draw);
      if (!error.empty()) return fail(2, error);
      render::write_png(o.out, img);
    } else {
      const std::string doc = fig.svg(w, h, packed(theme->background), draw);
      if (!error.empty()) return fail(2, error);
      write_text_file(o.out, doc);
    }
  } catch (const std::exception& e) {
    return fail(1, std::string("cannot write ") + o.out + ": " + e.what());
  }
  std::fprintf(stderr, "triax plot: wrote %s (%dx%d, %s of a %s%s)\n", o.out.c_str(), w, h,
               what.c_str(), path_kind_name(*kind),
               table ? "" : (", " + std::to_string(series.runs.size()) + " test(s)").c_str());
  return 0;
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto opts = std::make_shared<PlotCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "plot",
      "Draw the studio's plots of a run, series, sweep or calibration directory as a PNG or "
      "SVG figure (off-screen, no display needed)");
  sub->add_option("path", opts->path,
                  "run DIR (results.h5), series DIR (envelope.json + sigma3_<P>kPa/), sweep DIR "
                  "(sweep.csv) or calibration DIR (calibration.csv)")
      ->required();
  sub->add_option("--out", opts->out, "FIG.png or FIG.svg")->required();
  sub->add_option(
      "--what", opts->what,
      "curves (q-eps1 and epsv-eps1 with the lab/paper references; default for runs "
      "and series) | mohr (peak circles, envelope through the origin) | macro (E, nu, "
      "phi, psi against sigma3) | fabric | sweep | calibration | identifiability (a "
      "calibration DIR: singular values and directions of its targets' Jacobian) | "
      "reach (a reach or calibration DIR with reach.json: attained E-nu per sigma3, "
      "phi-psi, the targets over them) | progress (the best objective against wall time of a "
      "calibration DIR and those of --with)");
  sub->add_option("--with", opts->with,
                  "--what progress: more calibration directories drawn on the same figure")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--size", opts->size, "figure size WxH in pixels (SVG: user units)")
      ->capture_default_str();
  sub->add_option("--theme", opts->theme,
                  "light (dark ink on white: papers, slides) | dark (the studio's)")
      ->capture_default_str();
  sub->add_option("--assets", opts->assets,
                  "assets/ directory holding reference/*.csv (default: found)");
  sub->footer(
      "Examples:\n"
      "  triax plot out/quick --out fig/curves.png\n"
      "  triax plot out/series --what mohr --out fig/mohr.svg\n"
      "  triax plot out/series --what macro --out fig/macro.png --size 1600x1000\n"
      "  triax plot out/sweep --out fig/sweep.png\n"
      "  triax plot out/quick --theme light --out fig/curves_light.svg\n"

      "  triax plot out/cal_staged --what progress --with out/cal_surrogate --out "
      "fig/progress.png");
  sub->callback([opts]() {
    const int code = run_plot(*opts);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace triax
