#include "app/cli/config_options.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/formats/config_file.hpp"

namespace triax {

void add_config_options(CLI::App& cmd, ConfigOptions& o) {
  cmd.add_option("-c,--config", o.file, "TOML config (assets/configs/labenne.toml, quick.toml)")
      ->check(CLI::ExistingFile);
  cmd.add_option("-s,--set", o.sets,
                 "Override a key, e.g. --set material.beta=0 --set test.sigma3_kpa=200 "
                 "(see `triax config --keys`)")
      ->take_all();
  cmd.add_option("-j,--threads", o.threads, "Threads for the engine (0: all cores)")
      ->check(CLI::Range(0, 64));
}

TriaxConfig load_config_or_exit(const ConfigOptions& o) {
  try {
    TriaxConfig cfg =
        o.file.empty() ? parse_config("", "<defaults>", o.sets) : load_config_file(o.file, o.sets);
    if (o.threads >= 0) cfg.test.threads = o.threads;
    return cfg;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "triax: config error: %s\n", e.what());
    throw CLI::RuntimeError(2);
  }
}

}  // namespace triax
