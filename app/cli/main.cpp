// triax: the headless command line of Triax Studio.
//   triax run      one drained triaxial test (generation, isotropic, shear) -> DIR
//   triax series   one test per confining pressure on a shared sample + envelope
//   triax bench    engine throughput on a packing (particle-steps per second)
//   triax render   replay results.h5 snapshots to PNG frames and an H.264 movie
//   triax config   print the effective config (defaults + file + --set) as TOML
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/cli/commands.hpp"
#include "app/cli/render_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Triax Studio: DEM simulation of drained triaxial tests on sand with rolling resistance\n"
      "(Belheine et al. 2009). Stresses in kPa on the command line, SI inside.\n"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every subcommand");
  triax::add_run_command(app);
  triax::add_series_command(app);
  triax::add_bench_command(app);
  triax::add_render_command(app);
  triax::add_config_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}
