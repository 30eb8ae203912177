// The plot widget's axis maths (nice ticks, ranges, labels) and the reference CSVs.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app/studio/plot_axis.hpp"
#include "app/studio/reference_data.hpp"

using namespace triax::studio;

TEST(PlotAxis, NiceNumbers) {
  EXPECT_DOUBLE_EQ(nice_number(0.15, false), 0.2);
  EXPECT_DOUBLE_EQ(nice_number(0.17, true), 0.2);
  EXPECT_DOUBLE_EQ(nice_number(0.04, true), 0.05);
  EXPECT_DOUBLE_EQ(nice_number(7.3, true), 10);
  EXPECT_DOUBLE_EQ(nice_number(3.1, false), 5);
  EXPECT_DOUBLE_EQ(nice_number(1.0, false), 1);
  EXPECT_DOUBLE_EQ(nice_number(2300, true), 2000);
  EXPECT_DOUBLE_EQ(nice_number(-1, true), 1);  // degenerate input: a usable step
}

TEST(PlotAxis, TicksCoverAndAreRound) {
  // A q-eps1 curve in % strain and kPa.
  const AxisTicks x = nice_ticks({0, 15}, 6);
  EXPECT_DOUBLE_EQ(x.lo, 0);
  EXPECT_DOUBLE_EQ(x.hi, 16);
  EXPECT_DOUBLE_EQ(x.step, 2);
  EXPECT_EQ(x.values.size(), 9u);
  EXPECT_EQ(x.decimals, 0);

  const AxisTicks q = nice_ticks({-3.2, 287.0}, 5);
  EXPECT_DOUBLE_EQ(q.step, 50);
  EXPECT_DOUBLE_EQ(q.lo, -50);
  EXPECT_DOUBLE_EQ(q.hi, 300);
  EXPECT_LE(q.lo, -3.2);
  EXPECT_GE(q.hi, 287.0);

  // Volumetric strain in %, small and negative: decimals follow the step.
  const AxisTicks v = nice_ticks({-0.83, 0.21}, 5);
  EXPECT_DOUBLE_EQ(v.step, 0.2);
  EXPECT_EQ(v.decimals, 1);
  EXPECT_NEAR(v.lo, -1.0, 1e-12);
  EXPECT_NEAR(v.hi, 0.4, 1e-12);
  for (double t : v.values) EXPECT_NEAR(std::remainder(t, v.step), 0, 1e-9) << t;
  // Zero is printed as 0, never -0.0 or 1e-17.
  bool has_zero = false;
  for (double t : v.values)
    if (t == 0) has_zero = true;
  EXPECT_TRUE(has_zero);
  EXPECT_EQ(format_tick(v.values[5], v.decimals), "0.0");
}

TEST(PlotAxis, TicksWithinKeepTheRange) {
  const AxisTicks t = ticks_within({0.13, 0.97}, 4);
  EXPECT_DOUBLE_EQ(t.lo, 0.13);
  EXPECT_DOUBLE_EQ(t.hi, 0.97);
  ASSERT_FALSE(t.values.empty());
  EXPECT_GE(t.values.front(), 0.13);
  EXPECT_LE(t.values.back(), 0.97);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
}

TEST(PlotAxis, DataRangeIgnoresNanAndDegenerate) {
  const std::vector<double> v = {NAN, 2.0, 5.0, INFINITY, -1.0};
  const AxisRange r = data_range(v);
  EXPECT_DOUBLE_EQ(r.lo, -1);
  EXPECT_DOUBLE_EQ(r.hi, 5);
  const std::vector<double> pos = {2.0, 3.0};
  EXPECT_DOUBLE_EQ(data_range(pos, true).lo, 0);

  const AxisRange empty = data_range(std::vector<double>{});
  EXPECT_TRUE(empty.valid());
  const AxisRange nan_only = data_range(std::vector<double>{NAN, NAN});
  EXPECT_TRUE(nan_only.valid());
  const AxisRange flat = data_range(std::vector<double>{100e3, 100e3});
  EXPECT_LT(flat.lo, 100e3);
  EXPECT_GT(flat.hi, 100e3);
  const AxisRange zero = data_range(std::vector<double>{0.0});
  EXPECT_TRUE(zero.valid());

  // Invalid ranges still give finite, increasing ticks.
  const AxisTicks t = nice_ticks({5, 5}, 5);
  EXPECT_LT(t.lo, t.hi);
  EXPECT_GE(t.values.size(), 2u);
  const AxisTicks u = nice_ticks({NAN, NAN}, 5);
  EXPECT_TRUE(std::isfinite(u.lo) && std::isfinite(u.hi) && u.lo < u.hi);

  const AxisRange p = padded({0, 10}, 0.05);
  EXPECT_DOUBLE_EQ(p.lo, -0.5);
  EXPECT_DOUBLE_EQ(p.hi, 10.5);
  const AxisRange m = merge_ranges({0, 1}, {-2, 0.5});
  EXPECT_DOUBLE_EQ(m.lo, -2);
  EXPECT_DOUBLE_EQ(m.hi, 1);
}

TEST(PlotAxis, FormatAndMap) {
  EXPECT_EQ(format_tick(0.05, 2), "0.05");
  EXPECT_EQ(format_tick(150, 0), "150");
  EXPECT_EQ(format_tick(2.5e7, 0), "2.5e7");
  EXPECT_EQ(format_tick(1.5e9, 0), "1.5e9");
  EXPECT_EQ(format_tick(-3e-6, 0), "-3e-6");
  EXPECT_EQ(format_tick(1e10, 0), "1e10");
  EXPECT_EQ(format_tick(-0.5, 1), "-0.5");
  EXPECT_DOUBLE_EQ(map_linear(5, 0, 10, 100, 200), 150);
  EXPECT_DOUBLE_EQ(map_linear(0, 0, 10, 300, 100), 300);  // y axes run upwards
}

TEST(ReferenceData, ParsesAndInterpolates) {
  const std::string csv =
      "# comment\n"
      "sigma3_kPa,young_modulus_MPa,poisson_ratio,peak_friction_angle_deg,dilatancy_angle_deg\n"
      "200,95.5,0.274,34.01,10.91\n"
      "100,63.3,0.289,35.43,11.2\n";
  const ReferenceSet s = parse_reference_csv(csv, "paper", "test.csv");
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(s.rows[0].sigma3_kpa, 100);  // sorted
  bool exact = false;
  auto r = s.at(100, &exact);
  ASSERT_TRUE(r);
  EXPECT_TRUE(exact);
  EXPECT_DOUBLE_EQ(r->young_mpa, 63.3);
  r = s.at(150, &exact);
  EXPECT_FALSE(exact);
  EXPECT_NEAR(r->young_mpa, 79.4, 1e-9);
  EXPECT_DOUBLE_EQ(s.at(50)->young_mpa, 63.3);  // clamped
  EXPECT_THROW(parse_reference_csv("a,b\n1,2\n", "x", "bad.csv"), std::runtime_error);
  EXPECT_THROW(parse_reference_csv(csv + "300,x,0.3,34,11\n", "x", "bad.csv"), std::runtime_error);
}

TEST(ReferenceData, ShippedAssetsLoad) {
  const auto lab = load_reference_csv(
      std::string(TRIAX_ASSETS_DIR) + "/reference/labenne_sand_experiment.csv", "lab");
  const auto paper = load_reference_csv(
      std::string(TRIAX_ASSETS_DIR) + "/reference/paper_dem_results.csv", "paper");
  ASSERT_EQ(lab.rows.size(), 3u);
  ASSERT_EQ(paper.rows.size(), 3u);
  EXPECT_NEAR(paper.at(300)->phi_deg, 34.71, 1e-9);
  // phi = 35.43 deg at 100 kPa: q_peak = 2 sin/(1 - sin) sigma3 = 275.9 kPa.
  EXPECT_NEAR(peak_deviator_from_phi(35.43, 100e3) / 1e3, 275.9, 0.1);
  EXPECT_LT(dilatant_slope_from_psi(11.2), 0);
}
