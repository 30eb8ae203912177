#include "app/studies/calibration/parameter_space.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/formats/config_file.hpp"

namespace triax::studies {

namespace {

struct Alias {
  const char* name;
  const char* key;
};
constexpr Alias kAliases[] = {{"kn", "material.kn_pa"},        {"alpha", "material.alpha"},
                              {"mu", "material.mu_deg"},       {"beta", "material.beta"},
                              {"eta", "material.eta"},         {"young", "material.young_pa"},
                              {"poisson", "material.poisson"}, {"porosity", "sample.porosity"}};

// Keys a calibration must not move: the target fixes the pressure, and a seed or a sphere
// count would fit the sample's noise, not the sand.
constexpr const char* kNotCalibrated[] = {"sample.seed", "sample.count", "test.sigma3_kpa"};

bool known_key(const std::string& key) {
  for (const std::string& k : config_keys())
    if (k == key) return true;
  return false;
}

// Shortest text that reads back as the same double (messages show 0.2, not 0.2000...01).
std::string fmt(double v) {
  char b[64];
  const auto res = std::to_chars(b, b + sizeof b, v);
  return std::string(b, res.ptr);
}

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && errno != ERANGE && std::isfinite(v);
}

}  // namespace

std::vector<double> config_numbers(const TriaxConfig& cfg, const std::vector<std::string>& keys) {
  std::vector<double> out(keys.size());
  std::vector<bool> found(keys.size(), false);
  for (const ConfigEntry& e : config_entries(cfg))
    for (size_t k = 0; k < keys.size(); ++k) {
      if (e.key != keys[k]) continue;
      if (const double* d = std::get_if<double>(&e.value))
        out[k] = *d;
      else if (const int64_t* i = std::get_if<int64_t>(&e.value))
        out[k] = static_cast<double>(*i);
      else
        throw ConfigError("'" + keys[k] + "' is not a numeric key and cannot be calibrated");
      found[k] = true;
    }
  for (size_t k = 0; k < keys.size(); ++k)
    if (!found[k]) throw ConfigError("unknown config key '" + keys[k] + "'");
  return out;
}

double config_number(const TriaxConfig& cfg, const std::string& key) {
  return config_numbers(cfg, {key})[0];
}

std::string ParameterSpace::resolve_key(const std::string& name) {
  for (const Alias& a : kAliases)
    if (name == a.name) {
      if (!known_key(a.key))
        throw ConfigError(std::string("free parameter '") + name + "' stands for '" + a.key +
                          "', which this build's config does not have");
      return a.key;
    }
  if (known_key(name)) return name;
  if (known_key("material." + name)) return "material." + name;
  throw ConfigError(
      "unknown free parameter '" + name +
      "' (short names: kn, alpha, mu, beta, eta, young, poisson, porosity; or a config "
      "key such as material.kn_pa, see `triax config --keys`)");
}

ParameterSpace::ParameterSpace(const TriaxConfig& base, const std::vector<std::string>& free,
                               const std::vector<std::string>& bounds)
    : base_(base), base_toml_(to_toml(base)) {
  if (free.empty()) throw ConfigError("--free: no free parameter given");
  for (const std::string& name : free) {
    FreeParameter p;
    p.name = name;
    p.key = resolve_key(name);
    for (const char* k : kNotCalibrated)
      if (p.key == k)
        throw ConfigError("--free " + name + ": '" + p.key +
                          "' cannot be calibrated (the target sets the pressures; a seed or a "
                          "count would fit the sample's noise)");
    for (const FreeParameter& q : params_)
      if (q.key == p.key) throw ConfigError("--free: '" + p.key + "' named twice");
    const double v = config_number(base, p.key);
    if (p.key == "material.kn_pa") {
      p.lo = v / 20, p.hi = v * 20, p.log_scale = true;
    } else if (p.key == "material.alpha") {
      p.lo = 0.005, p.hi = 1.0, p.log_scale = true;
    } else if (p.key == "material.mu_deg") {
      p.lo = 5, p.hi = 60;
    } else if (p.key == "material.beta") {
      p.lo = 0, p.hi = 1;
    } else if (p.key == "material.eta") {
      p.lo = 0, p.hi = 3;
    } else if (p.key == "material.poisson") {  // base/10..base*10 would leave [0, 0.5]
      p.lo = 0.05, p.hi = 0.45;
    } else if (p.key == "sample.porosity") {  // the lab's 0.37 to looser than the paper's 0.40
      p.lo = 0.36, p.hi = 0.46;
    } else if (v > 0) {
      p.lo = v / 10, p.hi = v * 10;
      p.log_scale = p.key.size() > 3 && p.key.compare(p.key.size() - 3, 3, "_pa") == 0;
    } else {
      throw ConfigError("--free " + name + ": no default range around " + fmt(v) +
                        "; give one with --bounds " + p.key + "=LO:HI");
    }
    p.start = v;
    params_.push_back(p);
  }
  for (const std::string& b : bounds) {
    const size_t eq = b.find('='), colon = b.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || colon == std::string::npos)
      throw ConfigError("--bounds '" + b + "': expected KEY=LO:HI (e.g. kn=1e8:1e10)");
    const std::string name = b.substr(0, eq);
    const std::string key = resolve_key(name);
    const int k = index_of_key(key);
    if (k < 0)
      throw ConfigError("--bounds " + name + ": '" + key + "' is not a free parameter (--free)");
    double lo = 0, hi = 0;
    if (!parse_double(b.substr(eq + 1, colon - eq - 1), lo) ||
        !parse_double(b.substr(colon + 1), hi))
      throw ConfigError("--bounds " + name + ": expected two numbers LO:HI, got '" +
                        b.substr(eq + 1) + "'");
    if (!(lo < hi))
      throw ConfigError("--bounds " + name + ": the range " + b.substr(eq + 1) +
                        " is empty (need LO < HI)");
    FreeParameter& p = params_[k];
    p.lo = lo, p.hi = hi;
    if (p.log_scale && lo <= 0) p.log_scale = false;
  }
  // Both ends must be configs the engine accepts (kn > 0, ...): the config's own message
  // names the key and its range.
  for (FreeParameter& p : params_) {
    for (double v : {p.lo, p.hi}) {
      try {
        parse_config(base_toml_, "<calibration bounds>", {p.key + "=" + fmt(v)});
      } catch (const ConfigError& e) {
        throw ConfigError("--bounds " + p.key + "=" + fmt(p.lo) + ":" + fmt(p.hi) + ": " +
                          e.what());
      }
    }
    p.start = std::clamp(p.start, p.lo, p.hi);
  }
}

int ParameterSpace::index_of_key(const std::string& key) const {
  for (size_t k = 0; k < params_.size(); ++k)
    if (params_[k].key == key) return static_cast<int>(k);
  return -1;
}

std::vector<double> ParameterSpace::start() const {
  std::vector<double> v;
  for (const FreeParameter& p : params_) v.push_back(p.start);
  return v;
}

std::vector<double> ParameterSpace::to_unit(const std::vector<double>& values) const {
  std::vector<double> u(params_.size());
  for (size_t k = 0; k < params_.size(); ++k) {
    const FreeParameter& p = params_[k];
    u[k] = p.log_scale ? std::log(values[k] / p.lo) / std::log(p.hi / p.lo)
                       : (values[k] - p.lo) / (p.hi - p.lo);
  }
  return u;
}

std::vector<double> ParameterSpace::from_unit(const std::vector<double>& u) const {
  std::vector<double> v(params_.size());
  for (size_t k = 0; k < params_.size(); ++k) {
    const FreeParameter& p = params_[k];
    const double t = std::clamp(u[k], 0.0, 1.0);
    v[k] = p.log_scale ? p.lo * std::pow(p.hi / p.lo, t) : p.lo + t * (p.hi - p.lo);
    v[k] = std::clamp(v[k], p.lo, p.hi);
  }
  return v;
}

TriaxConfig ParameterSpace::apply(const std::vector<double>& values) const {
  std::vector<std::string> sets;
  for (size_t k = 0; k < params_.size(); ++k) sets.push_back(params_[k].key + "=" + fmt(values[k]));
  TriaxConfig c = parse_config(base_toml_, "<calibration candidate>", sets);
  c.test.threads = base_.test.threads;
  return c;
}

}  // namespace triax::studies
