// Registration of the CLI subcommands (one file each). Each callback throws
// CLI::RuntimeError(code) on failure after printing its message: 2 for bad input,
// 1 for a run that failed, 3 for a run that stopped before the end (results written).
#pragma once

namespace CLI {
class App;
}

namespace triax {
void add_run_command(CLI::App& app);
void add_series_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_config_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_plot_command(CLI::App& app);  // plot_command.cpp
void add_lesson_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_reach_command(CLI::App& app);  // reach_command.cpp
void add_resume_command(CLI::App& app);
}  // namespace triax
