// TOML configs for a triaxial test: parse with validation (which key, which value, what
// range), apply --set KEY=VALUE overrides, and write a config back as TOML.
// Units at this edge follow the key names (test.sigma3_kpa is kPa); TriaxConfig is SI.
#pragma once
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "engine/triaxial_config.hpp"

namespace triax {

// A bad config: the message names the key, the value and the accepted range, and suggests
// the nearest valid key for an unknown one. The CLI maps it to exit code 2.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses TOML text (`origin` names the file in messages) over the defaults, then applies
// overrides of the form "section.key=value". Validates the result. Throws ConfigError.
TriaxConfig parse_config(const std::string& toml_text, const std::string& origin,
                         const std::vector<std::string>& overrides = {});
TriaxConfig load_config_file(const std::string& path,
                             const std::vector<std::string>& overrides = {});
// Checks ranges (kn > 0, 0.3 < porosity < 0.6, r_min < r_max, ...). Throws ConfigError.
void validate_config(const TriaxConfig& cfg);
// Every valid key, "section.key", in a stable order (for --help and suggestions).
std::vector<std::string> config_keys();
// One key's description and accepted range, as to_toml comments it ("" if unknown).
std::string config_key_help(const std::string& key);
// The config as TOML, every key present; parse_config(to_toml(c)) == c.
std::string to_toml(const TriaxConfig& cfg);

// One key's value in the units its name says (what to_toml writes): numbers as double,
// integers as int64_t, stiffness_reading and packing_file as strings, size_m as 3 doubles.
using ConfigValue = std::variant<bool, int64_t, double, std::string, std::array<double, 3>>;
struct ConfigEntry {
  std::string key;  // "section.key", as in config_keys()
  ConfigValue value;
};
// Every key with its value, in config_keys() order (results.h5 stores them as attributes).
std::vector<ConfigEntry> config_entries(const TriaxConfig& cfg);

}  // namespace triax
