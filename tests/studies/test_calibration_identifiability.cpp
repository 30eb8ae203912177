// What the targets identify (report/identifiability.hpp), against the analytic evaluator
// (analytic_evaluator.hpp): E = 40 MPa (kn / 1e9) alpha^0.15 ... and nu falls with
// ln(alpha). With E alone targeted, kn and alpha enter only through kn * alpha^0.15 (ln E
// linear in both log-scaled unit coordinates): one direction is pinned, the other free;
// alpha is free (kn makes up for it), kn is not (alpha's bounds end the trade). With E and
// nu, both are pinned. The Jacobian comes from the sensitivity runs (central differences) at the
// true point, as the calibration makes it; no engine run (a fixed packing).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "analytic_evaluator.hpp"
#include "app/studies/calibration/evaluation.hpp"
#include "app/studies/calibration/report/identifiability.hpp"
#include "app/studies/calibration/report/sensitivity.hpp"

using namespace triax;
using namespace triax::studies;
using namespace triax::studies::calibration;
using namespace triax::studies::testing;
namespace fs = std::filesystem;

namespace {

// The sensitivity runs around the true point against `target`; their identifiability.
Identifiability at_truth(const TargetTable& target, const std::string& name,
                         nlohmann::json* json = nullptr) {
  const fs::path dir = scratch_dir("ident_" + name);
  const TriaxConfig base = packing_config();
  const ParameterSpace space(base, {"kn", "alpha"}, {});
  const Objective objective(target, nullptr, 0.01, base.test.axial_strain_max);
  Journal journal((dir / "journal.jsonl").string(), "identifiability test");
  LevelSettings set;
  set.need_strength = false;
  const Log log(true, nullptr);
  Levels levels(base, set, dir, false, log);
  levels.prepare();
  CalibrationOptions opt;
  AnalyticEvaluator ev;
  Evaluation evaluation(space, objective, levels, ev, journal, opt, log);
  const Candidate best =
      evaluation.evaluate("refine", levels.full(), {space.to_unit({kTrueKn, kTrueAlpha})}).front();
  const SensitivityRuns sr = write_sensitivity(evaluation, levels, best, dir);
  const Identifiability id = identifiability_from_sensitivity(objective, sr);
  if (json) *json = identifiability_json(id, space, sr.centre.u, sr.level);
  fs::remove_all(dir);
  return id;
}

TargetTable e_only() {
  std::ostringstream csv;
  csv << "sigma3_kPa,young_modulus_MPa\n";
  for (double s3 : {100e3, 300e3})
    csv << s3 / 1e3 << ',' << model_e(kTrueKn, kTrueAlpha, s3, false) / 1e6 << '\n';
  return parse_target_table(csv.str(), "e_only.csv");
}

}  // namespace

TEST(CalibrationIdentifiability, AProductLeavesOneDirectionFree) {
  nlohmann::json j;
  const Identifiability id = at_truth(e_only(), "product", &j);
  ASSERT_TRUE(id.valid) << id.why;
  EXPECT_EQ(id.terms, 2);
  ASSERT_EQ(id.directions.size(), 2u);
  EXPECT_TRUE(id.directions[0].pinned);
  EXPECT_FALSE(id.directions[1].pinned);
  EXPECT_LT(id.directions[1].singular_value, 1e-6 * id.directions[0].singular_value);
  // The free direction keeps kn * alpha^0.15: d ln kn = -0.15 d ln alpha, in unit
  // coordinates scaled by each parameter's log range (kn base/20..base*20, alpha 0.005..1).
  const double lkn = std::log(400.0), lal = std::log(1 / 0.005);
  const Eigen::Vector2d v = id.directions[1].loading;
  EXPECT_NEAR(v[0] * lkn / (v[1] * lal), -0.15, 1e-3) << v.transpose();
  // Alone, each is held by E. With the other refitted within its bounds: alpha is free
  // (kn makes up for any alpha in its bounds by a factor 0.133 of the move), kn is not
  // (alpha would need 7.5 times kn's move, and its bounds end that), so kn stays pinned.
  for (const ParameterRange& p : id.parameters) {
    EXPECT_TRUE(std::isfinite(p.alone_lo) && std::isfinite(p.alone_hi));
    EXPECT_LT(p.alone_lo, 0);
    EXPECT_GT(p.alone_hi, 0);
    EXPECT_LE(p.profile_lo, p.alone_lo + 1e-12);
    EXPECT_GE(p.profile_hi, p.alone_hi - 1e-12);
  }
  EXPECT_EQ(id.parameters[1].verdict, "free");
  EXPECT_EQ(id.parameters[0].verdict, "pinned");
  EXPECT_GT(id.parameters[0].profile_hi - id.parameters[0].profile_lo,
            id.parameters[0].alone_hi - id.parameters[0].alone_lo + 0.1)
      << "alpha's trade widens kn's range";
  EXPECT_EQ(j["free"], nlohmann::json::array({"alpha"}));
  EXPECT_EQ(j["pinned"], nlohmann::json::array({"kn"}));
  EXPECT_EQ(j["directions"][1]["pinned"], false);
}

TEST(CalibrationIdentifiability, IndependentTargetsPinBoth) {
  nlohmann::json j;
  const Identifiability id = at_truth(analytic_target(), "independent", &j);
  ASSERT_TRUE(id.valid) << id.why;
  EXPECT_EQ(id.terms, 4);
  for (const IdentifiedDirection& d : id.directions) EXPECT_TRUE(d.pinned) << d.singular_value;
  EXPECT_NEAR(id.objective, 0, 1e-9);
  EXPECT_EQ(id.limit, 1.0);
  for (const ParameterRange& p : id.parameters) {
    EXPECT_EQ(p.verdict, "pinned");
    // Refitting the other can only widen a parameter's range.
    EXPECT_LE(p.profile_lo, p.alone_lo + 1e-12);
    EXPECT_GE(p.profile_hi, p.alone_hi - 1e-12);
  }
  EXPECT_EQ(j["pinned"].size(), 2u);
  // The range keeps the objective within tolerance: at its ends the linearised objective
  // is the limit. On kn alone: the two E terms move by d ln kn / 0.10 each, the two nu
  // terms not, so the mean square of the four is 1 at d ln kn = 0.10 sqrt 2.
  const double lkn = std::log(400.0);
  const double du = j["parameters"][0]["alone_unit"][1].get<double>();
  EXPECT_NEAR(du * lkn, 0.10 * std::sqrt(2.0), 1e-3);
}

TEST(CalibrationIdentifiability, ClosedFormJacobian) {
  // r = (u0 + u1, u0 + u1): rank one, the free direction (1, -1) / sqrt 2.
  Eigen::MatrixXd J(2, 2);
  J << 1, 1, 1, 1;
  const Identifiability id = analyse_identifiability(J, Eigen::Vector2d(0, 0), 2, {0.5, 0.5});
  ASSERT_TRUE(id.valid);
  EXPECT_NEAR(id.directions[0].singular_value, 2, 1e-12);
  EXPECT_NEAR(std::abs(id.directions[1].loading[0] + id.directions[1].loading[1]), 0, 1e-12);
  EXPECT_FALSE(id.directions[1].pinned);
  // Alone: |r|^2 / 2 = u^2 <= 1.
  EXPECT_NEAR(id.parameters[0].alone_hi, 1, 1e-12);
  EXPECT_EQ(id.parameters[0].verdict, "free");
  // Two independent columns and one the targets barely see (round-off of a zero effect):
  // the two are pinned, with the others refitted too; the third is free.
  Eigen::MatrixXd K(2, 3);
  K << 10, 0, 1e-17, 0, 10, 0;
  const Identifiability three =
      analyse_identifiability(K, Eigen::Vector2d(0.1, 0), 2, {0.5, 0.5, 0.5});
  ASSERT_TRUE(three.valid);
  EXPECT_EQ(three.parameters[0].verdict, "pinned");
  EXPECT_EQ(three.parameters[1].verdict, "pinned");
  EXPECT_EQ(three.parameters[2].verdict, "free");
  EXPECT_TRUE(three.directions[0].pinned && three.directions[1].pinned);
  EXPECT_FALSE(three.directions[2].pinned);
  const Identifiability none = analyse_identifiability(Eigen::MatrixXd(0, 2), {}, 0, {});
  EXPECT_FALSE(none.valid);
}
