// Candidates evaluated as batches: each candidate's test config at every target pressure
// (Levels), the tests the journal already holds replayed (an earlier session: "journal",
// this one: "reused"), the same test asked twice in a batch run once, the rest handed to
// the evaluator in one batch, longest first. Every finished test is appended to the journal
// as it ends, scored by the Objective, reported to the observer; the best candidate is
// tracked (the best on the full sample, else at any level, of the kind that decides).
#pragma once
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/studies/calibration/candidate.hpp"
#include "app/studies/calibration/evaluator.hpp"
#include "app/studies/calibration/journal.hpp"
#include "app/studies/calibration/levels.hpp"
#include "app/studies/calibration/log.hpp"
#include "app/studies/calibration/objective.hpp"
#include "app/studies/calibration/options.hpp"
#include "app/studies/calibration/parameter_space.hpp"
#include "app/studies/calibration/search/problem.hpp"

namespace triax::studies::calibration {

class Evaluation final : public SearchProblem {
 public:
  // Reads opt.budget_minutes, opt.stop and opt.events; everything must outlive this.
  // The calibration clock starts at the journal's last elapsed time.
  Evaluation(const ParameterSpace& space, const Objective& objective, Levels& levels,
             Evaluator& evaluator, Journal& journal, const CalibrationOptions& opt, Log log);

  std::vector<Candidate> evaluate(const std::string& phase, const Level& L,
                                  const std::vector<std::vector<double>>& us) override;
  std::vector<Candidate> evaluate_levels(const std::string& phase,
                                         const std::vector<const Level*>& levels,
                                         const std::vector<std::vector<double>>& us) override;
  bool reaches(const Level& L, const std::vector<double>& u) override;
  std::vector<double> nearest_in_reach(const Level& L, const std::vector<double>& u) override;
  bool out_of_time() const override;
  double seconds_left() const override;
  bool fits(double seconds) override;
  // The budget is spent: the clock passed it, or a batch that would have ended past it was
  // not started (fits()).
  bool budget_spent() const;
  size_t dimensions() const override { return space_.size(); }
  const Objective& objective() const override { return objective_; }
  const Log& log() const override { return log_; }
  void enter_phase(const std::string& phase, const std::string& level) override;

  // Called after every batch (the tables are rewritten then).
  std::function<void()> after_batch;
  // A candidate whose sample the asked level cannot grow is evaluated at the level above
  // (true, the search) or refused there (false: the reach, which measures one level).
  bool level_fallback = true;

  const ParameterSpace& space() const { return space_; }
  int workers() const { return ev_.workers(); }  // DEM tests the evaluator runs at once
  const std::vector<TestRecord>& tests() const { return tests_; }
  const std::vector<Candidate>& candidates() const { return candidates_; }
  // What the calibration would return now: the best on the full sample, else at any level.
  const Candidate& best() const { return best_full_.id >= 0 ? best_full_ : best_any_; }
  const Candidate& best_full() const { return best_full_; }
  // Whether candidates of this kind compete for the best (the full-strain levels when the
  // strength is targeted, the elastic ones otherwise).
  bool decisive(const Candidate& c) const { return c.elastic == !objective_.need_strength(); }
  int64_t runs() const { return runs_; }
  int64_t replayed() const { return replayed_; }
  int64_t reused() const { return reused_; }
  // Scores every candidate again with the objective as it is now (its weights changed: the
  // reach lowers those of unreachable targets) and tracks the best anew.
  void rescore();
  void add_runs(int64_t n) { runs_ += n; }     // tests run outside the batches (verification)
  double elapsed() const { return elapsed_; }  // of the last finished test, all sessions
  double now() const;                          // the calibration clock now

 private:
  void consider_best(const Candidate& c);
  bool budget_held_ = false;  // fits() refused a batch
  void notify_test(int64_t evaluation, const TestRecord& rec, const std::string& key,
                   const std::vector<CurvePoint>& curve) const;
  void notify_candidate(const Candidate& c) const;

  const ParameterSpace& space_;
  const Objective& objective_;
  Levels& levels_;
  Evaluator& ev_;
  Journal& journal_;
  const CalibrationOptions& opt_;
  Log log_;
  std::vector<TestRecord> tests_;
  std::vector<Candidate> candidates_;
  std::vector<std::vector<int64_t>> candidate_tests_;  // per candidate: tests_ index per row
  Candidate best_full_, best_any_;
  int64_t next_candidate_ = 0;
  int64_t runs_ = 0, replayed_ = 0, reused_ = 0;
  double offset_ = 0, elapsed_ = 0;
  std::chrono::steady_clock::time_point t_session_ = std::chrono::steady_clock::now();
};

}  // namespace triax::studies::calibration
