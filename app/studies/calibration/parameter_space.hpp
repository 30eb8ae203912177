// The free parameters of a calibration: which config keys move, within which bounds, and
// the normalised coordinates the optimiser works in (u in [0, 1] per parameter, through
// the logarithm for stiffness-like keys, so that a step in u is a ratio in kn).
#pragma once
#include <string>
#include <vector>

#include "engine/triaxial_config.hpp"

namespace triax::studies {

struct FreeParameter {
  std::string name;  // short name as given ("kn"), or the key
  std::string key;   // config key in the units its name says ("material.kn_pa")
  double lo = 0, hi = 0;
  bool log_scale = false;
  double start = 0;  // the base config's value, clamped into [lo, hi]
};

// Short names: kn, alpha, mu, beta, eta (the paper's Table 2), young, poisson (the
// Hertz-Mindlin law's keys when the config has them), porosity (the sample's: each
// candidate then grows its own sample); any numeric config key is accepted as is
// ("material.young_pa") except sample.seed, sample.count and test.sigma3_kpa. Default bounds:
//   kn_pa  [base/20, base*20] (log)   alpha [0.005, 1] (log)   mu_deg [5, 60]
//   beta   [0, 1]                     eta   [0, 3]          poisson [0.05, 0.45]
//   porosity [0.36, 0.46]             other [base/10, base*10] (log when the key ends in _pa)
class ParameterSpace {
 public:
  // `free` names the parameters; `bounds` holds "key=lo:hi" entries (key or short name).
  // Throws ConfigError naming the key for an unknown or non-numeric key, a malformed or
  // empty range, a bound that the config's own validation refuses, or a bound for a
  // parameter that is not free.
  ParameterSpace(const TriaxConfig& base, const std::vector<std::string>& free,
                 const std::vector<std::string>& bounds);

  const std::vector<FreeParameter>& params() const { return params_; }
  size_t size() const { return params_.size(); }
  int index_of_key(const std::string& key) const;  // -1 if not free
  const TriaxConfig& base() const { return base_; }

  std::vector<double> start() const;
  std::vector<double> to_unit(const std::vector<double>& values) const;
  std::vector<double> from_unit(const std::vector<double>& u) const;  // clamps u to [0, 1]
  // The base config with these values (key units), validated. Throws ConfigError.
  TriaxConfig apply(const std::vector<double>& values) const;
  // Resolves a short name or key to a config key; throws ConfigError if unknown.
  static std::string resolve_key(const std::string& name_or_key);

 private:
  TriaxConfig base_;
  std::string base_toml_;
  std::vector<FreeParameter> params_;
};

// The value of a numeric key in cfg (units of its name). Throws ConfigError.
double config_number(const TriaxConfig& cfg, const std::string& key);
// The same for several keys in one pass over the config (the studio asks every frame).
std::vector<double> config_numbers(const TriaxConfig& cfg, const std::vector<std::string>& keys);

}  // namespace triax::studies
