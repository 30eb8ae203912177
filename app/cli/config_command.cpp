// `triax config`: the effective config (defaults, file, --set) as TOML, or the key list.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/cli/config_options.hpp"
#include "app/formats/config_file.hpp"

namespace triax {

void add_config_command(CLI::App& app) {
  auto opt = std::make_shared<ConfigOptions>();
  auto keys = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "config", "Print the effective config (defaults + --config + --set) as TOML and check it.");
  add_config_options(*cmd, *opt);
  cmd->add_flag("--keys", *keys, "List every valid key (first column), with what it does");
  cmd->callback([opt, keys]() {
    if (*keys) {
      for (const std::string& k : config_keys())
        std::printf("%-28s # %s\n", k.c_str(), config_key_help(k).c_str());
      return;
    }
    std::fputs(to_toml(load_config_or_exit(*opt)).c_str(), stdout);
  });
}

}  // namespace triax
