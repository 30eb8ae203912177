// A level made of two: E and nu from the full sample sheared to the elastic strain
// (full_elastic: the first 1 % of the full test, step for step, so E and nu are the full
// level's own), phi and psi from the screen sample. On Labenne a full test costs ~36 s and
// a full_elastic one ~2.5 s, a screen one ~5 s: a blended candidate costs a fifth of a full
// one and only its strength terms carry the screen sample's bias (phi +2 deg, psi +4.5 deg),
// which the space mapping's full points correct. The screen's E bias (+40-50 %) is gone.
//
// BlendedProblem wraps a SearchProblem: evaluate() at blend() runs both parts of every
// point in one batch (evaluate_levels) and returns one candidate per point whose residuals
// are the E/nu terms of the first and the rest of the second; every other level passes
// through. Both parts are the wrapped problem's candidates (candidates.csv lists them); the
// blended one is not, and never competes for the best: it is not the full level. A point
// whose screen sample cannot be grown (a porosity below what 2,129 spheres reach) does not
// pay for its strength part on the full sample (the level above, three full tests a point):
// once the caller has given a Jacobian (extrapolate_with), that part is measured on the
// nearest sample the screen has and carried to the point along the Jacobian's sample
// columns, when it lies within one difference step of it (where the Jacobian was measured);
// otherwise it is refused (not ok, nothing run). On Labenne the search's steps go below the
// screen's reach (porosity 0.3828) and were refused there; the full points then measure
// what the extrapolation missed, as they do the screen's bias.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "app/studies/calibration/search/problem.hpp"
#include "app/studies/calibration/search/reach_carry.hpp"

namespace triax::studies::calibration {

// Whether a term is the table's E or nu (the blended level takes those from the elastic part).
bool elastic_term(const ErrorTerm& t);

class BlendedProblem final : public ForwardingProblem {
 public:
  // `elastic` (full_elastic) gives E and nu, `strength` (screen) the other terms; both
  // must outlive this.
  BlendedProblem(SearchProblem& inner, const Level& elastic, const Level& strength);

  const Level& blend() const { return blend_; }
  // The blended residuals' Jacobian (terms x parameters, unit coordinates) that carries a
  // strength part from the nearest sample the screen has to a point it cannot grow, up to
  // `reach` in every sample coordinate. Points beyond, or before any, are refused. A carried
  // `centre` is carried again along the new Jacobian, so that steps from it compare like
  // with like.
  void extrapolate_with(const Eigen::MatrixXd& jacobian, double reach,
                        Candidate* centre = nullptr) {
    carry_.set(jacobian, reach, inner_.objective(), centre);
  }
  int extrapolated() const { return carry_.carried(); }  // blended points carried so far
  std::vector<Candidate> evaluate(const std::string& phase, const Level& L,
                                  const std::vector<std::vector<double>>& us) override;
  std::vector<Candidate> evaluate_levels(const std::string& phase,
                                         const std::vector<const Level*>& levels,
                                         const std::vector<std::vector<double>>& us) override;

 private:
  // The blended candidate of two parts at the same point (the strength part's terms plus
  // `carry`, its extrapolation; the point is the elastic part's).
  Candidate merge(const Candidate& elastic_part, const Candidate& strength_part,
                  const Eigen::VectorXd& carry) const;

  const Level& elastic_;
  const Level& strength_;
  Level blend_;
  ReachCarry carry_;  // points the screen cannot grow, carried along the rounds' Jacobian
};

}  // namespace triax::studies::calibration
