// TOML config parsing and writing. One table of key specs drives parsing, validation,
// suggestions and writing, so a key cannot be known to one and missing from another.
#include "app/formats/config_file.hpp"

#include <toml++/toml.h>
#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>
#include <tuple>

namespace triax {
namespace {

enum class Kind { Number, Integer, Boolean, String, Vec3 };

constexpr double kInf = std::numeric_limits<double>::infinity();

struct KeySpec {
  const char* key;  // "section.key"
  Kind kind;
  const char* doc;   // one line for to_toml
  const char* unit;  // shown in range messages, "" for none
  // Accepted range for numbers / integers (and each entry of a Vec3).
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  std::vector<std::string> choices;  // for enumerated strings
  ConfigValue (*get)(const TriaxConfig&);
  void (*set)(TriaxConfig&, const ConfigValue&);
};

double num(const ConfigValue& v) {
  return std::get<double>(v);
}
int64_t integer(const ConfigValue& v) {
  return std::get<int64_t>(v);
}

const std::vector<KeySpec>& key_specs() {
  // Immutable after the first call; the order is the order of to_toml and config_keys.
  static const std::vector<KeySpec> specs = {
      {"material.kn_pa",
       Kind::Number,
       "normal contact stiffness modulus kn",
       "Pa",
       0,
       kInf,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.material.kn; },
       [](TriaxConfig& c, const ConfigValue& v) { c.material.kn = num(v); }},
      {"material.alpha",
       Kind::Number,
       "stiffness ratio ks/kn",
       "",
       0,
       10,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.material.alpha; },
       [](TriaxConfig& c, const ConfigValue& v) { c.material.alpha = num(v); }},
      {"material.mu_deg",
       Kind::Number,
       "inter-particle friction angle",
       "deg",
       0,
       89,
       false,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.material.mu_deg; },
       [](TriaxConfig& c, const ConfigValue& v) { c.material.mu_deg = num(v); }},
      {"material.beta",
       Kind::Number,
       "rolling stiffness coefficient, kr = beta Ks r^2",
       "",
       0,
       10,
       false,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.material.beta; },
       [](TriaxConfig& c, const ConfigValue& v) { c.material.beta = num(v); }},
      {"material.eta",
       Kind::Number,
       "plastic moment coefficient, Mpl = eta r |Fn|",
       "",
       0,
       10,
       false,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.material.eta; },
       [](TriaxConfig& c, const ConfigValue& v) { c.material.eta = num(v); }},
      {"material.density",
       Kind::Number,
       "grain density",
       "kg/m^3",
       0,
       kInf,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.material.density; },
       [](TriaxConfig& c, const ConfigValue& v) { c.material.density = num(v); }},
      {"material.damping",
       Kind::Number,
       "Cundall local non-viscous damping",
       "",
       0,
       1,
       false,
       true,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.material.damping; },
       [](TriaxConfig& c, const ConfigValue& v) { c.material.damping = num(v); }},
      {"material.stiffness_reading",
       Kind::String,
       "eq. 6: \"paper\" Kn = kn r/2 for equal kn, \"full\" Kn = kn r",
       "",
       -kInf,
       kInf,
       false,
       false,
       {"paper", "full"},
       [](const TriaxConfig& c) -> ConfigValue {
         return std::string(c.material.stiffness_reading == StiffnessReading::Full ? "full"
                                                                                   : "paper");
       },
       [](TriaxConfig& c, const ConfigValue& v) {
         c.material.stiffness_reading =
             std::get<std::string>(v) == "full" ? StiffnessReading::Full : StiffnessReading::Paper;
       }},
      {"wall.mu_deg",
       Kind::Number,
       "wall friction angle (0: smooth walls)",
       "deg",
       0,
       89,
       false,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.wall.mu_deg; },
       [](TriaxConfig& c, const ConfigValue& v) { c.wall.mu_deg = num(v); }},
      {"wall.rolling",
       Kind::Boolean,
       "rolling resistance at walls",
       "",
       -kInf,
       kInf,
       false,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.wall.rolling; },
       [](TriaxConfig& c, const ConfigValue& v) { c.wall.rolling = std::get<bool>(v); }},
      {"sample.count",
       Kind::Integer,
       "number of spheres",
       "",
       10,
       5000000,
       false,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.sample.count; },
       [](TriaxConfig& c, const ConfigValue& v) { c.sample.count = integer(v); }},
      {"sample.porosity",
       Kind::Number,
       "target porosity after radius expansion",
       "",
       0.3,
       0.6,
       true,
       true,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.sample.porosity; },
       [](TriaxConfig& c, const ConfigValue& v) { c.sample.porosity = num(v); }},
      {"sample.r_min",
       Kind::Number,
       "smallest radius",
       "m",
       0,
       kInf,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.sample.r_min; },
       [](TriaxConfig& c, const ConfigValue& v) { c.sample.r_min = num(v); }},
      {"sample.r_max",
       Kind::Number,
       "largest radius (> r_min)",
       "m",
       0,
       kInf,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.sample.r_max; },
       [](TriaxConfig& c, const ConfigValue& v) { c.sample.r_max = num(v); }},
      {"sample.weibull_shape",
       Kind::Number,
       "shape k of the truncated Weibull radii",
       "",
       0,
       kInf,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.sample.weibull_shape; },
       [](TriaxConfig& c, const ConfigValue& v) { c.sample.weibull_shape = num(v); }},
      {"sample.weibull_scale",
       Kind::Number,
       "scale lambda of the truncated Weibull radii",
       "m",
       0,
       kInf,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.sample.weibull_scale; },
       [](TriaxConfig& c, const ConfigValue& v) { c.sample.weibull_scale = num(v); }},
      {"sample.seed",
       Kind::Integer,
       "random seed of the sample generation",
       "",
       0,
       static_cast<double>(INT64_MAX),
       false,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue {
         // Seeds above INT64_MAX cannot be written as TOML integers; validate rejects them.
         return static_cast<int64_t>(std::min<uint64_t>(c.sample.seed, uint64_t(INT64_MAX)));
       },
       [](TriaxConfig& c, const ConfigValue& v) {
         c.sample.seed = static_cast<uint64_t>(integer(v));
       }},
      {"sample.size_m",
       Kind::Vec3,
       "prism [x, y, z], axial along y",
       "m",
       0,
       kInf,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue {
         return std::array<double, 3>{c.sample.size.x(), c.sample.size.y(), c.sample.size.z()};
       },
       [](TriaxConfig& c, const ConfigValue& v) {
         const auto& a = std::get<std::array<double, 3>>(v);
         c.sample.size = Vec3(a[0], a[1], a[2]);
       }},
      {"sample.packing_file",
       Kind::String,
       "start from this packing instead of generating (relative: to this file)",
       "",
       -kInf,
       kInf,
       false,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.sample.packing_file; },
       [](TriaxConfig& c, const ConfigValue& v) {
         c.sample.packing_file = std::get<std::string>(v);
       }},
      {"test.sigma3_kpa",
       Kind::Number,
       "confining pressure",
       "kPa",
       0,
       kInf,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.test.sigma3 / 1e3; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.sigma3 = num(v) * 1e3; }},
      {"test.axial_strain_max",
       Kind::Number,
       "axial strain at which shearing stops",
       "",
       0,
       0.5,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.test.axial_strain_max; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.axial_strain_max = num(v); }},
      {"test.inertial_number",
       Kind::Number,
       "I = rate d50 sqrt(rho/sigma3), sets the strain rate",
       "",
       0,
       0.1,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.test.inertial_number; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.inertial_number = num(v); }},
      {"test.strain_rate_per_s",
       Kind::Number,
       "axial strain rate (0: from the inertial number)",
       "1/s",
       0,
       kInf,
       false,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.test.strain_rate; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.strain_rate = num(v); }},
      {"test.record_interval",
       Kind::Number,
       "axial strain between curve points",
       "",
       0,
       kInf,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.test.record_interval; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.record_interval = num(v); }},
      {"test.snapshot_interval",
       Kind::Number,
       "axial strain between full snapshots (0: none)",
       "",
       0,
       kInf,
       false,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.test.snapshot_interval; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.snapshot_interval = num(v); }},
      {"test.small_strain",
       Kind::Number,
       "upper end of the E and nu fit range",
       "",
       0,
       0.05,
       true,
       true,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.test.small_strain; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.small_strain = num(v); }},
      {"test.stress_tolerance",
       Kind::Number,
       "isotropic stage: |sigma - sigma3| / sigma3",
       "",
       0,
       kInf,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.test.stress_tolerance; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.stress_tolerance = num(v); }},
      {"test.unbalanced_tolerance",
       Kind::Number,
       "isotropic stage: unbalanced force ratio",
       "",
       0,
       kInf,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.test.unbalanced_tolerance; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.unbalanced_tolerance = num(v); }},
      {"test.dt_safety",
       Kind::Number,
       "time step / critical time step",
       "",
       0,
       1,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.test.dt_safety; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.dt_safety = num(v); }},
      {"test.servo_gain",
       Kind::Number,
       "fraction of the wall stress error corrected per step",
       "",
       0,
       1,
       true,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.test.servo_gain; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.servo_gain = num(v); }},
      {"test.max_isotropic_steps",
       Kind::Integer,
       "give up isotropic compression after",
       "steps",
       1,
       static_cast<double>(INT64_MAX),
       false,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return c.test.max_isotropic_steps; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.max_isotropic_steps = integer(v); }},
      {"test.threads",
       Kind::Integer,
       "OpenMP threads (0: OpenMP default)",
       "",
       0,
       static_cast<double>(INT_MAX),
       false,
       false,
       {},
       [](const TriaxConfig& c) -> ConfigValue { return int64_t{c.test.threads}; },
       [](TriaxConfig& c, const ConfigValue& v) { c.test.threads = static_cast<int>(integer(v)); }},
  };
  return specs;
}

const KeySpec* find_spec(std::string_view key) {
  for (const auto& s : key_specs())
    if (key == s.key) return &s;
  return nullptr;
}

// Shortest text that reads back as the same double (TOML float syntax).
std::string format_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, res.ptr);
  // Keep it a TOML float: "960000000" would read as an integer (and could overflow one).
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// Shortest text for messages: -5 rather than -5.0, 5000000 rather than 5e+06.
std::string format_number(double x) {
  if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 1e15)
    return std::to_string(static_cast<int64_t>(x));
  std::string s = format_double(x);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char ch : s) {
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (ch < 0x20 || ch == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", ch);
          out += buf;
        } else {
          out += static_cast<char>(ch);
        }
    }
  }
  return out + "\"";
}

std::string format_value(const ConfigValue& v, bool for_toml) {
  return std::visit(
      [&](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) {
          return x ? "true" : "false";
        } else if constexpr (std::is_same_v<T, int64_t>) {
          return std::to_string(x);
        } else if constexpr (std::is_same_v<T, double>) {
          return for_toml ? format_double(x) : format_number(x);
        } else if constexpr (std::is_same_v<T, std::string>) {
          return quote(x);
        } else {
          auto f = for_toml ? format_double : format_number;
          return "[" + f(x[0]) + ", " + f(x[1]) + ", " + f(x[2]) + "]";
        }
      },
      v);
}

std::string range_text(const KeySpec& s) {
  auto n = [](double x) { return format_number(x); };
  std::string r;
  if (!s.choices.empty()) {
    for (size_t i = 0; i < s.choices.size(); ++i) {
      if (i > 0) r += i + 1 == s.choices.size() ? " or " : ", ";
      r += quote(s.choices[i]);
    }
    return "must be " + r;
  }
  if (std::isinf(s.hi) || s.hi >= static_cast<double>(INT_MAX)) {
    r = std::string(s.lo_open ? "> " : ">= ") + n(s.lo);
  } else {
    r = std::string("in ") + (s.lo_open ? "(" : "[") + n(s.lo) + ", " + n(s.hi) +
        (s.hi_open ? ")" : "]");
  }
  if (s.kind == Kind::Vec3)
    r = "each entry must be " + r;
  else
    r = "must be " + r;
  if (*s.unit) r += std::string(" (") + s.unit + ")";
  return r;
}

bool in_range(const KeySpec& s, double x) {
  if (!std::isfinite(x)) return false;
  if (s.lo_open ? !(x > s.lo) : !(x >= s.lo)) return false;
  if (s.hi_open ? !(x < s.hi) : !(x <= s.hi)) return false;
  return true;
}

// Throws ConfigError when `v` is outside the key's range.
void check_value(const KeySpec& s, const ConfigValue& v) {
  bool ok = true;
  switch (s.kind) {
    case Kind::Number:
      ok = in_range(s, std::get<double>(v));
      break;
    case Kind::Integer: {
      // Compare as integers: INT64_MAX is not exactly representable as a double.
      const int64_t x = std::get<int64_t>(v);
      const auto lo = static_cast<int64_t>(s.lo);
      ok = x >= lo && (s.hi >= static_cast<double>(INT64_MAX) || x <= static_cast<int64_t>(s.hi));
      break;
    }
    case Kind::Vec3:
      for (double x : std::get<std::array<double, 3>>(v)) ok = ok && in_range(s, x);
      break;
    case Kind::String:
      if (!s.choices.empty())
        ok = std::find(s.choices.begin(), s.choices.end(), std::get<std::string>(v)) !=
             s.choices.end();
      break;
    case Kind::Boolean:
      break;
  }
  if (!ok)
    throw ConfigError(std::string(s.key) + " = " + format_value(v, false) + ": " + range_text(s));
}

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest_key(std::string_view key) {
  std::string best;
  size_t best_d = SIZE_MAX;
  for (const auto& s : key_specs()) {
    std::string_view cand = s.key;
    size_t d = edit_distance(key, cand);
    // A key given without its section ("kn_pa") should still find "material.kn_pa".
    if (key.find('.') == std::string_view::npos)
      d = std::min(d, edit_distance(key, cand.substr(cand.find('.') + 1)));
    if (d < best_d) best_d = d, best = s.key;
  }
  return best;
}

[[noreturn]] void unknown_key(const std::string& key, const std::string& where) {
  throw ConfigError("unknown key '" + key + "' in " + where + "; did you mean '" +
                    nearest_key(key) + "'?");
}

std::string describe(const toml::node& n) {
  std::ostringstream os;
  switch (n.type()) {
    case toml::node_type::string:
      return "string " + quote(*n.value<std::string>());
    case toml::node_type::integer:
      os << "integer " << *n.value<int64_t>();
      return os.str();
    case toml::node_type::floating_point:
      return "float " + format_number(*n.value<double>());
    case toml::node_type::boolean:
      return std::string("boolean ") + (*n.value<bool>() ? "true" : "false");
    case toml::node_type::array:
      os << "array " << *n.as_array();
      return os.str();
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
      os << "date " << *n.as_date();
      return os.str();
    case toml::node_type::time:
      os << "time " << *n.as_time();
      return os.str();
    case toml::node_type::date_time:
      os << "date-time " << *n.as_date_time();
      return os.str();
    default:
      return "nothing";
  }
}

std::optional<double> as_number(const toml::node& n) {
  if (auto d = n.value_exact<double>()) return *d;
  if (auto i = n.value_exact<int64_t>()) return static_cast<double>(*i);
  return std::nullopt;
}

// Converts a TOML node to the key's value type, or throws the "expected ..." error.
ConfigValue convert(const KeySpec& s, const toml::node& n, const std::string& where) {
  auto fail = [&](const char* expected) -> ConfigError {
    return ConfigError(std::string(s.key) + ": expected " + expected + ", got " + describe(n) +
                       where);
  };
  switch (s.kind) {
    case Kind::Number:
      if (auto x = as_number(n)) return *x;
      throw fail("a number");
    case Kind::Integer:
      if (auto i = n.value_exact<int64_t>()) return *i;
      // 1e4 is a fine way to write 10000; 1.5 is not an integer.
      if (auto d = n.value_exact<double>();
          d && std::isfinite(*d) && *d == std::floor(*d) && std::fabs(*d) < 9.0e18)
        return static_cast<int64_t>(*d);
      throw fail("an integer");
    case Kind::Boolean:
      if (auto b = n.value_exact<bool>()) return *b;
      throw fail("a boolean (true or false)");
    case Kind::String:
      if (auto str = n.value_exact<std::string>()) return *str;
      throw fail("a string");
    case Kind::Vec3: {
      const toml::array* arr = n.as_array();
      if (arr && arr->size() == 3) {
        std::array<double, 3> a{};
        bool ok = true;
        for (size_t i = 0; i < 3; ++i) {
          auto x = as_number(*arr->get(i));
          ok = ok && x.has_value();
          if (x) a[i] = *x;
        }
        if (ok) return a;
      }
      throw fail("an array of 3 numbers [x, y, z]");
    }
  }
  throw fail("a value");
}

void assign(TriaxConfig& cfg, const KeySpec& s, const toml::node& n, const std::string& where) {
  ConfigValue v = convert(s, n, where);
  check_value(s, v);  // before set: integers are narrowed there
  s.set(cfg, v);
}

std::string location(const std::string& origin, const toml::node& n) {
  const auto& b = n.source().begin;
  if (b.line == 0) return " (in " + origin + ")";
  return " (in " + origin + ", line " + std::to_string(b.line) + ")";
}

void apply_table(TriaxConfig& cfg, const toml::table& root, const std::string& origin,
                 const std::filesystem::path* base_dir) {
  struct Item {
    std::string key;
    const toml::node* node;
  };
  std::vector<Item> items;
  for (const auto& [sec, node] : root) {
    const std::string section(sec.str());
    const toml::table* t = node.as_table();
    const bool known_section = std::any_of(key_specs().begin(), key_specs().end(), [&](auto& s) {
      return std::string_view(s.key).substr(0, section.size() + 1) == section + ".";
    });
    if (known_section && !t)
      throw ConfigError(section + ": expected a table [" + section + "], got " + describe(node) +
                        location(origin, node));
    if (!t || t->empty()) {
      if (!known_section) items.push_back({section, &node});
      continue;
    }
    for (const auto& [k, child] : *t)
      items.push_back({section + "." + std::string(k.str()), &child});
  }
  // toml++ tables are sorted by key; report problems in the order of the file.
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    const auto& pa = a.node->source().begin;
    const auto& pb = b.node->source().begin;
    return std::tie(pa.line, pa.column) < std::tie(pb.line, pb.column);
  });
  for (const auto& it : items) {
    const KeySpec* s = find_spec(it.key);
    if (!s) unknown_key(it.key, origin);
    assign(cfg, *s, *it.node, location(origin, *it.node));
    if (base_dir && std::string_view(s->key) == "sample.packing_file" &&
        !cfg.sample.packing_file.empty()) {
      std::filesystem::path p(cfg.sample.packing_file);
      if (p.is_relative() && !base_dir->empty())
        cfg.sample.packing_file = (*base_dir / p).lexically_normal().string();
    }
  }
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

void apply_override(TriaxConfig& cfg, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw ConfigError("--set " + text + ": expected section.key=value, e.g. material.mu_deg=25");
  const std::string key = trim(std::string_view(text).substr(0, eq));
  const std::string value = trim(std::string_view(text).substr(eq + 1));
  const KeySpec* s = find_spec(key);
  if (!s) unknown_key(key, "--set " + text);
  // The value is a TOML value; a bare word that is not one is taken as a string (=full).
  toml::table parsed;
  bool is_toml = false;
  try {
    const std::string doc = "v = " + value;
    parsed = toml::parse(std::string_view(doc), std::string_view("--set"));
    is_toml = parsed.size() == 1 && parsed.contains("v");
  } catch (const toml::parse_error&) {
  }
  if (is_toml) {
    assign(cfg, *s, *parsed.get("v"), " (in --set " + text + ")");
  } else {
    toml::value<std::string> str(value);
    assign(cfg, *s, str, " (in --set " + text + ")");
  }
}

TriaxConfig parse_impl(const std::string& toml_text, const std::string& origin,
                       const std::vector<std::string>& overrides,
                       const std::filesystem::path* base_dir) {
  TriaxConfig cfg;
  toml::table root;
  try {
    root = toml::parse(std::string_view(toml_text), std::string_view(origin));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw ConfigError("malformed TOML in " + origin + " at line " + std::to_string(b.line) +
                      ", column " + std::to_string(b.column) + ": " + std::string(e.description()));
  }
  apply_table(cfg, root, origin, base_dir);
  for (const auto& o : overrides) apply_override(cfg, o);
  validate_config(cfg);
  return cfg;
}

}  // namespace

TriaxConfig parse_config(const std::string& toml_text, const std::string& origin,
                         const std::vector<std::string>& overrides) {
  return parse_impl(toml_text, origin, overrides, nullptr);
}

TriaxConfig load_config_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("cannot read config file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError("cannot read config file '" + path + "'");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  return parse_impl(text.str(), path, overrides, &dir);
}

void validate_config(const TriaxConfig& cfg) {
  if (cfg.sample.seed > uint64_t(INT64_MAX))
    throw ConfigError("sample.seed = " + std::to_string(cfg.sample.seed) + ": must be in [0, " +
                      std::to_string(INT64_MAX) + "]");
  for (const auto& s : key_specs()) check_value(s, s.get(cfg));
  if (!(cfg.sample.r_max > cfg.sample.r_min))
    throw ConfigError("sample.r_max = " + format_number(cfg.sample.r_max) +
                      ": must be > sample.r_min = " + format_number(cfg.sample.r_min) + " (m)");
}

std::vector<std::string> config_keys() {
  std::vector<std::string> keys;
  for (const auto& s : key_specs()) keys.emplace_back(s.key);
  return keys;
}

std::vector<ConfigEntry> config_entries(const TriaxConfig& cfg) {
  std::vector<ConfigEntry> out;
  for (const auto& s : key_specs()) out.push_back({s.key, s.get(cfg)});
  return out;
}

std::string to_toml(const TriaxConfig& cfg) {
  std::string out = "# Triax Studio drained triaxial test config (every key; units in names)\n";
  std::string section;
  for (const auto& s : key_specs()) {
    const std::string_view full = s.key;
    const auto dot = full.find('.');
    const std::string sec(full.substr(0, dot));
    if (sec != section) {
      out += "\n[" + sec + "]\n";
      section = sec;
    }
    std::string line = std::string(full.substr(dot + 1)) + " = " + format_value(s.get(cfg), true);
    std::string comment = s.doc;
    if (s.kind != Kind::Boolean && !(s.kind == Kind::String && s.choices.empty()))
      comment += "; " + range_text(s);
    else if (*s.unit)
      comment += std::string(" (") + s.unit + ")";
    out += line + "  # " + comment + "\n";
  }
  return out;
}

}  // namespace triax
