// Carrying a point from where a level can measure it to where it cannot. A free porosity
// below what the screen sample can be grown to (Labenne: 0.3828 for 2,129 spheres, where the
// full sample goes lower) has no screen test; instead of running the point on the full
// sample (a screen step then costs a full one), it is measured on the nearest sample the
// level has and carried to the point along a Jacobian of the residuals: r(u) = r(at) +
// J (u - at). Only within one difference step of that sample (`reach`, unit coordinates),
// where the Jacobian was measured; the full points of the space mapping then measure what
// the carry missed, as they measure the screen's bias.
#pragma once
#include <Eigen/Dense>
#include <map>
#include <vector>

#include "app/studies/calibration/search/problem.hpp"

namespace triax::studies::calibration {

class ReachCarry {
 public:
  // `rows`: the residual rows a carry moves (true per term; empty: all).
  explicit ReachCarry(std::vector<bool> rows = {}) : rows_(std::move(rows)) {}
  // The Jacobian (terms x parameters) the carries follow, and how far they may go. A carried
  // `centre` (a candidate of a level with these elastic measures) is carried again along the
  // new Jacobian and rescored, so that steps from it compare like with like.
  void set(const Eigen::MatrixXd& jacobian, double reach, const Objective& objective,
           Candidate* centre = nullptr, bool elastic = false);
  // Where a point that level L cannot grow is measured instead, and in `carry` what the
  // Jacobian adds to its residuals there; empty when no Jacobian was set or no sample of L
  // lies within reach.
  std::vector<double> from(SearchProblem& inner, const Level& L, const std::vector<double>& u,
                           Eigen::VectorXd& carry);
  int carried() const { return carried_; }  // points carried so far

 private:
  Eigen::VectorXd masked(Eigen::VectorXd v) const;  // rows not carried, and non-finite, zeroed

  std::vector<bool> rows_;
  Eigen::MatrixXd jacobian_;
  double reach_ = 0;
  int carried_ = 0;
  std::map<std::vector<double>, Eigen::VectorXd> steps_;  // carried point -> u - at
};

// A level whose points it cannot grow are carried (the staged strategy's space mapping, on
// the screen level): evaluate() at `level` measures such a point on the nearest sample the
// level has and adds the carry to every residual; a point out of every sample's reach, or
// before the first Jacobian, goes to the wrapped problem as it is (which runs it on the
// level above). Other levels pass through.
class CarriedProblem final : public ForwardingProblem {
 public:
  CarriedProblem(SearchProblem& inner, const Level& level)
      : ForwardingProblem(inner), level_(level) {}
  // As BlendedProblem::extrapolate_with: the carries' Jacobian, and the centre carried again.
  void extrapolate_with(const Eigen::MatrixXd& jacobian, double reach,
                        Candidate* centre = nullptr) {
    carry_.set(jacobian, reach, inner_.objective(), centre, level_.elastic);
  }
  std::vector<Candidate> evaluate(const std::string& phase, const Level& L,
                                  const std::vector<std::vector<double>>& us) override;

 private:
  const Level& level_;
  ReachCarry carry_;
};

// The largest coordinate difference.
double max_distance(const std::vector<double>& a, const std::vector<double>& b);
// A candidate's objective and largest term again, from its residuals, at the measures of an
// elastic or a full-strain level (its residuals changed: carried, or blended).
void rescore(const Objective& objective, Candidate& c, bool elastic, bool ok);

}  // namespace triax::studies::calibration
