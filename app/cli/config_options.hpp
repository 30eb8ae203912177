// The --config / --set options shared by run, series and config, and loading them into
// a validated TriaxConfig (errors printed, exit code 2).
#pragma once
#include <string>
#include <vector>

#include "engine/triaxial_config.hpp"

namespace CLI {
class App;
}

namespace triax {

struct ConfigOptions {
  std::string file;
  std::vector<std::string> sets;
  int threads = -1;  // -1: from the config
};

void add_config_options(CLI::App& cmd, ConfigOptions& o);
// Throws CLI::RuntimeError(2) after printing the problem.
TriaxConfig load_config_or_exit(const ConfigOptions& o);

}  // namespace triax
