// What a search strategy sees of the calibration: candidates (points in unit coordinates,
// [0, 1] per free parameter) evaluated as one batch at a fidelity level, the objective that
// scored them, the clock and the log. Evaluation (evaluation.hpp) is the calibration's; a
// test may implement it over a closed-form problem.
#pragma once
#include <string>
#include <vector>

#include "app/studies/calibration/candidate.hpp"
#include "app/studies/calibration/levels.hpp"
#include "app/studies/calibration/log.hpp"
#include "app/studies/calibration/objective.hpp"

namespace triax::studies::calibration {

class SearchProblem {
 public:
  virtual ~SearchProblem() = default;
  // One candidate per point, in order (u clamped to [0, 1]); all evaluated at once.
  virtual std::vector<Candidate> evaluate(const std::string& phase, const Level& L,
                                          const std::vector<std::vector<double>>& us) = 0;
  virtual bool out_of_time() const = 0;   // budget spent or stop requested
  virtual size_t dimensions() const = 0;  // free parameters
  virtual const Objective& objective() const = 0;
  virtual const Log& log() const = 0;
  // Tells the observer which phase (and level) the search enters.
  virtual void enter_phase(const std::string& phase, const std::string& level) = 0;
};

}  // namespace triax::studies::calibration
