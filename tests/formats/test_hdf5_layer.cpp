// The HDF5 layer (app/formats/hdf5): a write-then-read round trip per data shape (one
// value, 1-d, 2-d, text, compound rows, attributes, appends), create refused where the name
// exists and overwrite replacing it, and typed errors that name the object's path.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "app/formats/dataset_location.hpp"
#include "app/formats/hdf5/easy.hpp"

namespace triax {
namespace {

namespace fs = std::filesystem;
using h5::Mode;

class Hdf5Layer : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("triax_hdf5_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(dir_);
    path_ = (dir_ / "t.h5").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string path_;
};

// The error's message starts with `object` and the error says it is about `object`.
template <class E, class F>
void expect_error_naming(F&& f, const std::string& object) {
  try {
    f();
    ADD_FAILURE() << "no error for " << object;
  } catch (const E& e) {
    EXPECT_EQ(e.object(), object) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(object + ": ", 0), 0u) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "another error type for " << object << ": " << e.what();
  }
}

TEST_F(Hdf5Layer, OneValueRoundTrip) {
  {
    h5::File f = h5::File::create(path_);
    h5::write_value(f, "/version", int64_t{-7}, Mode::Create);
    h5::write_value(f, "/x", 0.1 + 0.2, Mode::Create);
    h5::write_value(f, "/digest", std::numeric_limits<uint64_t>::max() - 5, Mode::Create);
    h5::write(f, "/two", std::span<const double>(std::vector<double>{1, 2}), Mode::Create);
  }
  const h5::File f = h5::File::open(path_);
  EXPECT_EQ(h5::read_value<int64_t>(f, "/version"), -7);
  EXPECT_EQ(h5::read_value<double>(f, "/x"), 0.1 + 0.2);
  EXPECT_EQ(h5::read_value<uint64_t>(f, "/digest"), std::numeric_limits<uint64_t>::max() - 5);
  EXPECT_EQ(f.dataset("/version").shape(), std::vector<uint64_t>{1});
  EXPECT_TRUE(f.dataset("/version").holds(h5::Elem::I64));
  expect_error_naming<h5::ShapeError>([&] { (void)h5::read_value<double>(f, "/two"); }, "/two");
}

TEST_F(Hdf5Layer, OneDimensionalRoundTrip) {
  const std::vector<double> x{1.5, -2.25, 1e300, std::numeric_limits<double>::denorm_min()};
  const std::vector<uint32_t> ids{0, 1, 4000000000u};  // above INT32_MAX: stays unsigned
  const std::vector<uint8_t> flags{1, 0, 255};
  {
    h5::File f = h5::File::create(path_, h5::Format::V18);
    h5::Group g = f.create_group("/g");
    h5::write(g, "x", std::span<const double>(x), Mode::Create);
    h5::write(g, "ids", std::span<const uint32_t>(ids), Mode::Create);
    h5::write(g, "flags", std::span<const uint8_t>(flags), Mode::Create, h5::kContiguous);
    h5::write(g, "empty", std::span<const double>(), Mode::Create);
  }
  const h5::File f = h5::File::open(path_);
  EXPECT_EQ(h5::read<double>(f, "/g/x"), x);
  EXPECT_EQ(h5::read<uint32_t>(f, "/g/ids"), ids);
  EXPECT_EQ(h5::read<uint8_t>(f, "/g/flags"), flags);
  EXPECT_TRUE(h5::read<double>(f, "/g/empty").empty());
  EXPECT_TRUE(f.dataset("/g/ids").holds(h5::Elem::U32));
  // Read converted: the file's u32 as f64.
  EXPECT_EQ(h5::read<double>(f, "/g/ids")[2], 4e9);
  // Chunked with Fletcher-32 (first_chunk finds a chunk), or one contiguous block.
  EXPECT_GT(first_chunk(path_, "/g/x").size, 0u);
  EXPECT_THROW(first_chunk(path_, "/g/flags"), std::runtime_error);
}

TEST_F(Hdf5Layer, TwoDimensionalRoundTripChecksItsWidth) {
  std::vector<double> m(7 * 3);
  for (size_t k = 0; k < m.size(); ++k) m[k] = 0.5 * static_cast<double>(k);
  {
    h5::File f = h5::File::create(path_);
    h5::write(f, "/m", std::span<const double>(m), 3, Mode::Create);
    expect_error_naming<h5::ShapeError>(
        [&] { h5::write(f, "/bad", std::span<const double>(m).first(20), 3, Mode::Create); },
        "/bad");
  }
  const h5::File f = h5::File::open(path_);
  uint64_t rows = 0;
  EXPECT_EQ(h5::read<double>(f, "/m", 3, &rows), m);
  EXPECT_EQ(rows, 7u);
  EXPECT_EQ(f.dataset("/m").shape(), (std::vector<uint64_t>{7, 3}));
  expect_error_naming<h5::ShapeError>([&] { (void)h5::read<double>(f, "/m", 4, &rows); }, "/m");
  expect_error_naming<h5::ShapeError>([&] { (void)h5::read<double>(f, "/m"); }, "/m");
  EXPECT_FALSE(f.has("/bad"));
}

TEST_F(Hdf5Layer, TextRoundTrip) {
  const std::string toml = "[material]\nname = \"Sand of Mol \xc3\xa9\xe2\x82\xac\"\n";  // UTF-8
  const std::vector<std::string> column{"a", "", "with, comma", "\xc3\xa9"};
  {
    h5::File f = h5::File::create(path_);
    h5::write_text(f, "/toml", toml, Mode::Create);
    h5::write_text(f, "/none", "", Mode::Create);
    h5::write_texts(f, "/names", column, Mode::Create);
  }
  const h5::File f = h5::File::open(path_);
  EXPECT_EQ(h5::read_text(f, "/toml"), toml);  // bytes above 127 kept
  EXPECT_EQ(h5::read_text(f, "/none"), "");
  EXPECT_EQ(h5::read_texts(f, "/names"), column);
  EXPECT_TRUE(f.dataset("/toml").holds(h5::Elem::U8));
  expect_error_naming<h5::ShapeError>([&] { (void)h5::read_texts(f, "/toml"); }, "/toml");
}

struct Row {
  int64_t step;
  double a, b;
  uint8_t flag;
};
const h5::RowType& row_type() {
  static const h5::RowType t{sizeof(Row),
                             {{"step", offsetof(Row, step), h5::Elem::I64},
                              {"a", offsetof(Row, a), h5::Elem::F64},
                              {"b", offsetof(Row, b), h5::Elem::F64},
                              {"flag", offsetof(Row, flag), h5::Elem::U8}}};
  return t;
}

TEST_F(Hdf5Layer, CompoundRowsRoundTripByMemberName) {
  const std::vector<Row> rows{{1, 0.5, -1, 1}, {2, 1.5, -2, 0}, {3, 2.5, -3, 1}};
  {
    h5::File f = h5::File::create(path_);
    h5::write_rows(f, "/rows", rows.data(), rows.size(), row_type(), Mode::Create,
                   h5::kChecksummedFixed);
  }
  const h5::File f = h5::File::open(path_);
  const std::vector<Row> back = h5::read_rows<Row>(f, "/rows", row_type());
  ASSERT_EQ(back.size(), rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(back[k].step, rows[k].step);
    EXPECT_EQ(back[k].a, rows[k].a);
    EXPECT_EQ(back[k].b, rows[k].b);
    EXPECT_EQ(back[k].flag, rows[k].flag);
  }
  // Members are matched by name: a reader that wants only "b" and "step", in another order.
  struct Part {
    double b;
    int64_t step;
  };
  const h5::RowType part{
      sizeof(Part),
      {{"b", offsetof(Part, b), h5::Elem::F64}, {"step", offsetof(Part, step), h5::Elem::I64}}};
  const std::vector<Part> p = h5::read_rows<Part>(f, "/rows", part);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[2].b, -3);
  EXPECT_EQ(p[2].step, 3);
  // In the file the members are packed: 8 + 8 + 8 + 1 bytes.
  EXPECT_EQ(f.dataset("/rows").element_bytes(), 25u);
}

TEST_F(Hdf5Layer, AttributesRoundTrip) {
  const std::vector<double> size{0.1, 0.2, 0.3};
  {
    h5::File f = h5::File::create(path_);
    h5::Group g = f.create_group("/config");
    g.set_attribute("kn_pa", 1e8);
    g.set_attribute("seed", int64_t{-42});
    g.set_attribute("rolling", true);
    g.set_attribute("size_m", std::span<const double>(size));
    g.set_attribute("toml", std::string("a = 1\n\xc3\xa9"));
    g.set_attribute("empty", std::string());
    g.set_attribute("c", std::string("triax checkpoint 1"), Mode::Create, h5::Text::CString);
    g.set_attribute("v", std::string("variable"), Mode::Create, h5::Text::Variable);
    h5::Dataset d = h5::write_value(g, "d", 1.0, Mode::Create);
    d.set_attribute("unit", std::string("kPa"));
  }
  const h5::File f = h5::File::open(path_);
  const h5::Group g = f.group("/config");
  EXPECT_EQ(g.attribute_double("kn_pa"), 1e8);
  EXPECT_EQ(g.attribute_int("seed"), -42);
  EXPECT_EQ(g.attribute_int("rolling"), 1);
  EXPECT_EQ(g.attribute_class("rolling"), h5::Object::Class::Integer);
  EXPECT_EQ(g.attribute_doubles("size_m"), size);
  EXPECT_EQ(g.attribute_count("size_m"), 3);
  EXPECT_EQ(g.attribute_double("seed"), -42.0);  // converted
  EXPECT_EQ(g.attribute_text("toml"), "a = 1\n\xc3\xa9");
  EXPECT_EQ(g.attribute_text("empty"), "");
  EXPECT_EQ(g.attribute_text("c"), "triax checkpoint 1");
  EXPECT_EQ(g.attribute_text("v"), "variable");
  EXPECT_EQ(g.attribute_class("toml"), h5::Object::Class::String);
  EXPECT_EQ(g.dataset("d").attribute_text("unit"), "kPa");
  EXPECT_EQ(g.attribute_names(), (std::vector<std::string>{"c", "empty", "kn_pa", "rolling", "seed",
                                                           "size_m", "toml", "v"}));
  EXPECT_FALSE(g.has_attribute("nope"));
  expect_error_naming<h5::NotFound>([&] { (void)g.attribute_double("nope"); }, "/config");
  expect_error_naming<h5::ShapeError>([&] { (void)g.attribute_double("toml"); }, "/config");
  expect_error_naming<h5::ShapeError>([&] { (void)g.attribute_double("size_m"); }, "/config");
  expect_error_naming<h5::ShapeError>([&] { (void)g.attribute_text("seed"); }, "/config");
}

TEST_F(Hdf5Layer, AppendGrowsAnExtendibleDataset) {
  const std::vector<Row> rows{{1, 0.5, -1, 1}, {2, 1.5, -2, 0}};
  {
    h5::File f = h5::File::create(path_, h5::Format::V18);
    h5::Appender curve(
        f.create_dataset("/curve", row_type(), {0}, {true, true, 4, 4}, Mode::Create), row_type());
    for (int k = 0; k < 10; ++k) {  // crosses chunk borders (4 rows a chunk)
      const Row r{k, 0.25 * k, -0.5 * k, static_cast<uint8_t>(k % 2)};
      curve.append(&r, 1);
    }
    curve.append(rows.data(), rows.size());
    EXPECT_EQ(curve.rows(), 12u);
    EXPECT_EQ(curve.dataset().shape(), std::vector<uint64_t>{12});
    std::vector<double> m{1, 2, 3};
    h5::Dataset m2 = f.create_dataset("/m", h5::Elem::F64, {0, 3}, h5::kChecksummed, Mode::Create);
    m2.append(m.data(), 1, h5::Elem::F64);
    m2.append(m.data(), 1, h5::Elem::F64);
    // A dataset of fixed size cannot grow.
    h5::Dataset fixed =
        h5::write(f, "/fixed", std::span<const double>(m), Mode::Create, h5::kChecksummedFixed);
    expect_error_naming<h5::Error>([&] { fixed.append(m.data(), 1, h5::Elem::F64); }, "/fixed");
    f.flush();
  }
  const h5::File f = h5::File::open(path_);
  const std::vector<Row> back = h5::read_rows<Row>(f, "/curve", row_type());
  ASSERT_EQ(back.size(), 12u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(back[k].step, k);
    EXPECT_EQ(back[k].b, -0.5 * k);
    EXPECT_EQ(back[k].flag, k % 2);
  }
  EXPECT_EQ(back[11].step, 2);
  EXPECT_EQ(back[11].a, 1.5);
  uint64_t n = 0;
  EXPECT_EQ(h5::read<double>(f, "/m", 3, &n), (std::vector<double>{1, 2, 3, 1, 2, 3}));
  EXPECT_EQ(n, 2u);
  EXPECT_EQ(h5::read<double>(f, "/fixed").size(), 3u);
}

TEST_F(Hdf5Layer, CreateRefusesAnExistingNameOverwriteReplacesIt) {
  h5::File f = h5::File::create(path_);
  h5::Group g = f.create_group("/summary");
  h5::write(g, "x", std::span<const double>(std::vector<double>{1, 2, 3}), Mode::Create);
  expect_error_naming<h5::AlreadyExists>([&] { h5::write_value(g, "x", 4.0, Mode::Create); },
                                         "/summary/x");
  EXPECT_EQ(h5::read<double>(g, "x").size(), 3u);  // untouched
  h5::write(g, "x", std::span<const double>(std::vector<double>{7, 8}), 2, Mode::Overwrite);
  uint64_t rows = 0;
  EXPECT_EQ(h5::read<double>(g, "x", 2, &rows), (std::vector<double>{7, 8}));
  // Attributes follow the same rule.
  g.set_attribute("status", std::string("stopped"));
  expect_error_naming<h5::AlreadyExists>(
      [&] { g.set_attribute("status", std::string("completed")); }, "/summary");
  g.set_attribute("status", std::string("completed"), Mode::Overwrite);
  EXPECT_EQ(g.attribute_text("status"), "completed");
  // And groups: Overwrite drops what the old one held.
  expect_error_naming<h5::AlreadyExists>([&] { (void)f.create_group("/summary"); }, "/summary");
  h5::Group fresh = f.create_group("/summary", Mode::Overwrite);
  EXPECT_FALSE(fresh.has("x"));
  EXPECT_FALSE(fresh.has_attribute("status"));
}

TEST_F(Hdf5Layer, MissingObjectsAreTypedErrorsNamingTheirPath) {
  {
    h5::File f = h5::File::create(path_);
    h5::write_value(f, "/snapshots/000000/radii", 1.0, Mode::Create);  // groups made on the way
  }
  const h5::File f = h5::File::open(path_);
  EXPECT_TRUE(f.has("/snapshots/000000"));
  EXPECT_FALSE(f.has("/snapshots/000001/radii"));  // a missing group on the way: no error
  expect_error_naming<h5::NotFound>(
      [&] { (void)h5::read<double>(f, "/snapshots/000000/positions"); },
      "/snapshots/000000/positions");
  const h5::Group g = f.group("/snapshots/000000");
  expect_error_naming<h5::NotFound>([&] { (void)h5::read<double>(g, "velocities"); },
                                    "/snapshots/000000/velocities");
  expect_error_naming<h5::NotFound>([&] { (void)f.group("/fabric/final"); }, "/fabric/final");
  const std::string missing = (dir_ / "missing.h5").string();
  expect_error_naming<h5::Error>([&] { (void)h5::File::open(missing); }, missing);
  EXPECT_FALSE(h5::File::is_hdf5(missing));
  std::ofstream(dir_ / "text.h5") << "not hdf5\n";
  EXPECT_FALSE(h5::File::is_hdf5((dir_ / "text.h5").string()));
}

TEST_F(Hdf5Layer, ChildrenAndDatasetsBelow) {
  {
    h5::File f = h5::File::create(path_);
    h5::write_value(f, "/state/world/step", int64_t{3}, Mode::Create);
    h5::write_value(f, "/state/test/stage", int64_t{1}, Mode::Create);
    h5::write_value(f, "/format_version", int64_t{1}, Mode::Create);
  }
  const h5::File f = h5::File::open(path_);
  const std::vector<h5::Node::Child> c = f.children();
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].name, "format_version");
  EXPECT_EQ(c[0].kind, h5::Node::Kind::Dataset);
  EXPECT_EQ(c[1].name, "state");
  EXPECT_EQ(c[1].kind, h5::Node::Kind::Group);
  EXPECT_EQ(f.datasets_below(),
            (std::vector<std::string>{"format_version", "state/test/stage", "state/world/step"}));
}

void flip_bit(const std::string& path, uint64_t offset) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(offset));
  char c = 0;
  f.read(&c, 1);
  c = static_cast<char>(c ^ 0x10);
  f.seekp(static_cast<std::streamoff>(offset));
  f.write(&c, 1);
}

TEST_F(Hdf5Layer, ADamagedChunkIsADamagedErrorNamingTheDataset) {
  std::vector<double> x(1000);
  for (size_t k = 0; k < x.size(); ++k) x[k] = static_cast<double>(k);
  {
    h5::File f = h5::File::create(path_, h5::Format::V110, true);
    h5::write(f, "/state/x", std::span<const double>(x), Mode::Create);
    f.close();
  }
  const ByteRange c = first_chunk(path_, "/state/x");
  flip_bit(path_, c.offset + c.size / 2);
  const h5::File f = h5::File::open(path_, h5::Format::V110);
  try {
    (void)h5::read<double>(f, "/state/x");
    ADD_FAILURE() << "a flipped bit was read back";
  } catch (const h5::Damaged& e) {
    EXPECT_EQ(e.object(), "/state/x");
    EXPECT_NE(std::string(e.what()).find("Fletcher-32"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)f.dataset("/state/x").read_raw(), h5::Damaged);
}

}  // namespace
}  // namespace triax
