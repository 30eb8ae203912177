// results.h5 round trips (curve, snapshots, summary, fabric, config), a killed writer keeping
// its curve, readable names in h5dump, and the CSV / JSON side files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "app/formats/config_file.hpp"
#include "app/formats/results_file.hpp"
#include "engine/state_hash.hpp"

namespace triax {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class ResultsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ =
        fs::temp_directory_path() / ("triax_h5_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

CurvePoint make_point(int i) {
  CurvePoint p;
  p.step = 1000 * i + 7;
  p.time = 0.001 * i + 1.0 / 3.0;
  p.eps1 = 1e-3 * i;
  p.epsv = -2e-4 * i + 1e-5;
  p.eps3 = 0.5 * (p.epsv - p.eps1);
  p.sigma1 = 100e3 + 1234.5 * i;
  p.sigma3 = 100e3 - 0.25 * i;
  p.q = p.sigma1 - p.sigma3;
  p.p = (p.sigma1 + 2 * p.sigma3) / 3;
  p.porosity = 0.4 - 1e-4 * i;
  p.coordination = 4.5 + 0.01 * i;
  p.unbalanced = 1e-3 / (i + 1);
  p.sliding_fraction = 0.01 * i;
  p.rolling_fraction = 0.002 * i;
  return p;
}

void expect_same(const CurvePoint& a, const CurvePoint& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.eps1, b.eps1);
  EXPECT_EQ(a.epsv, b.epsv);
  EXPECT_EQ(a.eps3, b.eps3);
  EXPECT_EQ(a.sigma1, b.sigma1);
  EXPECT_EQ(a.sigma3, b.sigma3);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.p, b.p);
  EXPECT_EQ(a.porosity, b.porosity);
  EXPECT_EQ(a.coordination, b.coordination);
  EXPECT_EQ(a.unbalanced, b.unbalanced);
  EXPECT_EQ(a.sliding_fraction, b.sliding_fraction);
  EXPECT_EQ(a.rolling_fraction, b.rolling_fraction);
}

Snapshot make_snapshot(size_t n, size_t nc, int seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Snapshot s;
  s.step = 123456 + seed;
  s.time = 1.25 + seed;
  for (size_t i = 0; i < n; ++i) {
    s.positions.emplace_back(u(rng), u(rng), u(rng));
    s.radii.push_back(0.05 + 0.01 * std::fabs(u(rng)));
    s.orientations.push_back(Quat(u(rng), u(rng), u(rng), u(rng)).normalized());
    s.velocities.emplace_back(u(rng), u(rng), u(rng));
    s.angular_velocities.emplace_back(u(rng), u(rng), u(rng));
  }
  for (size_t k = 0; k < nc; ++k) {
    SnapshotContact c;
    c.a = static_cast<uint32_t>(k);
    c.b = static_cast<uint32_t>(4000000000u - k);  // above INT32_MAX: must stay unsigned
    c.normal = Vec3(u(rng), u(rng), u(rng)).normalized();
    c.fn = 1000 * std::fabs(u(rng));
    c.ft = Vec3(u(rng), u(rng), u(rng));
    c.moment = Vec3(u(rng), u(rng), u(rng));
    c.rolling_ratio = std::fabs(u(rng));
    c.sliding = k % 2 == 1;
    s.contacts.push_back(c);
  }
  for (int w = 0; w < 6; ++w)
    s.walls[w] = {w / 2, w % 2, 0.5 * w - 1, 1e4 * (w + 1) + u(rng), 1e5 + 10.0 * w};
  s.observables = {1.5e-3, 2e-4, 4.75, static_cast<int64_t>(nc), 3, 2};
  s.test = {"shear", 0.0123, -0.004, 250e3, 100e3, 150e3};
  return s;
}

void expect_same(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  ASSERT_EQ(a.radii.size(), b.radii.size());
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.orientations.size(), b.orientations.size());
  ASSERT_EQ(a.velocities.size(), b.velocities.size());
  ASSERT_EQ(a.angular_velocities.size(), b.angular_velocities.size());
  for (size_t i = 0; i < a.radii.size(); ++i) {
    EXPECT_EQ(a.radii[i], b.radii[i]);
    EXPECT_EQ(a.positions[i], b.positions[i]);
    EXPECT_EQ(a.orientations[i].coeffs(), b.orientations[i].coeffs());
    EXPECT_EQ(a.velocities[i], b.velocities[i]);
    EXPECT_EQ(a.angular_velocities[i], b.angular_velocities[i]);
  }
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (size_t k = 0; k < a.contacts.size(); ++k) {
    const auto &x = a.contacts[k], &y = b.contacts[k];
    EXPECT_EQ(x.a, y.a);
    EXPECT_EQ(x.b, y.b);
    EXPECT_EQ(x.normal, y.normal);
    EXPECT_EQ(x.fn, y.fn);
    EXPECT_EQ(x.ft, y.ft);
    EXPECT_EQ(x.moment, y.moment);
    EXPECT_EQ(x.rolling_ratio, y.rolling_ratio);
    EXPECT_EQ(x.sliding, y.sliding);
  }
  for (int w = 0; w < 6; ++w) {
    EXPECT_EQ(a.walls[w].axis, b.walls[w].axis);
    EXPECT_EQ(a.walls[w].side, b.walls[w].side);
    EXPECT_EQ(a.walls[w].position, b.walls[w].position);
    EXPECT_EQ(a.walls[w].force, b.walls[w].force);
    EXPECT_EQ(a.walls[w].stress, b.walls[w].stress);
  }
  EXPECT_EQ(a.observables.kinetic_energy, b.observables.kinetic_energy);
  EXPECT_EQ(a.observables.unbalanced_ratio, b.observables.unbalanced_ratio);
  EXPECT_EQ(a.observables.coordination, b.observables.coordination);
  EXPECT_EQ(a.observables.contacts, b.observables.contacts);
  EXPECT_EQ(a.observables.sliding, b.observables.sliding);
  EXPECT_EQ(a.observables.rolling_plastic, b.observables.rolling_plastic);
  EXPECT_EQ(a.test.stage, b.test.stage);
  EXPECT_EQ(a.test.axial_strain, b.test.axial_strain);
  EXPECT_EQ(a.test.volumetric_strain, b.test.volumetric_strain);
  EXPECT_EQ(a.test.sigma1, b.test.sigma1);
  EXPECT_EQ(a.test.sigma3, b.test.sigma3);
  EXPECT_EQ(a.test.deviator, b.test.deviator);
}

Fabric make_fabric(double scale) {
  Fabric f;
  f.elevation = {"elevation (deg)", 0, 90, {}};
  f.azimuth = {"azimuth (deg)", 0, 180, {}};
  f.radius = {"radius (m)", 0.043, 0.175, {}};
  f.normal_force = {"fn / mean fn", 0, 5, {}};
  for (int i = 0; i < 18; ++i) {
    f.elevation.counts.push_back(scale * i);
    f.azimuth.counts.push_back(scale * (18 - i));
    f.radius.counts.push_back(scale * i * i);
    f.normal_force.counts.push_back(scale + i);
  }
  return f;
}

void expect_same(const Histogram& a, const Histogram& b) {
  EXPECT_EQ(a.quantity, b.quantity);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_EQ(a.counts, b.counts);
}

TestSummary make_summary() {
  TestSummary s;
  s.sigma3 = 100e3;
  s.macro.young_modulus = 95.8e6;
  s.macro.secant_modulus_1pct = 80.25e6;
  s.macro.poisson_ratio = 0.275;
  s.macro.peak_friction_deg = 35.7;
  s.macro.dilatancy_deg = kNaN;  // not reached: must stay NaN in HDF5 and null in JSON
  s.macro.peak_deviator = 287.5e3;
  s.macro.axial_strain_at_peak = 0.0412;
  s.macro.characteristic_strain = 0.011;
  s.macro.characteristic_epsv = 0.0021;
  s.initial_porosity = 0.3987;
  s.particles = 10648;
  s.steps = 1234567;
  s.wall_seconds = 321.5;
  s.status = "completed";
  return s;
}

TEST_F(ResultsFile, WriteReadRoundTrip) {
  TriaxConfig cfg;
  cfg.test.sigma3 = 200e3;
  cfg.material.mu_deg = 25;
  const std::string path = file("results.h5");
  const Snapshot s0 = make_snapshot(7, 5, 1);
  const Snapshot s1 = make_snapshot(9, 0, 2);  // no contacts yet
  const Snapshot s2 = make_snapshot(0, 0, 3);  // empty world
  {
    ResultsWriter w(path, cfg);
    EXPECT_EQ(w.path(), path);
    for (int i = 0; i < 600; ++i) w.append_curve(make_point(i));  // crosses chunk borders
    w.write_snapshot(s0);
    w.write_snapshot(s1);
    w.write_snapshot(s2);
    w.write_fabric("isotropic", make_fabric(1));
    w.write_fabric("final", make_fabric(2));
    w.write_fabric("final", make_fabric(3));  // rewritten, not duplicated
    w.write_summary(make_summary());
  }
  ResultsReader r(path);
  const auto curve = r.curve();
  ASSERT_EQ(curve.size(), 600u);
  for (int i = 0; i < 600; ++i) expect_same(curve[i], make_point(i));

  ASSERT_EQ(r.snapshot_count(), 3u);
  expect_same(r.snapshot(0), s0);
  expect_same(r.snapshot(1), s1);
  expect_same(r.snapshot(2), s2);
  EXPECT_THROW(r.snapshot(3), ResultsError);

  auto iso = r.fabric("isotropic");
  ASSERT_TRUE(iso.has_value());
  const Fabric f1 = make_fabric(1);
  expect_same(iso->elevation, f1.elevation);
  expect_same(iso->azimuth, f1.azimuth);
  expect_same(iso->radius, f1.radius);
  expect_same(iso->normal_force, f1.normal_force);
  auto fin = r.fabric("final");
  ASSERT_TRUE(fin.has_value());
  expect_same(fin->normal_force, make_fabric(3).normal_force);
  EXPECT_FALSE(r.fabric("midway").has_value());
  EXPECT_THROW(r.fabric("a/b"), ResultsError);

  const auto sum = r.summary();
  ASSERT_TRUE(sum.has_value());
  const TestSummary e = make_summary();
  // Stored in kPa / MPa: equal up to the unit conversion's rounding.
  EXPECT_DOUBLE_EQ(sum->sigma3, e.sigma3);
  EXPECT_DOUBLE_EQ(sum->macro.young_modulus, e.macro.young_modulus);
  EXPECT_DOUBLE_EQ(sum->macro.secant_modulus_1pct, e.macro.secant_modulus_1pct);
  EXPECT_EQ(sum->macro.poisson_ratio, e.macro.poisson_ratio);
  EXPECT_EQ(sum->macro.peak_friction_deg, e.macro.peak_friction_deg);
  EXPECT_TRUE(std::isnan(sum->macro.dilatancy_deg));
  EXPECT_DOUBLE_EQ(sum->macro.peak_deviator, e.macro.peak_deviator);
  EXPECT_EQ(sum->macro.axial_strain_at_peak, e.macro.axial_strain_at_peak);
  EXPECT_EQ(sum->macro.characteristic_strain, e.macro.characteristic_strain);
  EXPECT_EQ(sum->macro.characteristic_epsv, e.macro.characteristic_epsv);
  EXPECT_EQ(sum->initial_porosity, e.initial_porosity);
  EXPECT_EQ(sum->particles, e.particles);
  EXPECT_EQ(sum->steps, e.steps);
  EXPECT_EQ(sum->wall_seconds, e.wall_seconds);
  EXPECT_EQ(sum->status, e.status);

  const TriaxConfig back = r.config();
  EXPECT_EQ(back.test.sigma3, 200e3);
  EXPECT_EQ(back.material.mu_deg, 25.0);
  EXPECT_EQ(r.config_toml(), to_toml(cfg));
}

TEST_F(ResultsFile, FreshFileHasEmptyCurveAndNoSummary) {
  const std::string path = file("fresh.h5");
  ResultsWriter w(path, TriaxConfig{});
  ResultsReader r(path);  // readable while the writer still has it open (after a flush)
  EXPECT_TRUE(r.curve().empty());
  EXPECT_FALSE(r.summary().has_value());
  EXPECT_EQ(r.snapshot_count(), 0u);
  EXPECT_FALSE(r.fabric("final").has_value());
  EXPECT_THROW(r.snapshot(0), ResultsError);
}

TEST_F(ResultsFile, SummaryIsRewritten) {
  const std::string path = file("rewrite.h5");
  {
    ResultsWriter w(path, TriaxConfig{});
    TestSummary s = make_summary();
    s.status = "stopped: blow-up";
    w.write_summary(s);
    w.write_summary(make_summary());
  }
  EXPECT_EQ(ResultsReader(path).summary()->status, "completed");
}

// A run killed by SIGKILL (no destructor, no atexit, no close) keeps every appended row.
TEST_F(ResultsFile, KilledRunKeepsItsCurve) {
  const std::string path = file("killed.h5");
  constexpr int rows = 37;
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ResultsWriter* w = new ResultsWriter(path, TriaxConfig{});  // never deleted
    for (int i = 0; i < rows; ++i) w->append_curve(make_point(i));
    w->write_snapshot(make_snapshot(4, 2, 9));
    ::raise(SIGKILL);
    ::_exit(3);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "child was expected to be killed";
  EXPECT_EQ(WTERMSIG(status), SIGKILL);

  ResultsReader r(path);
  const auto curve = r.curve();
  ASSERT_EQ(curve.size(), static_cast<size_t>(rows));
  for (int i = 0; i < rows; ++i) expect_same(curve[i], make_point(i));
  EXPECT_EQ(r.snapshot_count(), 1u);
  expect_same(r.snapshot(0), make_snapshot(4, 2, 9));
  EXPECT_FALSE(r.summary().has_value());
}

TEST_F(ResultsFile, ErrorsNameTheFile) {
  const std::string missing = file("missing.h5");
  try {
    ResultsReader r(missing);
    FAIL() << "no error";
  } catch (const ResultsError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": no such file");
  }
  const std::string text = file("not_hdf5.h5");
  std::ofstream(text) << "hello\n";
  try {
    ResultsReader r(text);
    FAIL() << "no error";
  } catch (const ResultsError& e) {
    EXPECT_EQ(std::string(e.what()), text + ": not an HDF5 file");
  }
  const std::string nodir = file("no/such/dir/results.h5");
  try {
    ResultsWriter w(nodir, TriaxConfig{});
    FAIL() << "no error";
  } catch (const ResultsError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(nodir + ": ", 0), 0u) << e.what();
  }
  // A directory in place of the file: an HDF5 failure turned into ResultsError.
  fs::create_directories(file("adir.h5"));
  try {
    ResultsWriter w(file("adir.h5"), TriaxConfig{});
    FAIL() << "no error";
  } catch (const ResultsError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file("adir.h5") + ": cannot create", 0), 0u) << e.what();
  }
  // Mismatched snapshot arrays are refused before anything is written.
  ResultsWriter w(file("bad_snapshot.h5"), TriaxConfig{});
  Snapshot s = make_snapshot(3, 1, 4);
  s.velocities.pop_back();
  EXPECT_THROW(w.write_snapshot(s), ResultsError);
  EXPECT_THROW(w.write_fabric("", make_fabric(1)), ResultsError);
}

std::string run_command(const std::string& cmd) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out;
}

TEST_F(ResultsFile, H5dumpShowsReadableNames) {
  if (std::system("command -v h5dump > /dev/null 2>&1") != 0) GTEST_SKIP() << "no h5dump";
  const std::string path = file("names.h5");
  {
    ResultsWriter w(path, TriaxConfig{});
    w.append_curve(make_point(1));
    w.write_snapshot(make_snapshot(2, 1, 5));
    w.write_summary(make_summary());
  }
  const std::string dump = run_command("h5dump -H " + path);
  for (const char* member :
       {"step", "time_s", "eps1", "epsv", "eps3", "sigma1_pa", "sigma3_pa", "q_pa", "p_pa",
        "porosity", "coordination", "unbalanced", "sliding_fraction", "rolling_fraction"})
    EXPECT_NE(dump.find(std::string("\"") + member + "\";"), std::string::npos) << member;
  for (const char* name :
       {"DATASET \"curve\"", "H5S_UNLIMITED", "GROUP \"000000\"", "DATASET \"positions\"",
        "DATASET \"orientations\"", "DATASET \"angular_velocities\"", "GROUP \"contacts\"",
        "DATASET \"rolling_ratio\"", "\"stress_pa\"", "ATTRIBUTE \"material.kn_pa\"",
        "ATTRIBUTE \"young_modulus_mpa\"", "ATTRIBUTE \"toml\""})
    EXPECT_NE(dump.find(name), std::string::npos) << name;
  // The curve is chunked and compressed.
  const std::string props = run_command("h5dump -p -H -d /curve " + path);
  EXPECT_NE(props.find("CHUNKED"), std::string::npos);
  EXPECT_NE(props.find("DEFLATE"), std::string::npos);
}

TEST_F(ResultsFile, CurveCsvHasOneHeaderAndKpa) {
  const std::string path = file("curve.csv");
  write_curve_csv(path, {make_point(0), make_point(2)});
  std::ifstream in(path);
  std::string header, row0, row1, extra;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header,
            "step,time_s,eps1,epsv,eps3,sigma1_kpa,sigma3_kpa,q_kpa,p_kpa,porosity,coordination,"
            "unbalanced,sliding_fraction,rolling_fraction");
  std::vector<std::string> cols;
  std::stringstream ss(row1);
  for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
  ASSERT_EQ(cols.size(), 14u);
  const CurvePoint p = make_point(2);
  EXPECT_EQ(std::stoll(cols[0]), p.step);
  EXPECT_EQ(std::stod(cols[1]), p.time);  // full precision
  EXPECT_EQ(std::stod(cols[5]), p.sigma1 / 1e3);
  EXPECT_EQ(cols[5], "102.469");
  EXPECT_EQ(std::stod(cols[7]), p.q / 1e3);
  EXPECT_EQ(std::stod(cols[13]), p.rolling_fraction);
  EXPECT_THROW(write_curve_csv(file("no/dir/curve.csv"), {}), ResultsError);
}

TEST_F(ResultsFile, SummaryJsonKeysUnitsAndNull) {
  const auto j = nlohmann::json::parse(summary_json(make_summary()));
  for (const char* key :
       {"sigma3_kpa", "young_modulus_mpa", "secant_modulus_1pct_mpa", "poisson_ratio",
        "peak_friction_angle_deg", "dilatancy_angle_deg", "peak_deviator_kpa",
        "axial_strain_at_peak", "characteristic_axial_strain", "initial_porosity", "particles",
        "steps", "wall_seconds", "status"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["sigma3_kpa"].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(j["young_modulus_mpa"].get<double>(), 95.8);
  EXPECT_DOUBLE_EQ(j["peak_deviator_kpa"].get<double>(), 287.5);
  EXPECT_TRUE(j["dilatancy_angle_deg"].is_null());
  EXPECT_EQ(j["particles"].get<int64_t>(), 10648);
  EXPECT_EQ(j["status"].get<std::string>(), "completed");
}

TEST_F(ResultsFile, WriteTextFile) {
  write_text_file(file("a.txt"), "x\ny\n");
  std::ifstream in(file("a.txt"));
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "x\ny\n");
  try {
    write_text_file(file("missing/a.txt"), "x");
    FAIL() << "no error";
  } catch (const ResultsError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file("missing/a.txt") + ": ", 0), 0u);
  }
}

// tests/formats/data/results_cpp_api_writer.h5 was written by the writer on the HDF5 C++
// API (before the HDF5 layer): it must still verify (its attribute digests recomputed the
// same way) and read back the same values.
TEST(ResultsFileWrittenBefore, CppApiWriterFileVerifiesAndReads) {
  const std::string path =
      std::string(TRIAX_SOURCE_DIR) + "/tests/formats/data/results_cpp_api_writer.h5";
  ResultsReader r(path);
  EXPECT_NO_THROW(r.verify());
  const std::vector<CurvePoint> curve = r.curve();
  ASSERT_EQ(curve.size(), 12u);
  EXPECT_EQ(curve[7].step, 7);
  EXPECT_EQ(curve[7].q, 7000.0);
  EXPECT_EQ(curve[7].time, 1.0);
  EXPECT_EQ(curve[1].eps1, 1e-4);
  ASSERT_EQ(r.snapshot_count(), 2u);
  const Snapshot s0 = r.snapshot(0);
  EXPECT_EQ(s0.step, 1001);
  EXPECT_EQ(s0.test.stage, "shear");
  ASSERT_EQ(s0.positions.size(), 4u);
  EXPECT_EQ(s0.positions[3][1], 0.2 * 3 + 1);
  ASSERT_EQ(s0.contacts.size(), 3u);
  EXPECT_EQ(s0.contacts[2].b, 4000000000u - 2);
  EXPECT_TRUE(s0.contacts[1].sliding);
  EXPECT_EQ(s0.walls[5].stress, 7.0);
  EXPECT_EQ(r.snapshot(1).positions.size(), 3u);
  const auto sum = r.summary();
  ASSERT_TRUE(sum.has_value());
  EXPECT_EQ(sum->status, "completed");
  EXPECT_EQ(sum->particles, 40);
  EXPECT_TRUE(std::isnan(sum->macro.dilatancy_deg));
  const auto fin = r.fabric("final");
  ASSERT_TRUE(fin.has_value());
  EXPECT_EQ(fin->radius.counts, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(fin->radius.quantity, "x");
  EXPECT_EQ(r.config().test.sigma3, 150e3);
}

// The attribute digests are the engine's FNV-1a (engine/state_hash.hpp). Its offset basis is
// 1469598103934665603, not the published 14695981039346656037 (a digit short): the state
// hash and every stored digest depend on it, so it must not be "corrected".
TEST(ResultsFileDigest, IsTheEnginesFnv1a) {
  auto fnv = [](const std::string& s) {
    Fnv1a f;
    f.bytes(s.data(), s.size());
    return f.digest();
  };
  constexpr uint64_t kBasis = 1469598103934665603ull, kPrime = 1099511628211ull;
  EXPECT_EQ(fnv(""), kBasis);
  EXPECT_EQ(fnv("a"), (kBasis ^ uint64_t{'a'}) * kPrime);
  EXPECT_EQ(fnv("ab"), (((kBasis ^ uint64_t{'a'}) * kPrime) ^ uint64_t{'b'}) * kPrime);
  Fnv1a pieces;  // fed in pieces: the same digest
  pieces.bytes("foo", 3);
  pieces.bytes("bar", 3);
  EXPECT_EQ(pieces.digest(), fnv("foobar"));
  EXPECT_NE(fnv("foobar"), fnv("foobaz"));
}

}  // namespace
}  // namespace triax
