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
#include <type_traits>
#include <utility>

namespace triax {
namespace {

enum class Kind { Number, Integer, Boolean, String, Vec3 };

constexpr double kInf = std::numeric_limits<double>::infinity();

using Getter = ConfigValue (*)(const TriaxConfig&);
using Setter = void (*)(TriaxConfig&, const ConfigValue&);

// Accepted values of a number or integer key (and of each entry of a Vec3).
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
};
// clang-format off
constexpr Range gt(double lo) { return {lo, kInf, true, false}; }
constexpr Range ge(double lo) { return {lo, kInf, false, false}; }
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }      // [lo, hi]
constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }          // (lo, hi)
constexpr Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }  // (lo, hi]
constexpr Range closed_open(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)
constexpr Range any() { return {}; }
// clang-format on

// How a key reads and writes its field of TriaxConfig.
struct Access {
  Kind kind;
  Getter get;
  Setter set;
};

// TOML-side type of a C++ field: integers of every width travel as int64_t.
template <class T>
using Stored = std::conditional_t<std::is_same_v<T, bool>, bool,
                                  std::conditional_t<std::is_integral_v<T>, int64_t, T>>;

// A plain field `cfg.*Section.*Field`, its kind deduced from its type.
template <auto Section, auto Field>
constexpr Access field() {
  using T = std::decay_t<decltype(std::declval<TriaxConfig>().*Section.*Field)>;
  constexpr Kind kind = std::is_same_v<T, bool>     ? Kind::Boolean
                        : std::is_integral_v<T>     ? Kind::Integer
                        : std::is_same_v<T, double> ? Kind::Number
                                                    : Kind::String;
  return {kind, [](const TriaxConfig& c) { return ConfigValue(Stored<T>(c.*Section.*Field)); },
          [](TriaxConfig& c, const ConfigValue& v) {
            c.*Section.*Field = static_cast<T>(std::get<Stored<T>>(v));
          }};
}

constexpr auto kMaterial = &TriaxConfig::material;
constexpr auto kWall = &TriaxConfig::wall;
constexpr auto kSample = &TriaxConfig::sample;
constexpr auto kTest = &TriaxConfig::test;

// The keys whose text differs from the field: units, enums, a vector.
constexpr Access sigma3_kpa{
    Kind::Number, [](const TriaxConfig& c) { return ConfigValue(c.test.sigma3 / 1e3); },
    [](TriaxConfig& c, const ConfigValue& v) { c.test.sigma3 = std::get<double>(v) * 1e3; }};
constexpr Access stiffness_reading{
    Kind::String,
    [](const TriaxConfig& c) {
      return ConfigValue(
          std::string(c.material.stiffness_reading == StiffnessReading::Full ? "full" : "paper"));
    },
    [](TriaxConfig& c, const ConfigValue& v) {
      c.material.stiffness_reading =
          std::get<std::string>(v) == "full" ? StiffnessReading::Full : StiffnessReading::Paper;
    }};
constexpr Access contact_law{
    Kind::String,
    [](const TriaxConfig& c) {
      return ConfigValue(std::string(
          c.material.contact_law == ContactLaw::HertzMindlin ? "hertz_mindlin" : "linear"));
    },
    [](TriaxConfig& c, const ConfigValue& v) {
      c.material.contact_law = std::get<std::string>(v) == "hertz_mindlin"
                                   ? ContactLaw::HertzMindlin
                                   : ContactLaw::Linear;
    }};
constexpr Access modulus_window_rule{
    Kind::String,
    [](const TriaxConfig& c) {
      return ConfigValue(std::string(modulus_rule_name(c.test.modulus_rule)));
    },
    [](TriaxConfig& c, const ConfigValue& v) {
      c.test.modulus_rule = std::get<std::string>(v) == "small_strain" ? ModulusRule::SmallStrain
                                                                       : ModulusRule::Elastic;
    }};
constexpr Access size_m{Kind::Vec3,
                        [](const TriaxConfig& c) {
                          const Vec3& s = c.sample.size;
                          return ConfigValue(std::array<double, 3>{s.x(), s.y(), s.z()});
                        },
                        [](TriaxConfig& c, const ConfigValue& v) {
                          const auto& a = std::get<std::array<double, 3>>(v);
                          c.sample.size = Vec3(a[0], a[1], a[2]);
                        }};

struct KeySpec {
  KeySpec(const char* key, Access a, Range r, const char* unit, const char* doc,
          std::vector<std::string> choices = {})
      : key(key),
        kind(a.kind),
        doc(doc),
        unit(unit),
        lo(r.lo),
        hi(r.hi),
        lo_open(r.lo_open),
        hi_open(r.hi_open),
        choices(std::move(choices)),
        get(a.get),
        set(a.set) {}
  const char* key;  // "section.key"
  Kind kind;
  const char* doc;   // one line for to_toml
  const char* unit;  // shown in range messages, "" for none
  double lo, hi;
  bool lo_open, hi_open;
  std::vector<std::string> choices;  // for enumerated strings
  Getter get;
  Setter set;
};

const std::vector<KeySpec>& key_specs() {
  // Immutable after the first call; the order is the order of to_toml and config_keys.
  // clang-format off
  static const std::vector<KeySpec> specs = {
    {"material.kn_pa", field<kMaterial, &Material::kn>(), gt(0), "Pa",
     "normal contact stiffness modulus kn (linear law)"},
    {"material.alpha", field<kMaterial, &Material::alpha>(), open_closed(0, 10), "",
     "stiffness ratio ks/kn (linear law; unused by hertz_mindlin, where Mindlin fixes "
     "Ks/Kn = 2(1-nu)/(2-nu) through material.poisson)"},
    {"material.mu_deg", field<kMaterial, &Material::mu_deg>(), closed(0, 89), "deg",
     "inter-particle friction angle"},
    {"material.beta", field<kMaterial, &Material::beta>(), closed(0, 10), "",
     "rolling stiffness coefficient, kr = beta Ks r^2"},
    {"material.eta", field<kMaterial, &Material::eta>(), closed(0, 10), "",
     "plastic moment coefficient, Mpl = eta r |Fn|"},
    {"material.density", field<kMaterial, &Material::density>(), gt(0), "kg/m^3",
     "grain density"},
    {"material.damping", field<kMaterial, &Material::damping>(), closed_open(0, 1), "",
     "Cundall local non-viscous damping"},
    {"material.stiffness_reading", stiffness_reading, any(), "",
     "eq. 6: \"paper\" Kn = kn r/2 for equal kn, \"full\" Kn = kn r (linear law)",
     {"paper", "full"}},
    {"material.contact_law", contact_law, any(), "",
     "\"linear\" (Kn, Ks = alpha Kn) or \"hertz_mindlin\" (Fn = 4/3 E* sqrt(R*) Un^1.5, "
     "Ks = 8 G* sqrt(R* Un)); mu, beta, eta act alike", {"linear", "hertz_mindlin"}},
    {"material.young_pa", field<kMaterial, &Material::young>(), gt(0), "Pa",
     "Young's modulus E of the grains (hertz_mindlin only)"},
    {"material.poisson", field<kMaterial, &Material::poisson>(), closed(0, 0.5), "",
     "Poisson ratio nu of the grains (hertz_mindlin only)"},
    {"wall.mu_deg", field<kWall, &WallMaterial::mu_deg>(), closed(0, 89), "deg",
     "wall friction angle (0: smooth walls)"},
    {"wall.rolling", field<kWall, &WallMaterial::rolling>(), any(), "",
     "rolling resistance at walls"},
    {"sample.count", field<kSample, &SampleConfig::count>(), closed(10, 5000000), "",
     "number of spheres"},
    {"sample.porosity", field<kSample, &SampleConfig::porosity>(), open(0.3, 0.6), "",
     "target porosity after radius expansion"},
    {"sample.r_min", field<kSample, &SampleConfig::r_min>(), gt(0), "m",
     "smallest radius"},
    {"sample.r_max", field<kSample, &SampleConfig::r_max>(), gt(0), "m",
     "largest radius (> r_min)"},
    {"sample.weibull_shape", field<kSample, &SampleConfig::weibull_shape>(), gt(0), "",
     "shape k of the truncated Weibull radii"},
    {"sample.weibull_scale", field<kSample, &SampleConfig::weibull_scale>(), gt(0), "m",
     "scale lambda of the truncated Weibull radii"},
    // Seeds above INT64_MAX cannot be written as TOML integers; validate_config rejects them.
    {"sample.seed", field<kSample, &SampleConfig::seed>(), ge(0), "",
     "random seed of the sample generation"},
    {"sample.size_m", size_m, gt(0), "m",
     "prism [x, y, z], axial along y"},
    {"sample.packing_file", field<kSample, &SampleConfig::packing_file>(), any(), "",
     "start from this packing instead of generating (relative: to this file)"},
    {"test.sigma3_kpa", sigma3_kpa, gt(0), "kPa",
     "confining pressure"},
    {"test.axial_strain_max", field<kTest, &TestConfig::axial_strain_max>(), open_closed(0, 0.5), "",
     "axial strain at which shearing stops"},
    {"test.stop_past_peak", field<kTest, &TestConfig::stop_past_peak>(), any(), "",
     "end the shear once the peak and the steepest dilatancy are behind (phi, psi as at "
     "axial_strain_max, in fewer steps; E and nu unchanged)"},
    {"test.inertial_number", field<kTest, &TestConfig::inertial_number>(), open_closed(0, 0.1), "",
     "I = rate d50 sqrt(rho/sigma3), sets the strain rate"},
    {"test.strain_rate_per_s", field<kTest, &TestConfig::strain_rate>(), ge(0), "1/s",
     "axial strain rate (0: from the inertial number)"},
    {"test.record_interval", field<kTest, &TestConfig::record_interval>(), gt(0), "",
     "axial strain between curve points"},
    {"test.snapshot_interval", field<kTest, &TestConfig::snapshot_interval>(), ge(0), "",
     "axial strain between full snapshots (0: none)"},
    {"test.small_strain", field<kTest, &TestConfig::small_strain>(), open(0, 0.05), "",
     "upper end of the E and nu fit range of test.modulus_window = \"small_strain\""},
    {"test.modulus_window", modulus_window_rule, any(), "",
     "points E and nu are fitted over: \"elastic\" (q from modulus_q_from to modulus_q_to "
     "of q_ref, the largest q up to eps1 = 1 %, not past the epsv turning point) or \"small_strain\" (eps1 <= small_strain, "
     "the default)", {"elastic", "small_strain"}},
    {"test.modulus_q_from", field<kTest, &TestConfig::modulus_q_from>(), closed_open(0, 0.5), "",
     "elastic window: starts at this fraction of q_ref (the start-up transient before it)"},
    {"test.modulus_q_to", field<kTest, &TestConfig::modulus_q_to>(), open_closed(0, 1), "",
     "elastic window: ends at this fraction of q_ref (> modulus_q_from)"},
    {"test.stress_tolerance", field<kTest, &TestConfig::stress_tolerance>(), gt(0), "",
     "isotropic stage: |sigma - sigma3| / sigma3"},
    {"test.compaction_mu_deg", field<kTest, &TestConfig::compaction_mu_deg>(), closed(-1, 89), "deg",
     "friction during isotropic compression, material.mu_deg restored for shear (< 0: material.mu_deg throughout)"},
    {"test.unbalanced_tolerance", field<kTest, &TestConfig::unbalanced_tolerance>(), gt(0), "",
     "isotropic stage: unbalanced force ratio"},
    {"test.dt_safety", field<kTest, &TestConfig::dt_safety>(), open_closed(0, 1), "",
     "time step / critical time step"},
    {"test.dt_s", field<kTest, &TestConfig::dt>(), ge(0), "s",
     "fixed time step (0: dt_safety x critical time step)"},
    {"test.servo_gain", field<kTest, &TestConfig::servo_gain>(), open_closed(0, 1), "",
     "fraction of the wall stress error corrected per step"},
    {"test.max_isotropic_steps", field<kTest, &TestConfig::max_isotropic_steps>(), ge(1), "steps",
     "give up isotropic compression after"},
    // Upper bound: the field is an int (the message shows ">= 0").
    {"test.threads", field<kTest, &TestConfig::threads>(), closed(0, INT_MAX), "",
     "engine threads (0: all cores)"},
  };
  // clang-format on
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
  // A string key takes the text as written even when it also reads as TOML (pack=1e3).
  if (is_toml && s->kind == Kind::String && !parsed.get("v")->is_string()) is_toml = false;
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
  if (!(cfg.test.modulus_q_to > cfg.test.modulus_q_from))
    throw ConfigError(
        "test.modulus_q_to = " + format_number(cfg.test.modulus_q_to) +
        ": must be > test.modulus_q_from = " + format_number(cfg.test.modulus_q_from));
}

std::string config_key_help(const std::string& key) {
  const KeySpec* s = find_spec(key);
  if (!s) return {};
  std::string help = s->doc;
  if (s->kind != Kind::Boolean && !(s->kind == Kind::String && s->choices.empty()))
    help += "; " + range_text(*s);
  else if (*s->unit)
    help += std::string(" (") + s->unit + ")";
  return help;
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
    out += line + "  # " + config_key_help(s.key) + "\n";
  }
  return out;
}

}  // namespace triax
