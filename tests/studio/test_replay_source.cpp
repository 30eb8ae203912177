// The studio's replay helper (app/studio/replay_source.hpp): a results.h5 read in a child
// process hands back exactly what an in-process ResultsReader reads; a damaged, truncated or
// missing file, a helper killed mid-way, one that sends garbage, one that exits or hangs,
// and inconsistent snapshot payloads all end in State::Failed with a message, never a crash.
// This executable is its own helper: `test_replay_source --replay-helper FILE`, as the
// studio is (the default helper is /proc/self/exe).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "app/formats/dataset_location.hpp"
#include "app/formats/results_file.hpp"
#include "app/studio/replay_source.hpp"

namespace triax::studio {
namespace {

namespace fs = std::filesystem;
using State = ReplaySource::State;

Snapshot make_snapshot(int n, int seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Snapshot s;
  s.step = 1000 + seed;
  s.time = 0.25 * seed;
  s.test.stage = seed == 0 ? "isotropic" : "shear";
  s.test.axial_strain = 0.01 * seed;
  s.test.deviator = 1e4 * seed;
  s.observables.contacts = n - 1;
  s.observables.coordination = 1.9;
  for (int k = 0; k < n; ++k) {
    s.positions.push_back(Vec3(u(rng), u(rng), u(rng)));
    s.radii.push_back(0.05 + 0.01 * u(rng));
    s.orientations.push_back(Quat(u(rng), u(rng), u(rng), u(rng)).normalized());
    s.velocities.push_back(Vec3(u(rng), -u(rng), 0));
    s.angular_velocities.push_back(Vec3(0, u(rng), 1));
  }
  for (int k = 0; k + 1 < n; ++k) {
    SnapshotContact c;
    c.a = k;
    c.b = k + 1;
    c.normal = Vec3(u(rng), u(rng), u(rng)).normalized();
    c.fn = 10 + k;
    c.ft = Vec3(0, u(rng), 0);
    c.moment = Vec3(u(rng), 0, 0);
    c.rolling_ratio = u(rng);
    c.sliding = k % 3 == 0;
    s.contacts.push_back(c);
  }
  for (int w = 0; w < 6; ++w) s.walls[w] = {w / 2, w % 2, 0.1 * w, 1.0 + w, 2.0 + w};
  return s;
}

class Replay : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("triax_replay_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(dir_);
    good_ = (dir_ / "results.h5").string();
    TriaxConfig cfg;
    cfg.sample.count = 60;
    ResultsWriter w(good_, cfg);
    for (int i = 0; i < 200; ++i) {
      CurvePoint p;
      p.step = i;
      p.eps1 = 1e-4 * i;
      p.q = 1000.0 * i;
      p.sigma3 = 100e3;
      w.append_curve(p);
    }
    for (int k = 0; k < 3; ++k) w.write_snapshot(make_snapshot(60, k));
    TestSummary s;
    s.sigma3 = 100e3;
    s.status = "completed";
    w.write_summary(s);
  }
  void TearDown() override {
    unsetenv("TRIAX_REPLAY_HELPER_KILL_AFTER");
    unsetenv("TRIAX_REPLAY_HELPER_GARBAGE_AFTER");
    fs::remove_all(dir_);
  }
  std::string copy(const std::string& name) {
    const std::string p = (dir_ / name).string();
    fs::copy_file(good_, p, fs::copy_options::overwrite_existing);
    return p;
  }
  fs::path dir_;
  std::string good_;
};

void expect_same(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  ASSERT_EQ(a.radii.size(), b.radii.size());
  for (size_t i = 0; i < a.radii.size(); ++i) {
    EXPECT_EQ(a.radii[i], b.radii[i]);
    EXPECT_EQ(a.positions[i], b.positions[i]);
    EXPECT_EQ(a.velocities[i], b.velocities[i]);
    EXPECT_EQ(a.angular_velocities[i], b.angular_velocities[i]);
    EXPECT_EQ(a.orientations[i].coeffs(), b.orientations[i].coeffs());
  }
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (size_t i = 0; i < a.contacts.size(); ++i) {
    const auto &x = a.contacts[i], &y = b.contacts[i];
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
    EXPECT_EQ(a.walls[w].stress, b.walls[w].stress);
  }
  EXPECT_EQ(a.test.stage, b.test.stage);
  EXPECT_EQ(a.test.axial_strain, b.test.axial_strain);
  EXPECT_EQ(a.test.deviator, b.test.deviator);
  EXPECT_EQ(a.observables.contacts, b.observables.contacts);
  EXPECT_EQ(a.observables.coordination, b.observables.coordination);
}

TEST_F(Replay, HelperHandsBackWhatTheReaderReads) {
  ReplaySource src(good_);
  ASSERT_TRUE(src.wait_settled(60));
  ASSERT_EQ(src.state(), State::Ready) << src.error();
  EXPECT_NE(src.helper_pid(), getpid());
  const auto info = src.info();
  ResultsReader r(good_);
  const auto curve = r.curve();
  ASSERT_EQ(info->curve.size(), curve.size());
  EXPECT_EQ(0, std::memcmp(info->curve.data(), curve.data(), curve.size() * sizeof(CurvePoint)));
  EXPECT_EQ(info->config_toml, r.config_toml());
  ASSERT_TRUE(info->summary_sigma3.has_value());
  EXPECT_EQ(*info->summary_sigma3, 100e3);
  ASSERT_EQ(info->snapshots, r.snapshot_count());
  ASSERT_EQ(info->snapshots, 3u);
  ASSERT_TRUE(info->first && info->first_fabric);
  expect_same(*info->first, r.snapshot(0));
  for (size_t k : {2u, 1u, 0u}) {
    src.request_snapshot(k);
    ASSERT_TRUE(src.wait_settled(30));
    auto f = src.take_frame();
    ASSERT_TRUE(f.has_value()) << src.error();
    EXPECT_EQ(f->index, k);
    expect_same(*f->snapshot, r.snapshot(k));
    EXPECT_EQ(f->fabric->radius.counts, compute_fabric(r.snapshot(k)).radius.counts);
  }
  src.request_snapshot(99);  // out of range: ignored, never sent
  EXPECT_FALSE(src.snapshot_pending());
  EXPECT_EQ(src.requests_answered(), 4 + 3);
}

TEST_F(Replay, DamagedDatasetIsRefusedWithItsName) {
  const std::string bad = copy("damaged.h5");
  const ByteRange c = first_chunk(bad, "/snapshots/000001/positions");
  {
    std::fstream f(bad, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(c.offset + c.size / 2));
    f.write("\x5a\xa5\x5a", 3);
  }
  ReplaySource src(bad);
  ASSERT_TRUE(src.wait_settled(60));
  EXPECT_EQ(src.state(), State::Failed);
  EXPECT_NE(src.error().find("/snapshots/000001/positions"), std::string::npos) << src.error();
  EXPECT_EQ(src.info(), nullptr);
}

TEST_F(Replay, TruncatedAndMissingFilesAreRefused) {
  const std::string cut = copy("truncated.h5");
  fs::resize_file(cut, fs::file_size(cut) / 2);
  for (const std::string& p : {cut, (dir_ / "missing.h5").string()}) {
    ReplaySource src(p);
    ASSERT_TRUE(src.wait_settled(60));
    EXPECT_EQ(src.state(), State::Failed);
    EXPECT_NE(src.error().find(p), std::string::npos) << src.error();
  }
}

TEST_F(Replay, KilledHelperFailsTheSourceNotTheProcess) {
  setenv("TRIAX_REPLAY_HELPER_KILL_AFTER", "4", 1);  // opening takes 4 requests
  ReplaySource src(good_);
  ASSERT_TRUE(src.wait_settled(60));
  ASSERT_EQ(src.state(), State::Ready) << src.error();
  src.request_snapshot(1);
  ASSERT_TRUE(src.wait_settled(30));
  EXPECT_EQ(src.state(), State::Failed);
  EXPECT_NE(src.error().find("signal 9"), std::string::npos) << src.error();
  EXPECT_FALSE(src.take_frame().has_value());
}

TEST_F(Replay, GarbageFromTheHelperIsRefused) {
  setenv("TRIAX_REPLAY_HELPER_GARBAGE_AFTER", "1", 1);  // the config reply is garbage
  ReplaySource src(good_);
  ASSERT_TRUE(src.wait_settled(60));
  EXPECT_EQ(src.state(), State::Failed);
  EXPECT_NE(src.error().find("claims"), std::string::npos) << src.error();
}

TEST_F(Replay, ForeignHelpersFailCleanly) {
  struct Case {
    std::string script, expect;
  };
  const Case cases[] = {
      {"printf 'not the protocol at all, just text'", "garbage"},
      {"exit 3", "exit 3"},
      {"kill -SEGV $$", "signal 11"},
      {"exec sleep 30", "did not answer in 1 s"},
  };
  for (const Case& c : cases) {
    ReplaySourceOptions o;
    o.helper = {"/bin/sh", "-c", c.script, "sh"};
    o.open_timeout_s = 1;
    const auto t0 = std::chrono::steady_clock::now();
    {
      ReplaySource src(good_, o);
      ASSERT_TRUE(src.wait_settled(10)) << c.script;
      EXPECT_EQ(src.state(), State::Failed) << c.script;
      EXPECT_NE(src.error().find(c.expect), std::string::npos) << c.script << ": " << src.error();
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, 5) << c.script << ": closing waited for the helper";
  }
  ReplaySourceOptions o;
  o.helper = {"/nonexistent/triax-helper"};
  ReplaySource src(good_, o);
  EXPECT_EQ(src.state(), State::Failed);
  EXPECT_NE(src.error().find("cannot start"), std::string::npos) << src.error();
}

TEST(ReplaySnapshotWire, RoundTripAndInconsistentPayloads) {
  const Snapshot s = make_snapshot(20, 3);
  const auto bytes = encode_replay_snapshot(s);
  expect_same(decode_replay_snapshot(bytes), s);

  Snapshot bad = s;
  bad.contacts[4].b = 20;  // no particle 20
  EXPECT_THROW(decode_replay_snapshot(encode_replay_snapshot(bad)), std::runtime_error);
  bad = s;
  bad.radii[3] = -1;
  EXPECT_THROW(decode_replay_snapshot(encode_replay_snapshot(bad)), std::runtime_error);
  bad = s;
  bad.walls[2].axis = 7;
  EXPECT_THROW(decode_replay_snapshot(encode_replay_snapshot(bad)), std::runtime_error);

  // Every truncation, and a trailing byte, are refused.
  for (size_t n = 0; n < bytes.size(); n += 7)
    EXPECT_THROW(decode_replay_snapshot({bytes.begin(), bytes.begin() + n}), std::runtime_error)
        << n;
  auto longer = bytes;
  longer.push_back(0);
  EXPECT_THROW(decode_replay_snapshot(longer), std::runtime_error);

  // A length prefix that would wrap when multiplied by the element size.
  auto huge = bytes;
  const uint64_t n = (~uint64_t{0} / 8) + 2;  // n * 8 wraps to 8
  std::memcpy(huge.data() + 16, &n, 8);       // the radii's count, after step and time
  EXPECT_THROW(decode_replay_snapshot(huge), std::runtime_error);
}

}  // namespace
}  // namespace triax::studio

int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], triax::studio::kReplayHelperFlag) == 0)
    return triax::studio::replay_helper_main(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
