// What the targets identify at the calibrated point. From the Jacobian of the normalised
// residuals (each error term in its tolerances, weighted; parameters in unit coordinates,
// the bounds' log/linear scale): its singular values and right singular vectors say which
// combinations of parameters the targets pin down and which they leave free, and per
// parameter the range that keeps the objective within its tolerance. Linearised: the
// residuals are taken as r + J du, so the ranges are a first-order statement around the
// result, not a search.
//
// The tolerance: the objective (weighted mean square of the terms) may rise to
// limit = max(1, 2 f0): every term within tolerance on average, or, where the result is
// already above that, twice its own objective. A direction is pinned when moving along it
// by half the bounds' unit range (0.5) takes the objective past the limit, free otherwise.
// Per parameter, two ranges: alone (the others held at the result) and with the others
// re-fitted within their bounds (profile: the others absorb what they can); a parameter is
// pinned when its profile range ends inside its bounds on both sides, free when it reaches
// both (the targets cannot tell its values apart: another parameter makes up for it).
#pragma once
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/studies/calibration/objective.hpp"
#include "app/studies/calibration/parameter_space.hpp"
#include "app/studies/calibration/report/sensitivity.hpp"

namespace triax::studies::calibration {

struct IdentifiedDirection {
  double singular_value = 0;
  Eigen::VectorXd loading;  // unit right singular vector (the sign: largest entry > 0)
  double half_width = 0;    // unit-coordinate move along it to the limit (inf: none)
  bool pinned = false;
};

struct ParameterRange {
  // Unit-coordinate moves from the result: alone may be +-inf (not clipped to the bounds),
  // profile is clipped to them.
  double alone_lo = 0, alone_hi = 0, profile_lo = 0, profile_hi = 0;
  std::string verdict;  // "pinned", "free", "pinned below" / "pinned above" (one side)
};

struct Identifiability {
  bool valid = false;
  std::string why;  // when not valid
  int terms = 0;    // rows of the Jacobian (terms measured at the centre and every move)
  double objective = 0, limit = 1;
  std::vector<IdentifiedDirection> directions;  // largest singular value first
  std::vector<ParameterRange> parameters;
};

// J: terms x parameters, d r / d u; r: the residuals at the result; weight_sum: the sum of
// the rows' weights (the objective is |r|^2 / weight_sum); u: the result in unit
// coordinates (the ranges' verdicts look at the bounds 0 and 1).
Identifiability analyse_identifiability(const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                                        double weight_sum, const std::vector<double>& u);

// The Jacobian from the sensitivity runs (central differences, one-sided at a bound) over
// the terms every run measured; invalid when a parameter has no completed move.
Identifiability identifiability_from_sensitivity(const Objective& objective,
                                                 const SensitivityRuns& runs);

// report.json's "identifiability"; values in the config's units.
nlohmann::json identifiability_json(const Identifiability& id, const ParameterSpace& space,
                                    const std::vector<double>& u, const std::string& level);
// A few lines for the printed summary: each direction with its main loadings, each
// parameter's verdict and profile range.
std::vector<std::string> identifiability_lines(const Identifiability& id,
                                               const ParameterSpace& space,
                                               const std::vector<double>& u);

}  // namespace triax::studies::calibration
