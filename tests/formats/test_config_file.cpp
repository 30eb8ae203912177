// TOML configs: defaults, exact round trip, every kind of error message, --set overrides,
// and the two shipped configs.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "app/formats/config_file.hpp"

namespace triax {
namespace {

namespace fs = std::filesystem;

// Bitwise-exact comparison of every field (round trips must not lose a single ulp).
void expect_same(const TriaxConfig& a, const TriaxConfig& b) {
  EXPECT_EQ(a.material.kn, b.material.kn);
  EXPECT_EQ(a.material.alpha, b.material.alpha);
  EXPECT_EQ(a.material.mu_deg, b.material.mu_deg);
  EXPECT_EQ(a.material.beta, b.material.beta);
  EXPECT_EQ(a.material.eta, b.material.eta);
  EXPECT_EQ(a.material.density, b.material.density);
  EXPECT_EQ(a.material.damping, b.material.damping);
  EXPECT_EQ(a.material.stiffness_reading, b.material.stiffness_reading);
  EXPECT_EQ(a.material.contact_law, b.material.contact_law);
  EXPECT_EQ(a.material.young, b.material.young);
  EXPECT_EQ(a.material.poisson, b.material.poisson);
  EXPECT_EQ(a.wall.mu_deg, b.wall.mu_deg);
  EXPECT_EQ(a.wall.rolling, b.wall.rolling);
  EXPECT_EQ(a.sample.count, b.sample.count);
  EXPECT_EQ(a.sample.porosity, b.sample.porosity);
  EXPECT_EQ(a.sample.r_min, b.sample.r_min);
  EXPECT_EQ(a.sample.r_max, b.sample.r_max);
  EXPECT_EQ(a.sample.weibull_shape, b.sample.weibull_shape);
  EXPECT_EQ(a.sample.weibull_scale, b.sample.weibull_scale);
  EXPECT_EQ(a.sample.seed, b.sample.seed);
  EXPECT_EQ(a.sample.size.x(), b.sample.size.x());
  EXPECT_EQ(a.sample.size.y(), b.sample.size.y());
  EXPECT_EQ(a.sample.size.z(), b.sample.size.z());
  EXPECT_EQ(a.sample.packing_file, b.sample.packing_file);
  EXPECT_EQ(a.test.sigma3, b.test.sigma3);
  EXPECT_EQ(a.test.axial_strain_max, b.test.axial_strain_max);
  EXPECT_EQ(a.test.stop_past_peak, b.test.stop_past_peak);
  EXPECT_EQ(a.test.inertial_number, b.test.inertial_number);
  EXPECT_EQ(a.test.strain_rate, b.test.strain_rate);
  EXPECT_EQ(a.test.record_interval, b.test.record_interval);
  EXPECT_EQ(a.test.snapshot_interval, b.test.snapshot_interval);
  EXPECT_EQ(a.test.small_strain, b.test.small_strain);
  EXPECT_EQ(a.test.modulus_rule, b.test.modulus_rule);
  EXPECT_EQ(a.test.modulus_q_from, b.test.modulus_q_from);
  EXPECT_EQ(a.test.modulus_q_to, b.test.modulus_q_to);
  EXPECT_EQ(a.test.stress_tolerance, b.test.stress_tolerance);
  EXPECT_EQ(a.test.unbalanced_tolerance, b.test.unbalanced_tolerance);
  EXPECT_EQ(a.test.compaction_mu_deg, b.test.compaction_mu_deg);
  EXPECT_EQ(a.test.dt_safety, b.test.dt_safety);
  EXPECT_EQ(a.test.dt, b.test.dt);
  EXPECT_EQ(a.test.servo_gain, b.test.servo_gain);
  EXPECT_EQ(a.test.max_isotropic_steps, b.test.max_isotropic_steps);
  EXPECT_EQ(a.test.threads, b.test.threads);
}

// The ConfigError message of parsing `text` (fails the test when nothing is thrown).
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_config(text, "labenne.toml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return {};
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

TEST(ConfigFile, EmptyTextGivesTheDefaults) {
  expect_same(parse_config("", "empty.toml"), TriaxConfig{});
  expect_same(parse_config("[material]\n[sample]\n", "sections.toml"), TriaxConfig{});
}

TEST(ConfigFile, ReadsEveryKindOfValue) {
  const TriaxConfig c = parse_config(R"(
[material]
kn_pa = 1.5e9
alpha = 0.5
stiffness_reading = "full"
[wall]
mu_deg = 10
rolling = true
[sample]
count = 2000
seed = 42
size_m = [1, 2.5, 1]
packing_file = "/abs/pack.txt"
[test]
sigma3_kpa = 250
threads = 3
)",
                                     "kinds.toml");
  EXPECT_EQ(c.material.kn, 1.5e9);
  EXPECT_EQ(c.material.alpha, 0.5);
  EXPECT_EQ(c.material.stiffness_reading, StiffnessReading::Full);
  EXPECT_EQ(c.wall.mu_deg, 10.0);  // an integer is accepted as a number
  EXPECT_TRUE(c.wall.rolling);
  EXPECT_EQ(c.sample.count, 2000);
  EXPECT_EQ(c.sample.seed, 42u);
  EXPECT_EQ(c.sample.size, Vec3(1, 2.5, 1));
  EXPECT_EQ(c.sample.packing_file, "/abs/pack.txt");
  EXPECT_EQ(c.test.sigma3, 250e3);  // kPa in the file, Pa inside
  EXPECT_EQ(c.test.threads, 3);
  EXPECT_EQ(c.material.mu_deg, TriaxConfig{}.material.mu_deg);  // untouched: default
}

TEST(ConfigFile, ToTomlWritesEveryKey) {
  const std::string text = to_toml(TriaxConfig{});
  for (const std::string& key : config_keys()) {
    const auto dot = key.find('.');
    // Appends, not "[" + ...: GCC 12 gives a false -Wrestrict on the latter.
    std::string section("[");
    section.append(key, 0, dot).append("]");
    std::string line("\n");
    line.append(key, dot + 1).append(" = ");
    const auto sec_pos = text.find(section);
    ASSERT_NE(sec_pos, std::string::npos) << section;
    EXPECT_NE(text.find(line, sec_pos), std::string::npos) << key;
  }
  EXPECT_EQ(config_keys().size(), 41u);  // 11 material, 2 wall, 9 sample, 19 test
}

// Tripwire: every field of TriaxConfig must have a key (to_toml writes every key, and
// results.h5 stores the config as TOML). A field added in engine/ changes these sizes
// (x86-64, libstdc++); then add its key to the table in app/formats/config_file.cpp and
// update the numbers here.
TEST(ConfigFile, EveryConfigFieldHasAKey) {
  EXPECT_EQ(sizeof(Material), 80u) << "new Material field? add a material.* key";
  EXPECT_EQ(sizeof(WallMaterial), 16u) << "new WallMaterial field? add a wall.* key";
  EXPECT_EQ(sizeof(SampleConfig), 80u + sizeof(std::string)) << "new SampleConfig field?";
  EXPECT_EQ(sizeof(TestConfig), 152u) << "new TestConfig field? add a test.* key";
}

TEST(ConfigFile, RoundTripOfDefaultsIsExact) {
  const TriaxConfig c{};
  expect_same(parse_config(to_toml(c), "roundtrip.toml"), c);
}

TEST(ConfigFile, RoundTripOfAwkwardValuesIsExact) {
  TriaxConfig c;
  c.material.kn = 1.0 / 3.0 * 1e9;
  c.material.alpha = 0.1 + 0.2;  // 0.30000000000000004
  c.material.mu_deg = 88.999999999999;
  c.material.damping = std::nextafter(1.0, 0.0);
  c.material.stiffness_reading = StiffnessReading::Full;
  c.wall.rolling = true;
  c.wall.mu_deg = 1e-300;
  c.sample.count = 5000000;
  c.sample.porosity = 0.3 + 1e-15;
  c.sample.seed = 9223372036854775807ull;
  c.sample.size = Vec3(1.05, 2.1, 1e-7);
  c.sample.packing_file = "dir with \"quotes\"\\and\ttab/pack.txt";
  c.test.sigma3 = 123.456789 * 1e3;
  c.test.strain_rate = 12345678901234567890.0;  // shortest text has no '.' or exponent
  c.test.threads = 7;
  c.test.max_isotropic_steps = 1;
  c.test.compaction_mu_deg = 0.1 + 0.7;
  c.test.stop_past_peak = true;
  c.test.dt = 1.2345678901234567e-5;
  const TriaxConfig back = parse_config(to_toml(c), "awkward.toml");
  expect_same(back, c);
}

TEST(ConfigFile, SigmaInKpaRoundTripsBitForBit) {
  // Any sigma3 that came from a kPa number (config file, --set, a GUI field in kPa) must
  // survive to_toml -> parse_config exactly, whatever its digits.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> kpa(1e-3, 1e5);
  for (int i = 0; i < 5000; ++i) {
    TriaxConfig c;
    c.test.sigma3 = kpa(rng) * 1e3;
    const TriaxConfig back = parse_config(to_toml(c), "sigma.toml");
    ASSERT_EQ(back.test.sigma3, c.test.sigma3) << i;
  }
}

TEST(ConfigFile, UnknownKeySuggestsTheNearestOne) {
  EXPECT_EQ(error_of("[material]\nkn = 5\n"),
            "unknown key 'material.kn' in labenne.toml; did you mean 'material.kn_pa'?");
  EXPECT_EQ(error_of("[materail]\nmu_deg = 5\n"),
            "unknown key 'materail.mu_deg' in labenne.toml; did you mean 'material.mu_deg'?");
  EXPECT_EQ(error_of("[test]\nsigma3 = 100\n"),
            "unknown key 'test.sigma3' in labenne.toml; did you mean 'test.sigma3_kpa'?");
  // A key without its section still finds it.
  EXPECT_EQ(error_of("porosity = 0.4\n"),
            "unknown key 'porosity' in labenne.toml; did you mean 'sample.porosity'?");
  // Nested tables are not part of the format.
  EXPECT_TRUE(starts_with(error_of("[sample.extra]\nx = 1\n"),
                          "unknown key 'sample.extra' in labenne.toml"));
}

TEST(ConfigFile, FirstProblemInFileOrderIsReported) {
  // toml++ sorts keys; the message must still be about the first line of the file.
  EXPECT_TRUE(starts_with(error_of("[test]\nzzz = 1\naaa = 2\n"), "unknown key 'test.zzz'"));
}

TEST(ConfigFile, WrongTypeNamesKeyExpectedAndGot) {
  const std::string e = error_of("[test]\nsigma3_kpa = \"abc\"\n");
  EXPECT_TRUE(starts_with(e, "test.sigma3_kpa: expected a number, got string \"abc\"")) << e;
  EXPECT_NE(e.find("labenne.toml, line 2"), std::string::npos) << e;
  EXPECT_TRUE(starts_with(error_of("[sample]\ncount = 1.5\n"),
                          "sample.count: expected an integer, got float 1.5"));
  EXPECT_TRUE(starts_with(error_of("[wall]\nrolling = 1\n"),
                          "wall.rolling: expected a boolean (true or false), got integer 1"));
  EXPECT_TRUE(starts_with(error_of("[sample]\nsize_m = [1, 2]\n"),
                          "sample.size_m: expected an array of 3 numbers"));
  EXPECT_TRUE(starts_with(error_of("[sample]\nsize_m = [1, \"2\", 3]\n"),
                          "sample.size_m: expected an array of 3 numbers"));
  EXPECT_TRUE(starts_with(error_of("[material]\nstiffness_reading = 2\n"),
                          "material.stiffness_reading: expected a string, got integer 2"));
  EXPECT_TRUE(starts_with(error_of("material = 5\n"), "material: expected a table [material]"));
}

TEST(ConfigFile, IntegerWrittenAsWholeFloatIsAccepted) {
  EXPECT_EQ(parse_config("[sample]\ncount = 1e4\n", "f.toml").sample.count, 10000);
}

TEST(ConfigFile, OutOfRangeNamesKeyValueAndRange) {
  EXPECT_TRUE(
      starts_with(error_of("[material]\nkn_pa = -5\n"), "material.kn_pa = -5: must be > 0 (Pa)"));
  EXPECT_TRUE(starts_with(error_of("[material]\nmu_deg = 90\n"),
                          "material.mu_deg = 90: must be in [0, 89] (deg)"));
  EXPECT_TRUE(starts_with(error_of("[material]\ndamping = 1\n"),
                          "material.damping = 1: must be in [0, 1)"));
  EXPECT_TRUE(starts_with(error_of("[material]\nstiffness_reading = \"half\"\n"),
                          "material.stiffness_reading = \"half\": must be \"paper\" or \"full\""));
  EXPECT_TRUE(
      starts_with(error_of("[sample]\ncount = 5\n"), "sample.count = 5: must be in [10, 5000000]"));
  EXPECT_TRUE(starts_with(error_of("[sample]\nseed = -1\n"), "sample.seed = -1: must be >= 0"));
  EXPECT_TRUE(starts_with(error_of("[sample]\nsize_m = [2, -4, 2]\n"),
                          "sample.size_m = [2, -4, 2]: each entry must be > 0 (m)"));
  EXPECT_TRUE(
      starts_with(error_of("[test]\nsigma3_kpa = 0\n"), "test.sigma3_kpa = 0: must be > 0 (kPa)"));
  EXPECT_TRUE(starts_with(error_of("[test]\naxial_strain_max = 0.6\n"),
                          "test.axial_strain_max = 0.6: must be in (0, 0.5]"));
  EXPECT_TRUE(starts_with(error_of("[test]\nthreads = -2\n"), "test.threads = -2: must be >= 0"));
  EXPECT_TRUE(
      starts_with(error_of("[test]\nthreads = 99999999999\n"), "test.threads = 99999999999"));
  EXPECT_TRUE(starts_with(error_of("[test]\nmax_isotropic_steps = 0\n"),
                          "test.max_isotropic_steps = 0: must be >= 1 (steps)"));
  EXPECT_TRUE(starts_with(error_of("[material]\nkn_pa = nan\n"), "material.kn_pa = nan"));
  EXPECT_TRUE(starts_with(error_of("[material]\nkn_pa = inf\n"), "material.kn_pa = inf"));
}

TEST(ConfigFile, PorosityMustBeInsideOpenInterval) {
  for (const char* bad : {"0.3", "0.6", "0.25", "0.7"}) {
    const std::string e = error_of(std::string("[sample]\nporosity = ") + bad + "\n");
    EXPECT_EQ(e, std::string("sample.porosity = ") + bad + ": must be in (0.3, 0.6)");
  }
  EXPECT_EQ(parse_config("[sample]\nporosity = 0.31\n", "ok.toml").sample.porosity, 0.31);
}

TEST(ConfigFile, RMinMustBeBelowRMax) {
  EXPECT_EQ(error_of("[sample]\nr_min = 0.2\n"),
            "sample.r_max = 0.175: must be > sample.r_min = 0.2 (m)");
  EXPECT_EQ(error_of("[sample]\nr_min = 0.1\nr_max = 0.1\n"),
            "sample.r_max = 0.1: must be > sample.r_min = 0.1 (m)");
  // Checked after all keys are read: raising both together is fine.
  const TriaxConfig c = parse_config("[sample]\nr_min = 0.2\nr_max = 0.4\n", "ok.toml");
  EXPECT_EQ(c.sample.r_max, 0.4);
}

TEST(ConfigFile, ModulusWindowRuleAndFractions) {
  const TriaxConfig d = parse_config("", "ok.toml");
  EXPECT_EQ(d.test.modulus_rule, ModulusRule::SmallStrain);  // the default, for now
  const TriaxConfig c = parse_config(
      "[test]\nmodulus_window = \"elastic\"\nmodulus_q_from = 0\nmodulus_q_to = 0.5\n", "ok.toml");
  EXPECT_EQ(c.test.modulus_rule, ModulusRule::Elastic);
  EXPECT_EQ(c.test.modulus_q_from, 0.0);
  EXPECT_EQ(c.test.modulus_q_to, 0.5);
  const ModulusWindow w = modulus_window(c.test);
  EXPECT_EQ(w.rule, ModulusRule::Elastic);
  EXPECT_EQ(w.small_strain, c.test.small_strain);
  EXPECT_EQ(w.q_to, 0.5);
  // Round trip through the written TOML keeps the rule.
  EXPECT_EQ(parse_config(to_toml(c), "rt.toml").test.modulus_rule, ModulusRule::Elastic);
  EXPECT_EQ(error_of("[test]\nmodulus_window = \"linear\"\n"),
            "test.modulus_window = \"linear\": must be \"elastic\" or \"small_strain\"");
  EXPECT_EQ(error_of("[test]\nmodulus_q_from = 0.5\n"),
            "test.modulus_q_from = 0.5: must be in [0, 0.5)");
  EXPECT_EQ(error_of("[test]\nmodulus_q_to = 0\n"), "test.modulus_q_to = 0: must be in (0, 1]");
  EXPECT_EQ(error_of("[test]\nmodulus_q_from = 0.3\nmodulus_q_to = 0.2\n"),
            "test.modulus_q_to = 0.2: must be > test.modulus_q_from = 0.3");
}

TEST(ConfigFile, MalformedTomlNamesFileAndLine) {
  const std::string e = error_of("[material]\nkn_pa = 1\nalpha = = 2\n");
  EXPECT_TRUE(starts_with(e, "malformed TOML in labenne.toml at line 3")) << e;
  EXPECT_TRUE(starts_with(error_of("[material]\nkn_pa = 1\nkn_pa = 2\n"),
                          "malformed TOML in labenne.toml at line 3"));
}

TEST(ConfigFile, OverridesApplyOverTheFile) {
  const TriaxConfig c =
      parse_config("[material]\nmu_deg = 35\n", "f.toml",
                   {"material.mu_deg=25", "material.stiffness_reading=full",
                    "test.sigma3_kpa = 200", "wall.rolling=true", "sample.size_m=[1, 2, 1]",
                    "sample.count=1e4", "sample.packing_file=pack.txt"});
  EXPECT_EQ(c.material.mu_deg, 25.0);
  EXPECT_EQ(c.material.stiffness_reading, StiffnessReading::Full);
  EXPECT_EQ(c.test.sigma3, 200e3);
  EXPECT_TRUE(c.wall.rolling);
  EXPECT_EQ(c.sample.size, Vec3(1, 2, 1));
  EXPECT_EQ(c.sample.count, 10000);
  EXPECT_EQ(c.sample.packing_file, "pack.txt");  // overrides are not relative to the file
  // Quoted strings work too, and the last override wins.
  const TriaxConfig d = parse_config(
      "", "f.toml", {"material.stiffness_reading=\"full\"", "material.stiffness_reading=paper"});
  EXPECT_EQ(d.material.stiffness_reading, StiffnessReading::Paper);
  // String keys take bare text even where it would read as another TOML type.
  EXPECT_EQ(parse_config("", "f.toml", {"sample.packing_file=1e3"}).sample.packing_file, "1e3");
  EXPECT_EQ(parse_config("", "f.toml", {"sample.packing_file=a=b.txt"}).sample.packing_file,
            "a=b.txt");
}

TEST(ConfigFile, BadOverridesAreConfigErrors) {
  EXPECT_EQ(error_of("", {"material.kn=5"}),
            "unknown key 'material.kn' in --set material.kn=5; did you mean 'material.kn_pa'?");
  EXPECT_TRUE(starts_with(error_of("", {"test.sigma3_kpa=abc"}),
                          "test.sigma3_kpa: expected a number, got string \"abc\""));
  EXPECT_TRUE(
      starts_with(error_of("", {"material.kn_pa=-5"}), "material.kn_pa = -5: must be > 0 (Pa)"));
  EXPECT_TRUE(starts_with(error_of("", {"material.mu_deg"}), "--set material.mu_deg: expected"));
  EXPECT_TRUE(starts_with(error_of("", {"sample.porosity=0.7"}),
                          "sample.porosity = 0.7: must be in (0.3, 0.6)"));
}

TEST(ConfigFile, ValidateChecksAStructDirectly) {
  EXPECT_NO_THROW(validate_config(TriaxConfig{}));
  TriaxConfig c;
  c.material.kn = -5;
  try {
    validate_config(c);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "material.kn_pa = -5: must be > 0 (Pa)");
  }
  c = TriaxConfig{};
  c.test.sigma3 = -1e3;
  EXPECT_THROW(validate_config(c), ConfigError);
  c = TriaxConfig{};
  c.sample.seed = ~uint64_t{0};  // not writable as a TOML integer
  EXPECT_THROW(validate_config(c), ConfigError);
}

TEST(ConfigFile, EntriesFollowKeysOrderAndUnits) {
  TriaxConfig c;
  c.test.sigma3 = 300e3;
  const auto entries = config_entries(c);
  const auto keys = config_keys();
  ASSERT_EQ(entries.size(), keys.size());
  for (size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(entries[i].key, keys[i]);
  for (const auto& e : entries) {
    if (e.key == "test.sigma3_kpa") {
      EXPECT_EQ(std::get<double>(e.value), 300.0);
    }
    if (e.key == "sample.count") {
      EXPECT_EQ(std::get<int64_t>(e.value), c.sample.count);
    }
    if (e.key == "material.stiffness_reading") {
      EXPECT_EQ(std::get<std::string>(e.value), "paper");
    }
  }
}

class ConfigFileOnDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("triax_cfg_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(ConfigFileOnDisk, RelativePackingFileIsResolvedAgainstTheConfigDir) {
  const std::string path = write("a.toml", "[sample]\npacking_file = \"data/pack.txt\"\n");
  EXPECT_EQ(load_config_file(path).sample.packing_file, (dir_ / "data/pack.txt").string());
  const std::string abs = write("b.toml", "[sample]\npacking_file = \"/srv/pack.txt\"\n");
  EXPECT_EQ(load_config_file(abs).sample.packing_file, "/srv/pack.txt");
  // Overrides with load_config_file, and errors name the file as given.
  EXPECT_EQ(load_config_file(path, {"material.mu_deg=20"}).material.mu_deg, 20.0);
  const std::string bad = write("bad.toml", "[material]\nkn = 1\n");
  try {
    load_config_file(bad);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown key 'material.kn' in " + bad + "; did you mean 'material.kn_pa'?");
  }
}

TEST_F(ConfigFileOnDisk, MissingFileIsAConfigError) {
  const std::string missing = (dir_ / "nope.toml").string();
  try {
    load_config_file(missing);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
}

// Mean sphere volume of the truncated Weibull radius distribution (trapezoid rule).
double mean_sphere_volume(const SampleConfig& s) {
  const int n = 200000;
  const double h = (s.r_max - s.r_min) / n;
  double z = 0, m3 = 0;
  for (int i = 0; i <= n; ++i) {
    const double r = s.r_min + i * h, w = (i == 0 || i == n) ? 0.5 : 1.0;
    const double x = r / s.weibull_scale;
    const double pdf = s.weibull_shape / s.weibull_scale * std::pow(x, s.weibull_shape - 1) *
                       std::exp(-std::pow(x, s.weibull_shape));
    z += w * pdf;
    m3 += w * pdf * r * r * r;
  }
  return 4.0 / 3.0 * M_PI * m3 / z;
}

// The shipped configs load, hold the paper's values, and quick.toml is a smaller box of the
// same grains.
TEST(AssetConfigs, LabenneHoldsThePapersTable2) {
  const TriaxConfig c = load_config_file(TRIAX_SOURCE_DIR "/assets/configs/labenne.toml");
  EXPECT_EQ(c.material.kn, 9.6e8);
  EXPECT_EQ(c.material.alpha, 0.04);
  EXPECT_EQ(c.material.mu_deg, 30.0);
  EXPECT_EQ(c.material.beta, 0.12);
  EXPECT_EQ(c.material.eta, 1.0);
  EXPECT_EQ(c.material.density, 2650.0);
  EXPECT_EQ(c.material.stiffness_reading, StiffnessReading::Paper);
  EXPECT_EQ(c.wall.mu_deg, 0.0);
  EXPECT_EQ(c.sample.count, 10648);
  EXPECT_EQ(c.sample.porosity, 0.40);
  EXPECT_EQ(c.sample.r_min, 0.043);
  EXPECT_EQ(c.sample.r_max, 0.175);
  EXPECT_EQ(c.sample.size, Vec3(2, 4, 2));
  EXPECT_EQ(c.test.sigma3, 100e3);
  EXPECT_EQ(c.test.axial_strain_max, 0.15);
  EXPECT_EQ(c.test.inertial_number, 1e-3);
  expect_same(parse_config(to_toml(c), "again.toml"), c);
}

TEST(AssetConfigs, QuickIsASmallerBoxOfTheSameSand) {
  const TriaxConfig l = load_config_file(TRIAX_SOURCE_DIR "/assets/configs/labenne.toml");
  const TriaxConfig q = load_config_file(TRIAX_SOURCE_DIR "/assets/configs/quick.toml");
  EXPECT_GE(q.sample.count, 1400);
  EXPECT_LE(q.sample.count, 1600);
  EXPECT_EQ(q.material.kn, l.material.kn);
  EXPECT_EQ(q.material.alpha, l.material.alpha);
  EXPECT_EQ(q.material.mu_deg, l.material.mu_deg);
  EXPECT_EQ(q.material.beta, l.material.beta);
  EXPECT_EQ(q.material.eta, l.material.eta);
  EXPECT_EQ(q.sample.r_max / q.sample.r_min, l.sample.r_max / l.sample.r_min);
  EXPECT_EQ(q.sample.porosity, l.sample.porosity);
  EXPECT_EQ(q.test.snapshot_interval, 0.01);
  EXPECT_EQ(q.test.axial_strain_max, 0.10);
  EXPECT_EQ(q.sample.weibull_shape, l.sample.weibull_shape);
  EXPECT_EQ(q.sample.weibull_scale, l.sample.weibull_scale);
  // Slenderness 2, and the drawn spheres fill the box at the target porosity within 1 %.
  EXPECT_NEAR(q.sample.size.y() / q.sample.size.x(), 2.0, 1e-12);
  EXPECT_EQ(q.sample.size.x(), q.sample.size.z());
  const double needed = q.sample.count * mean_sphere_volume(q.sample) / (1 - q.sample.porosity);
  EXPECT_NEAR(needed / q.sample.size.prod(), 1.0, 0.01);
}

TEST(ConfigFile, ContactLawKeysParseValidateAndRoundTrip) {
  const TriaxConfig c = parse_config(
      "[material]\ncontact_law = \"hertz_mindlin\"\nyoung_pa = 5.5e10\npoisson = 0.2\n", "hm.toml");
  EXPECT_EQ(c.material.contact_law, ContactLaw::HertzMindlin);
  EXPECT_EQ(c.material.young, 5.5e10);
  EXPECT_EQ(c.material.poisson, 0.2);
  expect_same(parse_config(to_toml(c), "again.toml"), c);
  EXPECT_EQ(TriaxConfig{}.material.contact_law, ContactLaw::Linear);  // the paper's law
  EXPECT_EQ(parse_config("", "x", {"material.contact_law=linear"}).material.contact_law,
            ContactLaw::Linear);
  EXPECT_EQ(error_of("[material]\ncontact_law = \"hertz\"\n"),
            "material.contact_law = \"hertz\": must be \"linear\" or \"hertz_mindlin\"");
  EXPECT_EQ(error_of("[material]\nyoung_pa = 0\n"), "material.young_pa = 0: must be > 0 (Pa)");
  EXPECT_EQ(error_of("", {"material.poisson=0.6"}), "material.poisson = 0.6: must be in [0, 0.5]");
  EXPECT_EQ(error_of("", {"material.poisson=-0.1"}),
            "material.poisson = -0.1: must be in [0, 0.5]");
  // The keys say which law uses them.
  EXPECT_NE(config_key_help("material.alpha").find("unused by hertz_mindlin"), std::string::npos);
  EXPECT_NE(config_key_help("material.young_pa").find("hertz_mindlin only"), std::string::npos);
  EXPECT_EQ(config_key_help("material.nope"), "");
}

TEST(AssetConfigs, LabenneHertzIsLabenneWithTheHertzMindlinLaw) {
  const TriaxConfig l = load_config_file(TRIAX_SOURCE_DIR "/assets/configs/labenne.toml");
  const TriaxConfig h = load_config_file(TRIAX_SOURCE_DIR "/assets/configs/labenne_hertz.toml");
  EXPECT_EQ(h.material.contact_law, ContactLaw::HertzMindlin);
  EXPECT_GT(h.material.young, 1e9);
  EXPECT_LT(h.material.young, 1e12);
  EXPECT_EQ(h.material.mu_deg, l.material.mu_deg);
  // The same rolling stiffness relative to the normal one as Table 2: beta alpha = beta'
  // Ks/Kn with Mindlin's Ks/Kn = 2(1 - nu)/(2 - nu).
  const double nu = h.material.poisson;
  EXPECT_NEAR(h.material.beta, l.material.beta * l.material.alpha / (2 * (1 - nu) / (2 - nu)),
              1e-12);
  EXPECT_EQ(h.material.eta, l.material.eta);
  EXPECT_EQ(h.material.damping, l.material.damping);
  EXPECT_EQ(h.sample.count, l.sample.count);
  EXPECT_EQ(h.sample.seed, l.sample.seed);
  EXPECT_EQ(h.sample.size, l.sample.size);
  EXPECT_EQ(h.test.axial_strain_max, l.test.axial_strain_max);
  EXPECT_EQ(h.test.inertial_number, l.test.inertial_number);
  expect_same(parse_config(to_toml(h), "again.toml"), h);
}

}  // namespace
}  // namespace triax
