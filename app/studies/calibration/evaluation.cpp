#include "app/studies/calibration/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "app/formats/config_file.hpp"
#include "engine/error.hpp"

namespace triax::studies::calibration {

namespace {
std::string fmtg(double v, int digits = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}
}  // namespace

Evaluation::Evaluation(const ParameterSpace& space, const Objective& objective, Levels& levels,
                       Evaluator& evaluator, Journal& journal, const CalibrationOptions& opt,
                       Log log)
    : space_(space),
      objective_(objective),
      levels_(levels),
      ev_(evaluator),
      journal_(journal),
      opt_(opt),
      log_(log),
      offset_(journal.resumed() ? journal.last_elapsed() : 0) {}

double Evaluation::now() const {
  return offset_ +
         std::chrono::duration<double>(std::chrono::steady_clock::now() - t_session_).count();
}

bool Evaluation::reaches(const Level& L, const std::vector<double>& u) {
  std::vector<double> v = u;
  for (double& x : v) x = std::clamp(x, 0.0, 1.0);
  try {
    return L.full || levels_.reaches(L, space_.apply(space_.from_unit(v)));
  } catch (const ConfigError&) {
    return true;  // evaluate() refuses it and says why
  }
}

std::vector<double> Evaluation::nearest_in_reach(const Level& L, const std::vector<double>& u) {
  const std::vector<std::string>& keys = levels_.sample_keys();
  if (L.full || keys.empty()) return u;
  std::vector<int> dims;
  for (const std::string& k : keys) dims.push_back(space_.index_of_key(k));
  const std::vector<double> values = space_.from_unit(u);
  std::vector<double> best;
  double best_d = kInf;
  for (const std::vector<double>& g : levels_.grown(L)) {
    std::vector<double> v = values;
    for (size_t k = 0; k < dims.size(); ++k) v[size_t(dims[k])] = g[k];
    const std::vector<double> w = space_.to_unit(v);
    // Only the sample coordinates move: the others stay u's, bit for bit.
    std::vector<double> at = u;
    double d = 0;
    for (int p : dims) {
      at[size_t(p)] = w[size_t(p)];
      d += (at[size_t(p)] - u[size_t(p)]) * (at[size_t(p)] - u[size_t(p)]);
    }
    if (d < best_d) best_d = d, best = std::move(at);
  }
  return best;
}

bool Evaluation::out_of_time() const {
  return (opt_.stop && opt_.stop->load()) || budget_spent();
}

bool Evaluation::budget_spent() const {
  return budget_held_ || elapsed_ > opt_.budget_minutes * 60;
}

double Evaluation::seconds_left() const {
  return opt_.budget_minutes * 60 - now();
}

bool Evaluation::fits(double seconds) {
  if (seconds <= seconds_left()) return true;
  budget_held_ = true;
  return false;
}

void Evaluation::enter_phase(const std::string& phase, const std::string& level) {
  if (opt_.events && opt_.events->on_phase) opt_.events->on_phase(phase, level);
}

void Evaluation::notify_test(int64_t evaluation, const TestRecord& rec, const std::string& key,
                             const std::vector<CurvePoint>& curve) const {
  if (!opt_.events || !opt_.events->on_test) return;
  CalibrationTestEvent e;
  e.evaluation = evaluation;
  e.candidate = rec.candidate;
  e.phase = rec.phase;
  e.level = rec.level;
  e.source = rec.source;
  e.key = key;
  e.params = rec.params;
  e.sigma3 = rec.sigma3;
  e.ok = rec.result.ok;
  e.error = rec.result.error;
  e.summary = rec.result.summary;
  e.error_terms = rec.error;
  e.curve_terms = rec.curve_error;
  e.wall_seconds = rec.result.wall_seconds;
  e.elapsed = rec.elapsed;
  e.curve = curve;
  opt_.events->on_test(e);
}

void Evaluation::notify_candidate(const Candidate& c) const {
  if (!opt_.events || !opt_.events->on_candidate) return;
  CalibrationCandidateEvent e;
  e.candidate = c.id;
  e.phase = c.phase;
  e.level = c.level;
  e.x = c.x;
  e.ok = c.ok;
  e.decisive = decisive(c);
  e.objective = c.objective;
  e.largest_term = c.max_term;
  const Candidate& b = best();
  e.best_candidate = b.id;
  e.best_objective = b.id >= 0 ? b.objective : kInf;
  e.best_x = b.x;
  e.elapsed = c.elapsed;
  opt_.events->on_candidate(e);
}

void Evaluation::consider_best(const Candidate& c) {
  if (!c.ok) return;
  // Candidates of one kind compare with each other: the best of the highest fidelity wins.
  if (c.full && decisive(c) && (best_full_.id < 0 || c.objective < best_full_.objective))
    best_full_ = c;
  if (decisive(c) && (best_any_.id < 0 || c.objective < best_any_.objective)) best_any_ = c;
}

void Evaluation::rescore() {
  best_full_ = best_any_ = Candidate{};
  for (size_t k = 0; k < candidates_.size(); ++k) {
    std::vector<const TestRecord*> per_row;
    for (int64_t t : candidate_tests_[k]) per_row.push_back(t >= 0 ? &tests_[t] : nullptr);
    objective_.score(candidates_[k], per_row);
    consider_best(candidates_[k]);
  }
}

std::vector<Candidate> Evaluation::evaluate(const std::string& phase, const Level& L,
                                            const std::vector<std::vector<double>>& us) {
  return evaluate_levels(phase, std::vector<const Level*>(us.size(), &L), us);
}

std::vector<Candidate> Evaluation::evaluate_levels(const std::string& phase,
                                                   const std::vector<const Level*>& asked,
                                                   const std::vector<std::vector<double>>& us) {
  const TargetTable& target = objective_.target();
  const bool curves = objective_.curves() != nullptr;
  std::vector<Candidate> cands;
  std::vector<EvalJob> jobs;
  std::vector<std::pair<size_t, size_t>> job_slot;  // (candidate, row) per job
  std::vector<std::string> job_keys;                // the journal's key per job
  std::map<std::string, size_t> key_to_job;
  // Per candidate and row: the test's index in tests_; -1 none; -2 - j the same test as job j.
  std::vector<std::vector<int64_t>> test_of(us.size(),
                                            std::vector<int64_t>(target.rows.size(), -1));
  // Per candidate the level it is evaluated at: L, or the level above when L cannot grow
  // the candidate's sample (the screen sample jams before porosities the full one reaches).
  std::vector<const Level*> at = asked;
  for (size_t k = 0; k < us.size(); ++k) {
    const Level& L = *asked[k];
    Candidate c;
    c.id = next_candidate_++;
    c.phase = phase;
    c.u = us[k];
    for (double& v : c.u) v = std::clamp(v, 0.0, 1.0);
    c.x = space_.from_unit(c.u);
    c.r = Eigen::VectorXd::Constant(objective_.size(), kNan);
    TriaxConfig cfg;
    bool valid = true;
    try {
      const TriaxConfig applied = space_.apply(c.x);
      at[k] = &levels_.reachable(L, applied);
      if (at[k] != &L && !level_fallback) {
        log_("candidate %lld: the %s level cannot grow its sample; not run", (long long)c.id,
             L.name.c_str());
        at[k] = &L;
        valid = false;
      } else {
        if (at[k] != &L)
          log_("candidate %lld: the %s level cannot grow its sample; evaluated at the %s level",
               (long long)c.id, L.name.c_str(), at[k]->name.c_str());
        cfg = levels_.config(*at[k], applied);
      }
    } catch (const ConfigError& e) {
      log_("candidate %lld refused by the config's validation: %s", (long long)c.id, e.what());
      valid = false;
    } catch (const SimulationError& e) {
      log_("candidate %lld: its sample could not be generated: %s", (long long)c.id, e.what());
      valid = false;
    }
    c.level = at[k]->name;
    c.full = at[k]->full;
    c.elastic = at[k]->elastic;
    for (size_t r = 0; r < target.rows.size() && valid; ++r) {
      TriaxConfig tc = cfg;
      tc.test.sigma3 = target.rows[r].sigma3;
      const std::string key = journal_.key(at[k]->name, tc);
      TestRecord rec;
      rec.candidate = c.id;
      rec.phase = phase;
      rec.level = at[k]->name;
      rec.params = c.x;
      rec.sigma3 = tc.test.sigma3;
      if (const JournalEntry* e = journal_.find(key, at[k]->name, tc)) {
        rec.result = e->result;
        rec.source = e->previous ? "journal" : "reused";
        rec.counted = e->previous;
        rec.elapsed = e->elapsed;
        elapsed_ = std::max(elapsed_, e->elapsed);
        ++(e->previous ? replayed_ : reused_);
        rec.error = objective_.test_errors(r, rec.result.summary, at[k]->elastic);
        rec.curve_error = objective_.curve_errors(r, e->result.curve);
        rec.result.curve.clear();
        notify_test(static_cast<int64_t>(tests_.size()), rec, key, {});
      } else if (auto it = key_to_job.find(key); it != key_to_job.end()) {
        test_of[k][r] = -2 - static_cast<int64_t>(it->second);  // same test as another job
        continue;
      } else {
        key_to_job[key] = jobs.size();
        EvalJob j;
        j.id = static_cast<int64_t>(jobs.size());
        j.config = tc;
        j.label = phase + " #" + std::to_string(c.id) + " " + fmtg(tc.test.sigma3 / 1e3) + " kPa";
        j.keep_curve = curves || (opt_.events && opt_.events->keep_curves);
        jobs.push_back(std::move(j));
        job_slot.push_back({k, r});
        job_keys.push_back(key);
      }
      test_of[k][r] = static_cast<int64_t>(tests_.size());
      tests_.push_back(std::move(rec));
    }
    cands.push_back(std::move(c));
  }
  // Longest first (lower sigma3 shears more slowly; more spheres and strain cost more): the
  // evaluator hands them out in this order, which keeps its workers busy to the end.
  std::vector<size_t> order(jobs.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto cost = [&](size_t k) {
    const TriaxConfig& c = jobs[k].config;
    return c.test.axial_strain_max / std::sqrt(c.test.sigma3) *
           (at[job_slot[k].first]->full ? 5.0 : 1.0);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return cost(a) > cost(b); });
  std::vector<EvalJob> sorted;
  for (size_t k : order) sorted.push_back(jobs[k]);
  if (!jobs.empty()) {
    std::vector<int64_t> job_test(jobs.size());
    for (size_t j = 0; j < jobs.size(); ++j)
      job_test[j] = test_of[job_slot[j].first][job_slot[j].second];
    int done = 0;
    ev_.evaluate(sorted, [&](const EvalResult& res) {
      TestRecord& rec = tests_[job_test[res.id]];
      rec.result = res;
      rec.result.curve.clear();
      const size_t row = job_slot[static_cast<size_t>(res.id)].second;
      const Level& JL = *at[job_slot[static_cast<size_t>(res.id)].first];
      rec.curve_error = objective_.curve_errors(row, res.curve);
      rec.elapsed = now();
      elapsed_ = std::max(elapsed_, rec.elapsed);
      const std::string& key = job_keys[static_cast<size_t>(res.id)];
      // A test cut short by the stop request is not a result: it runs again on resume.
      const bool cut = !res.ok && opt_.stop && opt_.stop->load();
      if (res.error != "not started" && !cut) {
        ++runs_;
        rec.counted = true;
        JournalEntry e;
        e.key = key;
        e.level = JL.name;
        e.sigma3 = rec.sigma3;
        e.result = rec.result;
        // The curve terms are recomputed from the journaled curve on resume.
        if (curves) e.result.curve = res.curve;
        e.elapsed = rec.elapsed;
        try {
          journal_.append(e);
        } catch (...) {
        }
      }
      ++done;
      const MacroParameters& m = res.summary.macro;
      log_("  [%d/%zu] %-40s E %6.1f MPa  nu %.3f  phi %5.2f  psi %5.2f  %5.1f s%s%s", done,
           jobs.size(), jobs[res.id].label.c_str(), m.young_modulus / 1e6, m.poisson_ratio,
           m.peak_friction_deg, m.dilatancy_deg, res.wall_seconds,
           res.ok ? "" : "  FAILED: ", res.ok ? "" : res.error.c_str());
      rec.error = objective_.test_errors(row, rec.result.summary, JL.elastic);
      notify_test(job_test[res.id], rec, key, res.curve);
    });
  }
  // Residuals, objective, table rows.
  for (size_t k = 0; k < cands.size(); ++k) {
    Candidate& c = cands[k];
    std::vector<const TestRecord*> per_row(target.rows.size(), nullptr);
    std::vector<int64_t> rows(target.rows.size(), -1);
    for (size_t r = 0; r < target.rows.size(); ++r) {
      int64_t t = test_of[k][r];
      if (t == -1) continue;
      if (t <= -2) {  // shares the test of an earlier job in this batch
        const auto& js = job_slot[static_cast<size_t>(-2 - t)];
        t = test_of[js.first][js.second];
      }
      per_row[r] = &tests_[t];
      rows[r] = t;
    }
    objective_.score(c, per_row);
    consider_best(c);
    notify_candidate(c);
    std::string xs;
    for (size_t p = 0; p < c.x.size(); ++p)
      xs += (p ? " " : "") + space_.params()[p].name + "=" + fmtg(c.x[p], 4);
    const Candidate& b = best();
    log_("candidate %lld (%s, %s): %s -> error %.4g (largest term %.3g; best %.4g at %s)",
         (long long)c.id, phase.c_str(), c.level.c_str(), xs.c_str(), c.objective, c.max_term,
         b.id >= 0 ? b.objective : kNan, b.id >= 0 ? b.level.c_str() : "-");
    candidates_.push_back(c);
    candidate_tests_.push_back(std::move(rows));
  }
  if (after_batch) after_batch();
  return cands;
}

}  // namespace triax::studies::calibration
