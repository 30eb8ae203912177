// triax: the headless command line of Triax Studio. `triax --help` lists one line per
// subcommand (as git and cargo do); `triax CMD --help` keeps the command's whole description.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "app/cli/commands.hpp"
#include "app/cli/render_command.hpp"

namespace {

// The one-line summaries of `triax --help`. A subcommand missing here is listed with the
// first sentence of its description, so a new one still shows on one line.
const std::map<std::string, std::string>& summaries() {
  static const std::map<std::string, std::string> s{
      {"run", "One drained triaxial test (generation, isotropic, shear) -> DIR"},
      {"series", "One test per confining pressure on a shared sample, and the envelope"},
      {"bench", "Engine throughput on a packing (particle-steps per second, state hash)"},
      {"render", "Replay results.h5 snapshots to PNG frames and an H.264 movie"},
      {"config", "Print the effective config (defaults + file + --set) as TOML"},
      {"sweep", "One test per row of a table, J at once, under mpirun or as array tasks"},
      {"plot", "Figures (PNG/SVG) of a run, series, sweep or calibration"},
      {"lesson", "Teaching scenes of rolling resistance, checked against closed forms"},
      {"calibrate", "Fit micro parameters to a laboratory table, verify with a series"},
      {"reach", "What a laboratory table's targets can be with these free parameters"},
      {"resume", "Continue a run from its checkpoint, bitwise"},
  };
  return s;
}

// The description up to its first line break or sentence end.
std::string first_sentence(const std::string& d) {
  size_t end = d.find('\n');
  const size_t dot = d.find(". ");
  if (dot != std::string::npos && dot < end) end = dot;
  return d.substr(0, end);
}

// Lists each subcommand with its summary; everything else is CLI11's own layout.
class SummaryFormatter : public CLI::Formatter {
 public:
  std::string make_subcommand(const CLI::App* sub) const override {
    const auto it = summaries().find(sub->get_name());
    const std::string line =
        it != summaries().end() ? it->second : first_sentence(sub->get_description());
    std::stringstream out;
    CLI::detail::format_help(out, sub->get_display_name(true), line, get_column_width());
    return out.str();
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Triax Studio: DEM simulation of drained triaxial tests on sand with rolling resistance\n"
      "(Belheine et al. 2009). Stresses in kPa on the command line, SI inside.\n"};
  app.require_subcommand(1);
  app.footer(
      "Examples:\n"
      "  triax run --config assets/configs/quick.toml --out out/quick\n"
      "  triax plot out/quick --out fig/curves.png\n"
      "  triax lesson --list\n"
      "`triax SUBCOMMAND --help` describes a subcommand and lists its options.");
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
  triax::add_reach_command(app);
  triax::add_resume_command(app);
  // Set after the subcommands are added, so that their own help keeps CLI11's formatter.
  app.formatter(std::make_shared<SummaryFormatter>());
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
