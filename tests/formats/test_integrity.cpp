// Integrity of results.h5 and checkpoint.h5: bit flips in any dataset are refused with the
// dataset's name (Fletcher-32), damaged attributes by their group's digest, random bytes
// changed in the middle of a file are refused or harmless (never a silent difference),
// and checkpoints of another format version or truncated ones are refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "app/formats/checkpoint_file.hpp"
#include "app/formats/dataset_location.hpp"
#include "app/formats/results_file.hpp"

namespace triax {
namespace {

namespace fs = std::filesystem;

class Integrity : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("triax_integrity_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

Snapshot snapshot(int n) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  Snapshot s;
  s.step = 4242;
  s.time = 0.5;
  s.test.stage = "shear";
  for (int k = 0; k < n; ++k) {
    s.positions.push_back(Vec3(u(rng), u(rng), u(rng)));
    s.radii.push_back(0.05 + 0.01 * u(rng));
    s.orientations.push_back(Quat(1, 0, 0, 0));
    s.velocities.push_back(Vec3(u(rng), 0, 0));
    s.angular_velocities.push_back(Vec3(0, u(rng), 0));
  }
  for (int k = 0; k + 1 < n; ++k) {
    SnapshotContact c;
    c.a = k;
    c.b = k + 1;
    c.normal = Vec3(1, 0, 0);
    c.fn = 10 + k;
    c.ft = Vec3(0, 1, 0);
    s.contacts.push_back(c);
  }
  for (int w = 0; w < 6; ++w) s.walls[w] = {w / 2, w % 2, 0.1 * w, 1.0 + w, 2.0 + w};
  return s;
}

Fabric fabric() {
  Fabric f;
  for (Histogram* h : {&f.elevation, &f.azimuth, &f.radius, &f.normal_force}) {
    h->lo = 0;
    h->hi = 1;
    h->quantity = "x";
    h->counts = {1, 2, 3, 4, 5, 6, 7, 8};
  }
  return f;
}

void write_results(const std::string& path) {
  TriaxConfig cfg;
  ResultsWriter w(path, cfg);
  for (int i = 0; i < 300; ++i) {
    CurvePoint p;
    p.step = i;
    p.eps1 = 1e-4 * i;
    p.q = 1000.0 * i;
    w.append_curve(p);
  }
  w.write_snapshot(snapshot(400));
  w.write_fabric("final", fabric());
  TestSummary s;
  s.sigma3 = 100e3;
  s.status = "completed";
  w.write_summary(s);
}

void flip_bit(const std::string& path, uint64_t offset, int bit) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(offset));
  char c = 0;
  f.read(&c, 1);
  c = static_cast<char>(c ^ (1 << bit));
  f.seekp(static_cast<std::streamoff>(offset));
  f.write(&c, 1);
}

// What a reader shows of a file, to compare a damaged file with the intact one.
std::string everything(const std::string& path) {
  ResultsReader r(path);
  r.verify();
  std::string out = r.config_toml();
  for (const CurvePoint& p : r.curve()) out.append(reinterpret_cast<const char*>(&p), sizeof p);
  const Snapshot s = r.snapshot(0);
  for (size_t k = 0; k < s.positions.size(); ++k)
    out.append(reinterpret_cast<const char*>(s.positions[k].data()), 24);
  for (const SnapshotContact& c : s.contacts) out.append(reinterpret_cast<const char*>(&c.fn), 8);
  out += r.summary()->status;
  out += std::to_string(r.fabric("final")->radius.counts[3]);
  return out;
}

}  // namespace

TEST_F(Integrity, BitFlipInAnyDatasetIsRefusedWithItsName) {
  const std::string clean = file("clean.h5");
  write_results(clean);
  const std::string intact = everything(clean);
  const char* datasets[] = {"/curve",
                            "/config/toml_text",
                            "/snapshots/000000/positions",
                            "/snapshots/000000/radii",
                            "/snapshots/000000/contacts/fn",
                            "/snapshots/000000/walls",
                            "/fabric/final/radius",
                            "/summary/attributes_fnv1a"};
  int bit = 0;
  for (const char* name : datasets) {
    const std::string damaged = file("damaged.h5");
    fs::copy_file(clean, damaged, fs::copy_options::overwrite_existing);
    const ByteRange chunk = first_chunk(damaged, name);
    ASSERT_GT(chunk.size, 0u) << name;
    flip_bit(damaged, chunk.offset + chunk.size / 2, bit++ % 8);
    try {
      ResultsReader r(damaged);
      r.verify();
      ADD_FAILURE() << "a flipped bit in " << name << " passed verify()";
    } catch (const ResultsError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos)
          << "the error does not name " << name << ": " << e.what();
    }
  }
  EXPECT_EQ(everything(clean), intact);
}

TEST_F(Integrity, TheReadersThemselvesRefuseDamage) {
  const std::string path = file("r.h5");
  write_results(path);
  const ByteRange c = first_chunk(path, "/curve");
  flip_bit(path, c.offset + 3, 2);
  const ByteRange p = first_chunk(path, "/snapshots/000000/positions");
  flip_bit(path, p.offset + p.size - 5, 6);
  ResultsReader r(path);
  try {
    r.curve();
    ADD_FAILURE() << "damaged /curve read";
  } catch (const ResultsError& e) {
    EXPECT_NE(std::string(e.what()).find("/curve: damaged (Fletcher-32"), std::string::npos)
        << e.what();
  }
  try {
    r.snapshot(0);
    ADD_FAILURE() << "damaged snapshot read";
  } catch (const ResultsError& e) {
    EXPECT_NE(std::string(e.what()).find("/snapshots/000000/positions"), std::string::npos)
        << e.what();
  }
}

TEST_F(Integrity, RandomBytesInTheMiddleAreRefusedOrHarmless) {
  // The experiment: 50 random bytes changed in the middle of a results file.
  const std::string clean = file("clean.h5");
  write_results(clean);
  const std::string intact = everything(clean);
  const uint64_t size = fs::file_size(clean);
  int refused = 0, harmless = 0;
  for (int seed = 0; seed < 12; ++seed) {
    const std::string damaged = file("damaged.h5");
    fs::copy_file(clean, damaged, fs::copy_options::overwrite_existing);
    std::mt19937_64 rng(seed);
    for (int k = 0; k < 50; ++k) {
      const uint64_t at = size / 4 + rng() % (size / 2);
      flip_bit(damaged, at, static_cast<int>(rng() % 8));
    }
    try {
      const std::string seen = everything(damaged);
      EXPECT_EQ(seen, intact) << "seed " << seed << ": damage read back silently";
      ++harmless;
    } catch (const ResultsError&) {
      ++refused;
    }
  }
  std::printf("  [integrity] 12 damaged files: %d refused, %d read back intact\n", refused,
              harmless);
  EXPECT_GT(refused, 0);
}

// Found by fuzz_results: a results.h5 whose /curve claims 4 GB of storage made libhdf5
// allocate that much inside H5Dread before any checksum was tested (out of memory under
// the fuzzer's 2 GB limit). verify() compares the claimed storage with the dataset's shape
// first and names the dataset.
TEST(IntegrityFound, ImplausibleStorageIsRefusedBeforeReading) {
  const std::string path =
      std::string(TRIAX_SOURCE_DIR) + "/tests/formats/data/claims_4gb_storage.h5";
  std::string message;
  try {
    ResultsReader(path).verify();
  } catch (const ResultsError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("/curve: damaged (the file claims 4294902038 bytes of storage"),
            std::string::npos)
      << message;
}

TEST_F(Integrity, CheckpointsRefuseDamageTruncationAndOtherVersions) {
  const std::string path = file("checkpoint.h5");
  std::vector<double> x(5000);
  for (size_t k = 0; k < x.size(); ++k) x[k] = 0.001 * k;
  const std::vector<uint32_t> ids{3, 1, 2};
  auto fill = [&](StateWriter& w) {
    put_array(w, "world/particles/x", x);
    put_array(w, "world/particles/id", ids);
    put_value(w, "world/step", int64_t(77));
  };
  write_checkpoint(path, "[test]\n", fill);
  write_checkpoint(path, "[test]\n", fill);  // the first becomes checkpoint_prev.h5
  EXPECT_TRUE(fs::exists(previous_checkpoint_path(path)));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  {
    const CheckpointReader r(path);
    std::vector<double> back;
    get_array(r, "world/particles/x", back);
    EXPECT_EQ(back, x);
    EXPECT_EQ(get_value<int64_t>(r, "world/step"), 77);
    EXPECT_EQ(r.config_toml(), "[test]\n");
    EXPECT_EQ(r.engine_version(), std::string(engine_version()));
    EXPECT_EQ(r.engine().state_layout, kStateLayoutVersion);
    EXPECT_EQ(r.engine().layout_fingerprint, state_layout_fingerprint());
    EXPECT_EQ(r.engine().physics, kPhysicsVersion);
    EXPECT_THROW(get_value<double>(r, "world/step"), StateError);  // another type
  }
  auto refused = [&](const std::string& p, const std::string& text) {
    try {
      CheckpointReader r(p);
      ADD_FAILURE() << p << " was accepted (expected: " << text << ")";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  // A flipped bit in a state array: named.
  const std::string damaged = file("damaged.h5");
  fs::copy_file(path, damaged);
  const ByteRange c = first_chunk(damaged, "/state/world/particles/x");
  flip_bit(damaged, c.offset + c.size / 3, 4);
  refused(damaged, "/state/world/particles/x: damaged (Fletcher-32");
  // Truncated.
  const std::string cut = file("cut.h5");
  {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes(fs::file_size(path) / 2);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(cut, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  refused(cut, "truncated");
  // Another format version: /format_version patched with its Fletcher-32 recomputed (as
  // a future writer's file would read: HDF5's sum over 16-bit big-endian words, stored
  // little-endian after the data).
  const std::string other = file("other.h5");
  fs::copy_file(path, other);
  {
    const ByteRange v = first_chunk(other, "/format_version");
    ASSERT_EQ(v.size, 12u);  // 8 bytes and the 4-byte checksum
    unsigned char b[12];
    const int64_t ninety_nine = 99;
    std::memcpy(b, &ninety_nine, 8);
    uint32_t sum1 = 0, sum2 = 0;
    for (int k = 0; k < 8; k += 2) {
      sum1 += (uint32_t(b[k]) << 8) | b[k + 1];
      sum2 += sum1;
    }
    for (int fold = 0; fold < 2; ++fold) {
      sum1 = (sum1 & 0xffff) + (sum1 >> 16);
      sum2 = (sum2 & 0xffff) + (sum2 >> 16);
    }
    const uint32_t fletcher = (sum2 << 16) | sum1;
    for (int k = 0; k < 4; ++k) b[8 + k] = static_cast<unsigned char>(fletcher >> (8 * k));
    std::fstream f(other, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(v.offset));
    f.write(reinterpret_cast<const char*>(b), 12);
  }
  refused(other, "checkpoint format version 99");
  refused(file("missing.h5"), "no such file");
  // Another state layout (its version, or the same version with another fingerprint) is
  // refused with both named; another physics version opens, for the resume to decide.
  EngineVersion older;
  older.state_layout = kStateLayoutVersion - 1;
  write_checkpoint(file("layout.h5"), "[test]\n", fill, older);
  refused(file("layout.h5"), "engine state layout " + std::to_string(kStateLayoutVersion - 1) +
                                 ", this engine has layout " + std::to_string(kStateLayoutVersion));
  EngineVersion reshaped;
  reshaped.layout_fingerprint ^= 1;
  write_checkpoint(file("fingerprint.h5"), "[test]\n", fill, reshaped);
  refused(file("fingerprint.h5"), "state layout fingerprint");
  EngineVersion newer;
  newer.physics = kPhysicsVersion + 1;
  write_checkpoint(file("physics.h5"), "[test]\n", fill, newer);
  const CheckpointReader r(file("physics.h5"));
  EXPECT_EQ(r.engine().physics, kPhysicsVersion + 1);
  EXPECT_EQ(r.engine_version(), engine_version_text(newer));
}

// tests/formats/data/checkpoint_c_api_writer.h5 was written before the HDF5 layer: it still
// opens, verifies and reads back.
TEST(IntegrityOfOlderFiles, CheckpointFromBeforeTheLayerReads) {
  const CheckpointReader r(std::string(TRIAX_SOURCE_DIR) +
                           "/tests/formats/data/checkpoint_c_api_writer.h5");
  EXPECT_EQ(r.config_toml(), "[test]\nsigma3 = 1\n");
  EXPECT_EQ(r.engine_version().rfind("triax-engine ", 0), 0u) << r.engine_version();
  std::vector<double> x;
  get_array(r, "world/particles/x", x);
  ASSERT_EQ(x.size(), 3000u);
  EXPECT_EQ(x[2999], 0.5 * 2999);
  std::vector<uint32_t> ids;
  get_array(r, "world/particles/id", ids);
  EXPECT_EQ(ids, (std::vector<uint32_t>{3, 1, 2}));
  std::vector<uint8_t> flags;
  get_array(r, "session/flags", flags);
  EXPECT_EQ(flags, (std::vector<uint8_t>{1, 0, 1}));
  EXPECT_EQ(get_value<int64_t>(r, "world/step"), 77);
}

}  // namespace triax
