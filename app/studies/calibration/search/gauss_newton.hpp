// Levenberg-Marquardt-damped Gauss-Newton over some of the free parameters (unit
// coordinates) against some of the measures, at one level. The Jacobian is a
// forward-difference batch (every perturbation evaluated at once) unless the caller brings
// one; each step updates it by Broyden's rank-one formula, so a step costs one candidate.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "app/studies/calibration/search/problem.hpp"

namespace triax::studies::calibration {

// The forward differences' step in unit coordinates: above the DEM's scatter between
// neighbouring sets, small enough for the residuals to be near linear over it.
constexpr double kDifferenceStep = 0.06;

struct GaussNewtonStep {
  std::string phase;
  const Level* level = nullptr;
  std::vector<int> params;        // indices into the free parameters
  std::vector<Measure> measures;  // the table measures that count (curve terms by level)
  int max_iterations = 3;
  // In/out: the Jacobian (terms x parameters); a zero or missing one is measured first.
  Eigen::MatrixXd* jacobian = nullptr;
  // Added to every residual (or null): the screen level corrected towards the full one.
  const Eigen::VectorXd* shift = nullptr;
  // A trust region (or null): no point farther than `radius` from `centre` in any unit
  // coordinate.
  const std::vector<double>* centre = nullptr;
  double radius = 1;
};

// From `start` (evaluated at this level when its id >= 0 and its level is this one; else
// only its u is used). Returns the best candidate met (the start when nothing improved, or
// a failed start).
Candidate gauss_newton(SearchProblem& problem, const GaussNewtonStep& step, Candidate start);

}  // namespace triax::studies::calibration
