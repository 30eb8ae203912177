// triax calibrate's inputs: the target table (columns, weights, errors by line and column),
// the target curves (grouping, units, the misfit against a DEM curve) and the free-parameter space
// (names, default and given bounds, unit coordinates).
#include <gtest/gtest.h>

#include <cmath>

#include "app/formats/config_file.hpp"
#include "app/studies/calibration/parameter_space.hpp"
#include "app/studies/calibration/target_curves.hpp"
#include "app/studies/calibration/target_table.hpp"

using namespace triax;
using namespace triax::studies;

namespace {
std::string error_of(const std::string& text) {
  try {
    parse_target_table(text, "t.csv");
  } catch (const TargetError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(TargetTable, ReadsTheLabenneFile) {
  const TargetTable t = load_target_table(std::string(TRIAX_SOURCE_DIR) +
                                          "/assets/reference/labenne_sand_experiment.csv");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_DOUBLE_EQ(t.rows[1].sigma3, 200e3);
  EXPECT_DOUBLE_EQ(t.rows[1].get(Measure::E), 95.6e6);
  EXPECT_DOUBLE_EQ(t.rows[2].get(Measure::Nu), 0.38);
  EXPECT_DOUBLE_EQ(t.rows[0].get(Measure::Phi), 35.56);
  EXPECT_DOUBLE_EQ(t.rows[0].get(Measure::Psi), 11.096);
  EXPECT_TRUE(t.has(Measure::E) && t.has(Measure::Psi));
  EXPECT_EQ(t.ignored_columns.size(), 2u);  // initial_porosity, initial_unit_weight_kN_m3
  EXPECT_EQ(t.rows[0].line, 3);
}

TEST(TargetTable, SubsetsWeightsAndEmptyCells) {
  const TargetTable t = parse_target_table(
      "dilatancy_angle_deg,sigma3_kPa,weight_psi,weight\n12,100,2,0.5\n,200,,\n", "t.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_FALSE(t.has(Measure::E));
  EXPECT_TRUE(t.rows[0].has(Measure::Psi));
  EXPECT_FALSE(t.rows[1].has(Measure::Psi));
  EXPECT_DOUBLE_EQ(t.rows[0].w(Measure::Psi), 1.0);  // 2 * 0.5
  EXPECT_DOUBLE_EQ(t.rows[1].w(Measure::Psi), 1.0);
}

TEST(TargetTable, ErrorsNameLineAndColumn) {
  EXPECT_EQ(error_of("sigma3_kPa,poisson_ratio\n100,0.3\n100,0.2\n"),
            "t.csv:3: column 1 (sigma3_kPa): sigma3 = 100 kPa appears twice (first on line 2)");
  EXPECT_EQ(error_of("sigma3_kPa,young_modulus_MPa\n100,-5\n"),
            "t.csv:2: column 2 (young_modulus_MPa): the Young modulus must be > 0 MPa, got -5");
  EXPECT_EQ(error_of("sigma3_kPa,young_modulus_MPa\n100,6O\n"),
            "t.csv:2: column 2 (young_modulus_MPa): expected a number, got '6O'");
  EXPECT_NE(error_of("# c\nyoung_modulus_MPa\n60\n")
                .find("t.csv:2: the header has no column 'sigma3_kPa'"),
            std::string::npos);
  EXPECT_EQ(error_of("sigma3_kPa,young_modulus_MPa\n100,60,7\n"),
            "t.csv:2: column 3: 3 fields, but the header (line 1) has 2");
  EXPECT_NE(error_of("sigma3_kPa,weight_E,poisson_ratio\n100,1,0.3\n").find("column 2 (weight_E)"),
            std::string::npos);
  EXPECT_NE(error_of("sigma3_kPa,peak_friction_angle_deg\n100,95\n").find("(0, 90)"),
            std::string::npos);
  EXPECT_NE(error_of("sigma3_kPa,young_modulus_MPa\n").find("no data rows"), std::string::npos);
  // Found by fuzz_calibration_target: values finite in the file's units but not in SI.
  EXPECT_EQ(error_of("sigma3_kPa,young_modulus_MPa\n1e306,60\n"),
            "t.csv:2: column 1 (sigma3_kPa): sigma3 = 1e306 kPa is too large");
  EXPECT_EQ(error_of("sigma3_kPa,young_modulus_MPa\n100,1e305\n"),
            "t.csv:2: column 2 (young_modulus_MPa): the Young modulus 1e305 MPa is too large");
  EXPECT_NE(error_of("sigma3_kPa,young_modulus_MPa,weight_E,weight\n100,60,1e200,1e200\n")
                .find("t.csv:2: the row's weight times a measure's weight is too large"),
            std::string::npos);
}

TEST(ParameterSpace, NamesBoundsAndUnitCoordinates) {
  const TriaxConfig base = parse_config("", "<defaults>");
  const ParameterSpace s(base, {"kn", "mu", "material.beta"}, {"mu=20:40"});
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.params()[0].key, "material.kn_pa");
  EXPECT_TRUE(s.params()[0].log_scale);
  EXPECT_DOUBLE_EQ(s.params()[0].lo, base.material.kn / 20);
  EXPECT_DOUBLE_EQ(s.params()[1].lo, 20);
  EXPECT_DOUBLE_EQ(s.params()[1].hi, 40);
  // The log coordinate: kn * 20 is at u = 1, kn at u = 0.5.
  const std::vector<double> u = s.to_unit(s.start());
  EXPECT_NEAR(u[0], 0.5, 1e-12);
  EXPECT_NEAR(u[1], 0.5, 1e-12);
  const std::vector<double> x = s.from_unit({1.0, 0.0, 0.25});
  EXPECT_NEAR(x[0], base.material.kn * 20, 1e-3);
  EXPECT_DOUBLE_EQ(x[1], 20);
  EXPECT_DOUBLE_EQ(x[2], 0.25);
  const TriaxConfig c = s.apply(x);
  EXPECT_NEAR(c.material.kn, base.material.kn * 20, 1e-3);
  EXPECT_DOUBLE_EQ(c.material.mu_deg, 20);
  EXPECT_DOUBLE_EQ(c.material.beta, 0.25);
  EXPECT_DOUBLE_EQ(c.material.alpha, base.material.alpha);  // not free: untouched
}

TEST(ParameterSpace, RefusesBadNamesAndBounds) {
  const TriaxConfig base = parse_config("", "<defaults>");
  auto msg = [&](std::vector<std::string> f, std::vector<std::string> b) {
    try {
      ParameterSpace s(base, f, b);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(msg({"kappa"}, {}).find("unknown free parameter 'kappa'"), std::string::npos);
  EXPECT_NE(msg({"kn", "material.kn_pa"}, {}).find("named twice"), std::string::npos);
  EXPECT_NE(msg({"kn"}, {"alpha=0.01:0.1"}).find("not a free parameter"), std::string::npos);
  EXPECT_NE(msg({"kn"}, {"kn=2:1"}).find("is empty"), std::string::npos);
  EXPECT_NE(msg({"kn"}, {"kn=0:1e9"}).find("material.kn_pa"), std::string::npos);  // kn > 0
  EXPECT_EQ(msg({"test.inertial_number"}, {}), "");  // any other numeric key is accepted
  // The target sets the pressures (a free sigma3 would be overwritten by every test); a seed
  // or a count would fit the sample's noise.
  for (const char* k : {"test.sigma3_kpa", "sample.seed", "sample.count"})
    EXPECT_NE(msg({"kn", k}, {}).find(std::string("'") + k + "' cannot be calibrated"),
              std::string::npos)
        << k;
}

TEST(ParameterSpace, PorosityIsTheSamplesWithBoundsTheConfigAccepts) {
  const TriaxConfig base = parse_config("", "<defaults>");
  const ParameterSpace s(base, {"porosity"}, {});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s.params()[0].key, "sample.porosity");
  EXPECT_FALSE(s.params()[0].log_scale);
  EXPECT_EQ(s.params()[0].lo, 0.36);
  EXPECT_EQ(s.params()[0].hi, 0.46);
  EXPECT_EQ(s.apply({0.43}).sample.porosity, 0.43);
}

TEST(ParameterSpace, HertzMindlinKeysHaveValidDefaultBounds) {
  const TriaxConfig base = parse_config("", "<defaults>", {"material.contact_law=hertz_mindlin"});
  const ParameterSpace s(base, {"young", "poisson"}, {});  // threw for poisson (2.5 > 0.5)
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.params()[0].key, "material.young_pa");
  EXPECT_TRUE(s.params()[0].log_scale);
  EXPECT_DOUBLE_EQ(s.params()[0].lo, base.material.young / 10);
  EXPECT_EQ(s.params()[1].key, "material.poisson");
  EXPECT_DOUBLE_EQ(s.params()[1].lo, 0.05);
  EXPECT_DOUBLE_EQ(s.params()[1].hi, 0.45);
  const TriaxConfig c = s.apply(s.from_unit({0.5, 1.0}));
  EXPECT_DOUBLE_EQ(c.material.poisson, 0.45);
}

TEST(TargetCurves, GroupsPointsByPressureInSiUnits) {
  const TargetCurves t = parse_target_curves(
      "# two tests\n"
      "sigma3_kPa,axial_strain,deviator_kPa,volumetric_strain,who\n"
      "100,0,0,0,lab\n"
      "200,0,0,,lab\n"
      "100,0.001,60,0.0006,lab\n"
      "200,0.002,170,,lab\n"
      "100,0.002,110,-0.0002,lab\n",
      "c.csv");
  ASSERT_EQ(t.curves.size(), 2u);
  const TargetCurve& a = t.curves[0];
  EXPECT_DOUBLE_EQ(a.sigma3, 100e3);
  EXPECT_EQ(a.first_line, 3);
  ASSERT_EQ(a.eps1.size(), 3u);
  EXPECT_DOUBLE_EQ(a.value[0][2], 110e3);  // kPa in, Pa inside
  EXPECT_DOUBLE_EQ(a.scale(CurveQuantity::Deviator), 110e3);
  EXPECT_DOUBLE_EQ(a.scale(CurveQuantity::Volumetric), 0.0008);  // range 0.0006 - (-0.0002)
  const TargetCurve* b = t.at(200e3);
  ASSERT_NE(b, nullptr);
  EXPECT_TRUE(b->has(CurveQuantity::Deviator));
  EXPECT_FALSE(b->has(CurveQuantity::Volumetric));  // empty cells: not measured
  EXPECT_EQ(t.at(300e3), nullptr);
  // The table gains the curves' pressures it lacks, with no table target there.
  TargetTable table = parse_target_table("sigma3_kPa,young_modulus_MPa\n200,90\n", "t.csv");
  add_curve_pressures(table, t);
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(table.rows[1].sigma3, 100e3);
  EXPECT_FALSE(table.rows[1].has(Measure::E));
}

TEST(TargetCurves, MisfitIsTheRmsOverTheReachedPointsOverTheScale) {
  // DEM: q = 10 MPa * eps1 recorded every 0.2 % to 1 %; measured: 1.1 times that at
  // 0.25, 0.5, 0.75, 1 % and at 1.5 % (beyond the DEM curve: not compared).
  std::vector<CurvePoint> dem;
  for (int i = 0; i <= 5; ++i) {
    CurvePoint p;
    p.eps1 = 0.002 * i;
    p.q = 1e7 * p.eps1;
    p.epsv = 0.5 * p.eps1;
    dem.push_back(p);
  }
  std::string text = "sigma3_kPa,axial_strain,deviator_kPa,volumetric_strain\n";
  const double e[] = {0.0025, 0.005, 0.0075, 0.01, 0.015};
  for (double x : e)
    text += "100," + std::to_string(x) + "," + std::to_string(1.1 * 1e4 * x) + "," +
            std::to_string(0.5 * x) + "\n";
  const TargetCurves t = parse_target_curves(text, "c.csv");
  int n = 0;
  const double m = curve_misfit(t.curves[0], CurveQuantity::Deviator, dem, &n);
  EXPECT_EQ(n, 4);
  double ss = 0;
  for (int i = 0; i < 4; ++i) ss += std::pow(0.1 * 1e7 * e[i], 2);
  const double scale = 1.1 * 1e7 * 0.015;  // the largest measured q, the unreached one too
  EXPECT_NEAR(m, std::sqrt(ss / 4) / scale, 1e-6 * m);
  // epsv measured as the DEM gives it: no misfit (interpolation of a line is exact).
  EXPECT_NEAR(curve_misfit(t.curves[0], CurveQuantity::Volumetric, dem), 0.0, 1e-6);
  // A DEM curve that reaches only one measured point: no misfit.
  dem.resize(2);  // to eps1 = 0.2 %
  EXPECT_TRUE(std::isnan(curve_misfit(t.curves[0], CurveQuantity::Deviator, dem)));
}

TEST(TargetCurves, ErrorsNameLineAndColumn) {
  auto error_of = [](const std::string& text) -> std::string {
    try {
      parse_target_curves(text, "c.csv");
    } catch (const TargetError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("sigma3_kPa,deviator_kPa\n1,2\n")
                .find("c.csv:1: the header has no column "
                      "'axial_strain'"),
            std::string::npos);
  EXPECT_NE(error_of("sigma3_kPa,axial_strain,deviator_kPa\n100,0,0\n100,0,5\n")
                .find("c.csv:3: column 2 (axial_strain): the axial strain must rise"),
            std::string::npos);
  EXPECT_NE(error_of("sigma3_kPa,axial_strain,deviator_kPa\n-5,0,0\n")
                .find("c.csv:2: column 1 (sigma3_kPa): sigma3 must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of("sigma3_kPa,axial_strain,volumetric_strain\n100,0,0\n100,0.01,3\n")
                .find("c.csv:3: column 3 (volumetric_strain): the volumetric strain must be in"),
            std::string::npos);
  EXPECT_NE(error_of("sigma3_kPa,axial_strain,deviator_kPa\n100,0,0\n100,0.01,1e306\n")
                .find("c.csv:3: column 3 (deviator_kPa): the deviator 1e306 kPa is too large"),
            std::string::npos);
  EXPECT_NE(error_of("sigma3_kPa,axial_strain,deviator_kPa\n100,0,\n")
                .find("c.csv:2: a point "
                      "with neither"),
            std::string::npos);
}
