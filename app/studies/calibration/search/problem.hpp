// What a search strategy sees of the calibration: candidates (points in unit coordinates,
// [0, 1] per free parameter) evaluated as one batch at a fidelity level, the objective that
// scored them, the clock and the log. Evaluation (evaluation.hpp) is the calibration's; a
// test may implement it over a closed-form problem.
#pragma once
#include <algorithm>
#include <cmath>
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
  // The same with a level per point (levels[k] for us[k]): one batch, so that the workers
  // share the tests of both levels. This default runs one batch per level.
  virtual std::vector<Candidate> evaluate_levels(const std::string& phase,
                                                 const std::vector<const Level*>& levels,
                                                 const std::vector<std::vector<double>>& us);
  // Whether level L can grow the sample of the point u (a free porosity below what a small
  // sample reaches cannot); it may grow it to find out. Problems without samples: always.
  virtual bool reaches(const Level& /*L*/, const std::vector<double>& /*u*/) { return true; }
  // u with its sample coordinates (the free sample.* keys) moved to those of the nearest
  // sample level L already has, so that L reaches it without a growth; empty when L has none.
  // Problems without samples: u itself.
  virtual std::vector<double> nearest_in_reach(const Level& /*L*/, const std::vector<double>& u) {
    return u;
  }
  virtual bool out_of_time() const = 0;  // budget spent or stop requested
  // Seconds of the budget left on the calibration clock (infinite without a budget).
  virtual double seconds_left() const { return kInf; }
  // Whether work of that many seconds would end within the budget. When it would not, the
  // budget counts as spent from then on (out_of_time()): a strategy asks before a batch it
  // can size (the fast strategy's rounds), so that the budget is a wall, not a start line.
  virtual bool fits(double seconds) { return seconds <= seconds_left(); }
  virtual size_t dimensions() const = 0;  // free parameters
  virtual const Objective& objective() const = 0;
  virtual const Log& log() const = 0;
  // Tells the observer which phase (and level) the search enters.
  virtual void enter_phase(const std::string& phase, const std::string& level) = 0;
};

// A problem over another (a level made of two, a level whose points are carried): every
// member but the evaluations goes to the inner one; the wrapper evaluates.
class ForwardingProblem : public SearchProblem {
 public:
  explicit ForwardingProblem(SearchProblem& inner) : inner_(inner) {}
  bool reaches(const Level& L, const std::vector<double>& u) override {
    return inner_.reaches(L, u);
  }
  std::vector<double> nearest_in_reach(const Level& L, const std::vector<double>& u) override {
    return inner_.nearest_in_reach(L, u);
  }
  bool out_of_time() const override { return inner_.out_of_time(); }
  double seconds_left() const override { return inner_.seconds_left(); }
  bool fits(double seconds) override { return inner_.fits(seconds); }
  size_t dimensions() const override { return inner_.dimensions(); }
  const Objective& objective() const override { return inner_.objective(); }
  const Log& log() const override { return inner_.log(); }
  void enter_phase(const std::string& phase, const std::string& level) override {
    inner_.enter_phase(phase, level);
  }

 protected:
  SearchProblem& inner_;
};

// The budget as a wall for a search's rounds (a mapping round, a BOBYQA candidate, a
// surrogate batch): how long the last round took on the calibration clock, and whether
// another as long would end within the budget.
class RoundClock {
 public:
  explicit RoundClock(SearchProblem& problem) : problem_(problem) {}
  // Whether another round fits (the first always does); logs "<what>: ... ends at the
  // budget" when it does not, and the budget counts as spent from then on.
  bool fits_another(const std::string& what) {
    if (last_ <= 0 || problem_.fits(last_)) return true;
    const char* f =
        "%s: the last took %.0f s and %.0f s of the budget are left; it ends at the budget";
    problem_.log()(f, what.c_str(), last_, std::max(0.0, problem_.seconds_left()));
    return false;
  }
  void start() { started_ = problem_.seconds_left(); }
  void stop() {  // the round since start() is the last one (no budget: nothing to time)
    if (std::isfinite(started_)) last_ = started_ - problem_.seconds_left();
  }

 private:
  SearchProblem& problem_;
  double started_ = kInf;
  double last_ = 0;  // seconds; 0: no round timed yet
};

inline std::vector<Candidate> SearchProblem::evaluate_levels(
    const std::string& phase, const std::vector<const Level*>& levels,
    const std::vector<std::vector<double>>& us) {
  std::vector<Candidate> out(us.size());
  std::vector<bool> done(us.size(), false);
  for (size_t k = 0; k < us.size(); ++k) {
    if (done[k]) continue;
    std::vector<size_t> idx;
    std::vector<std::vector<double>> pts;
    for (size_t j = k; j < us.size(); ++j)
      if (!done[j] && levels[j] == levels[k]) {
        idx.push_back(j);
        pts.push_back(us[j]);
        done[j] = true;
      }
    std::vector<Candidate> res = evaluate(phase, *levels[k], pts);
    for (size_t j = 0; j < idx.size(); ++j) out[idx[j]] = std::move(res[j]);
  }
  return out;
}

}  // namespace triax::studies::calibration
