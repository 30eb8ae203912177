#include <gtest/gtest.h>

#include "app/studies/sweep_table.hpp"

using namespace triax;
using namespace triax::studies;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const TableError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SweepTable, CsvWithCommentsQuotesAndBrackets) {
  const SweepTable t = parse_sweep_csv(
      "# a study\n"
      "material.beta, sample.size_m ,material.stiffness_reading\n"
      "\n"
      "0.1,[1,2,1],\"full\"\n"
      "0.2,\"[1, 2, 1]\",paper\n",
      "t.csv");
  ASSERT_EQ(t.keys, (std::vector<std::string>{"material.beta", "sample.size_m",
                                              "material.stiffness_reading"}));
  ASSERT_EQ(t.values.size(), 2u);
  EXPECT_EQ(t.values[0][1], "[1,2,1]");
  EXPECT_EQ(t.values[1][1], "[1, 2, 1]");
  EXPECT_EQ(t.values[0][2], "\"full\"");
  EXPECT_EQ(t.lines, (std::vector<int>{4, 5}));
  const auto rows = build_sweep_rows("", {}, t);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[1].config.material.beta, 0.2);
  EXPECT_DOUBLE_EQ(rows[0].config.sample.size.y(), 2.0);
}

TEST(SweepTable, GridIsTheCartesianProductFirstKeySlowest) {
  const SweepTable t = parse_sweep_grid(
      "test.sigma3_kpa = [100, 200, 300]\n"
      "material.beta = [0, 0.1]\n"
      "sample.size_m = [[1.0, 2.0, 1.0], [0.8, 1.6, 0.8]]\n"
      "sample.seed = 7\n",
      "g.toml");
  ASSERT_EQ(t.keys, (std::vector<std::string>{"test.sigma3_kpa", "material.beta", "sample.size_m",
                                              "sample.seed"}));
  ASSERT_EQ(t.values.size(), 12u);
  EXPECT_EQ(t.values[0], (std::vector<std::string>{"100", "0", "[1.0,2.0,1.0]", "7"}));
  EXPECT_EQ(t.values[1][2], "[0.8,1.6,0.8]");
  EXPECT_EQ(t.values[2][1], "0.1");
  EXPECT_EQ(t.values[4][0], "200");
  const auto rows = build_sweep_rows("", {}, t);
  EXPECT_DOUBLE_EQ(rows[11].config.test.sigma3, 300e3);
  EXPECT_DOUBLE_EQ(rows[11].config.sample.size.x(), 0.8);
  EXPECT_EQ(rows[5].config.sample.seed, 7u);
}

TEST(SweepTable, ErrorsNameRowAndColumn) {
  EXPECT_NE(error_of([] {
              parse_sweep_csv("material.beta,test.sigma3_kpa\n0.1\n", "t.csv");
            }).find("t.csv row 0 (line 2): 1 value for 2 columns"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse_sweep_csv("material.betta\n0.1\n", "t.csv");
            }).find("column 1 'material.betta'"),
            std::string::npos);
  const SweepTable t =
      parse_sweep_csv("test.sigma3_kpa,material.mu_deg\n100,30\n200,-4\n", "t.csv");
  const std::string e = error_of([&] { build_sweep_rows("", {}, t); });
  EXPECT_NE(e.find("t.csv row 1 (line 3), column 2 'material.mu_deg': material.mu_deg = -4"),
            std::string::npos)
      << e;
  EXPECT_NE(error_of([] { parse_sweep_grid("material.beta = []\n", "g.toml"); }).find("empty list"),
            std::string::npos);
}

TEST(SweepTable, RowsOverAConfigInMemory) {
  TriaxConfig base = parse_config("", "d", {"material.mu_deg=25"});
  const SweepTable t = parse_sweep_csv("material.beta\n0.05\n0.1\n", "t.csv");
  const auto rows = build_sweep_rows(base, t);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[1].config.material.beta, 0.1);
  EXPECT_DOUBLE_EQ(rows[1].config.material.mu_deg, 25);
  EXPECT_EQ(row_dir_name(7), "row_0007");
}
