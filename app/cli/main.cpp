// triax: the headless command line of Triax Studio.
//   triax run      one drained triaxial test (generation, isotropic, shear) -> DIR
//   triax series   one test per confining pressure on a shared sample + envelope
//   triax bench    engine throughput on a packing (particle-steps per second)
//   triax render   replay results.h5 snapshots to PNG frames and an H.264 movie
//   triax config   print the effective config (defaults + file + --set) as TOML
//   triax sweep    one test per row of a table, J at once or under mpirun, resumable
//   triax plot     figures (PNG/SVG) of a run, series, sweep or calibration
//   triax calibrate  fit micro parameters to a laboratory table, verify with a series
//   triax resume   continue a run from its checkpoint, bitwise
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/cli/commands.hpp"
#include "app/cli/render_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Triax Studio: DEM simulation of drained triaxial tests on sand with rolling resistance\n"
      "(Belheine et al. 2009). Stresses in kPa on the command line, SI inside.\n"};
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  triax run --config assets/configs/quick.toml --out out/quick\n"
      "  triax run --config assets/configs/labenne.toml --set material.beta=0 --out out/nobeta\n"
      "  triax series --config assets/configs/labenne.toml --pressures 100,200,300 --out out/s\n"
      "  triax render out/quick/results.h5 --out out/frames --view both --movie out/q.mp4\n"
      "  triax bench --packing assets/packings/packing_10648.txt --steps 2000 --threads 2\n"
      "  triax config --keys\n"
      "  triax sweep --config assets/configs/quick.toml --table assets/sweeps/beta_sigma3.toml "
      "--out out/b --jobs 2\n"
      "  triax plot out/quick --out fig/curves.png   (--what curves|mohr|macro|fabric|sweep)\n"
      "  triax lesson --list\n"
      "  triax calibrate --config assets/configs/quick.toml --target "
      "assets/reference/labenne_sand_experiment.csv --out out/cal --jobs 2\n"
      "  triax resume out/quick -j 2\n"
      "`triax SUBCOMMAND --help` lists a subcommand's options.");
  app.set_help_all_flag("--help-all", "Help for every subcommand");
  triax::add_run_command(app);
  triax::add_series_command(app);
  triax::add_bench_command(app);
  triax::add_render_command(app);
  triax::add_config_command(app);
  triax::add_sweep_command(app);
  triax::add_plot_command(app);
  triax::add_lesson_command(app);
  triax::add_calibrate_command(app);
  triax::add_resume_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints the message (or the help)
    // Our commands choose their codes (2 bad input, 3 stopped early); every error of the
    // command line itself (an option out of range, a missing file) is bad input: 2, not
    // CLI11's own numbers (105, 106, ...).
    if (dynamic_cast<const CLI::RuntimeError*>(&e) != nullptr || code == 0) return code;
    return 2;
  }
  return 0;
}
