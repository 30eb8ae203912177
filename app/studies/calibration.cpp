#include "app/studies/calibration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#include <sstream>
#include <thread>

#include "app/formats/config_file.hpp"
#include "app/formats/results_file.hpp"
#include "app/formats/table_file.hpp"
#include "app/studies/calibration_journal.hpp"
#include "app/studies/calibration_space.hpp"
#include "app/studies/target_curves.hpp"
#include "engine/error.hpp"
#include "engine/macro.hpp"
#include "engine/packing_io.hpp"
#include "engine/particles.hpp"
#include "engine/world.hpp"

namespace triax::studies {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A fidelity level: which sample, how far the shear goes.
struct Level {
  std::string name;      // screen_elastic, screen, full_elastic, full
  bool elastic = false;  // shear only to elastic_strain: E and nu, no peak
  bool full = false;     // the config's own sample
  std::string packing;   // the level's prepared sample (common to every candidate)
  // When a sample.* key is free: the level's generation (base material, the level's count
  // and box) that each candidate's sample values are put into; packing is then unused.
  std::string sample_name;  // "screen" or "full"
  SampleConfig sample;
};

// One DEM test of the calibration (a row of calibration.csv).
struct TestRecord {
  int64_t candidate = 0;
  std::string phase, level;
  std::vector<double> params;
  double sigma3 = 0;
  EvalResult result;
  std::string source = "run";  // run (this session), journal (an earlier one), reused
  bool counted = false;        // a finished DEM test (run or replayed), not one cut short
  double elapsed = 0;
  std::array<double, kMeasures> error{kNan, kNan, kNan, kNan};  // raw: rel, rel, deg, deg
  // Against the target curves (curve_misfit: a fraction of the measured scale), q and epsv.
  std::array<double, kCurveQuantities> curve_error{kNan, kNan};
};

// A candidate parameter set evaluated at one level (all target pressures).
struct Candidate {
  int64_t id = -1;
  std::string phase, level;
  bool full = false, elastic = false;
  std::vector<double> u, x;
  Eigen::VectorXd r;  // normalised, weighted residual per slot (NaN: not measured)
  double objective = std::numeric_limits<double>::infinity();
  double max_term = kNan;  // largest |normalised term| (1 = at the tolerance)
  bool ok = false;
  double elapsed = 0;
};

// One error term: a measure at a target row, or (curve >= 0) a target curve's quantity there.
struct Slot {
  int row = 0;
  Measure m = Measure::E;
  double weight = 1;
  int curve = -1;  // CurveQuantity
  // A curve slot is a term at the levels whose shear reaches two of its measured points.
  bool on_elastic = true, on_full = true;
};

const char* slot_name(const Slot& s) {
  return s.curve >= 0 ? (s.curve == 0 ? "q-curve" : "epsv-curve") : measure_name(s.m);
}

bool is_elastic_key(const std::string& k) {
  return k == "material.kn_pa" || k == "material.alpha" || k == "material.young_pa" ||
         k == "material.poisson" || k == "material.shear_modulus_pa";
}
bool is_strength_key(const std::string& k) {
  return k == "material.mu_deg" || k == "material.beta" || k == "material.eta";
}

std::string fmtg(double v, int digits = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

json jnum(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

double measure_of(const TestSummary& s, Measure m) {
  switch (m) {
    case Measure::E:
      return s.macro.young_modulus;
    case Measure::Nu:
      return s.macro.poisson_ratio;
    case Measure::Phi:
      return s.macro.peak_friction_deg;
    case Measure::Psi:
      return s.macro.dilatancy_deg;
  }
  return kNan;
}

// Raw error: relative for E and nu, degrees for the angles.
double raw_error(Measure m, double sim, double target) {
  if (!std::isfinite(sim)) return kNan;
  if (m == Measure::E || m == Measure::Nu) return sim / target - 1;
  return sim - target;
}

class Calibration {
 public:
  Calibration(const TriaxConfig& base, const TargetTable& target, const CalibrationOptions& opt,
              Evaluator& ev)
      : base_(base),
        target_(target),
        opt_(opt),
        ev_(ev),
        space_(base, opt.free, opt.bounds),
        curves_(opt.curves) {
    if (curves_) add_curve_pressures(target_, *curves_);
    for (size_t r = 0; r < target_.rows.size(); ++r) {
      const TargetRow& row = target_.rows[r];
      for (int m = 0; m < kMeasures; ++m)
        if (row.has(Measure(m)) && row.weight[m] > 0)
          slots_.push_back({int(r), Measure(m), row.weight[m]});
      const TargetCurve* tc = curves_ ? curves_->at(row.sigma3) : nullptr;
      // The shears' ends, with room for the last recorded point's round-off past them.
      const double elastic_end = std::max(opt_.elastic_strain, base_.test.small_strain) * 1.001;
      const double full_end = base_.test.axial_strain_max * 1.001;
      for (int q = 0; tc && q < kCurveQuantities; ++q)
        if (tc->has(CurveQuantity(q)))
          slots_.push_back({int(r), Measure::E, 1.0, q,
                            tc->count(CurveQuantity(q), elastic_end) >= 2,
                            tc->count(CurveQuantity(q), full_end) >= 2});
    }
    if (slots_.empty())
      throw ConfigError(target_.origin + ": every target has weight 0: nothing to calibrate");
    need_strength_ = target_.has(Measure::Phi) || target_.has(Measure::Psi);
    // Curves measured past the elastic levels' strain need the full shear.
    if (curves_)
      for (const TargetCurve& tc : curves_->curves)
        if (tc.eps1.back() > std::max(opt_.elastic_strain, base_.test.small_strain))
          need_strength_ = true;
    for (const FreeParameter& p : space_.params())
      if (p.key.rfind("sample.", 0) == 0) sample_keys_.push_back(p.key);
    if (!sample_keys_.empty() && !base_.sample.packing_file.empty())
      throw ConfigError("--free " + sample_keys_[0] + ": the sample is read from " +
                        base_.sample.packing_file +
                        ", so its generation keys change nothing; drop sample.packing_file");
  }

  CalibrationOutcome run();

 private:
  // --- infrastructure
  void log(const char* fmt, ...) const __attribute__((format(printf, 2, 3)));
  // The observer (opt_.events), where there is one.
  void notify_phase(const std::string& phase, const std::string& level) const;
  void notify_test(int64_t evaluation, const TestRecord& rec, const std::string& key,
                   const std::vector<CurvePoint>& curve) const;
  void notify_candidate(const Candidate& c) const;
  void fill_errors(TestRecord& rec, size_t row, const Level& L) const;  // rec.error
  double now_elapsed() const {
    return offset_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t_session_).count();
  }
  bool out_of_time() const {
    return (opt_.stop && opt_.stop->load()) || elapsed_ > opt_.budget_minutes * 60;
  }
  std::string prepare_level_sample(const std::string& name, const TriaxConfig& cfg);
  void setup_levels();
  TriaxConfig level_config(const Level& L, const std::vector<double>& x);
  // The level's sample for these values of the free sample.* keys: generated once per
  // distinct set (base material, the level's seed, count and box) and kept in DIR/samples/.
  std::string candidate_sample(const Level& L, const TriaxConfig& applied);
  std::vector<Candidate> evaluate(const std::string& phase, const Level& L,
                                  const std::vector<std::vector<double>>& us);
  // Whether slot s is a term of the measures M at level L: a table slot when M has its
  // measure; a curve slot when the level's shear reaches two of its measured points.
  bool counts(size_t s, const std::vector<Measure>& M, const Level& L) const;
  double objective_of(const Eigen::VectorXd& r, const std::vector<Measure>& M, const Level& L,
                      bool* ok) const;
  // rec.curve_error from the test's curve (empty: left NaN).
  void fill_curve_errors(TestRecord& rec, size_t row, const std::vector<CurvePoint>& curve) const;
  std::vector<Measure> measures_at(const Level& L) const;
  void consider_best(const Candidate& c);
  // --- the phases
  // `shift` (or null) is added to every residual: the screen level corrected to the full one.
  Candidate gauss_newton(const std::string& phase, const Level& L, const std::vector<int>& P,
                         const std::vector<Measure>& M, Candidate start, int max_iter,
                         Eigen::MatrixXd* jac, const Eigen::VectorXd* shift = nullptr);
  Candidate space_mapping(Candidate at_screen, const std::vector<int>& P,
                          const std::vector<Measure>& M, Eigen::MatrixXd* jac);
  Candidate refine(const Level& L, Candidate start);
  // --- outputs
  void write_tables() const;
  bool verify(const std::vector<double>& x, json& out);
  void sensitivity(const Candidate& best);
  void write_outputs(const Candidate& best, const json& verification, bool verified,
                     const std::string& stopped_by) const;

  TriaxConfig base_;
  TargetTable target_;
  CalibrationOptions opt_;
  Evaluator& ev_;
  ParameterSpace space_;
  const TargetCurves* curves_ = nullptr;  // --target-curves, or null
  std::vector<Slot> slots_;
  bool need_strength_ = false;
  Level screen_elastic_, screen_, full_elastic_, full_;
  bool screening_ = false;
  int64_t screen_count_ = 0;
  std::vector<std::string> sample_keys_;        // free sample.* keys (porosity)
  std::map<std::string, std::string> samples_;  // candidate sample name -> packing path
  std::unique_ptr<Journal> journal_;
  std::vector<TestRecord> tests_;
  std::vector<Candidate> candidates_;
  Candidate best_full_, best_any_;
  // What run() would return now: the best on the full sample, else the best at any level.
  const Candidate& best_so_far() const { return best_full_.id >= 0 ? best_full_ : best_any_; }
  int64_t next_candidate_ = 0;
  int64_t runs_ = 0, replayed_ = 0, reused_ = 0;  // reused: asked twice this session
  double offset_ = 0, elapsed_ = 0;
  double search_elapsed_ = -1;  // the calibration clock when the search ended (report)
  std::chrono::steady_clock::time_point t_session_ = std::chrono::steady_clock::now();
  Tolerances tol_;
  fs::path dir_;
};

void Calibration::log(const char* fmt, ...) const {
  const bool observed = opt_.events && opt_.events->on_message;
  if (opt_.quiet && !observed) return;
  char line[1024];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  if (observed) opt_.events->on_message(line);
  if (!opt_.quiet) std::fprintf(stderr, "calibrate: %s\n", line);
}

void Calibration::notify_phase(const std::string& phase, const std::string& level) const {
  if (opt_.events && opt_.events->on_phase) opt_.events->on_phase(phase, level);
}

void Calibration::fill_errors(TestRecord& rec, size_t row, const Level& L) const {
  const TargetRow& tr = target_.rows[row];
  for (int m = 0; m < kMeasures; ++m) {
    if (!tr.has(Measure(m))) continue;
    if (L.elastic && (Measure(m) == Measure::Phi || Measure(m) == Measure::Psi)) continue;
    rec.error[m] =
        raw_error(Measure(m), measure_of(rec.result.summary, Measure(m)), tr.get(Measure(m)));
  }
}

void Calibration::notify_test(int64_t evaluation, const TestRecord& rec, const std::string& key,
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

void Calibration::notify_candidate(const Candidate& c) const {
  if (!opt_.events || !opt_.events->on_candidate) return;
  CalibrationCandidateEvent e;
  e.candidate = c.id;
  e.phase = c.phase;
  e.level = c.level;
  e.x = c.x;
  e.ok = c.ok;
  e.decisive = c.elastic == !need_strength_;
  e.objective = c.objective;
  e.largest_term = c.max_term;
  const Candidate& best = best_so_far();
  e.best_candidate = best.id;
  e.best_objective = best.id >= 0 ? best.objective : std::numeric_limits<double>::infinity();
  e.best_x = best.x;
  e.elapsed = c.elapsed;
  opt_.events->on_candidate(e);
}

// Generates a level's sample once (the base config's generation: frictionless growth, so
// only the stiffness scale and density enter, and those only through round-off) and writes
// it as a packing; every candidate of the level starts from it.
std::string Calibration::prepare_level_sample(const std::string& name, const TriaxConfig& cfg) {
  const fs::path path = dir_ / "samples" / (name + ".txt");
  if (journal_->resumed() && fs::exists(path)) {
    log("%s sample: reusing %s", name.c_str(), path.c_str());
    return path.string();
  }
  fs::create_directories(path.parent_path());
  log("%s sample: generating %lld spheres (seed %llu)", name.c_str(),
      static_cast<long long>(cfg.sample.count), static_cast<unsigned long long>(cfg.sample.seed));
  TriaxialTest prep(cfg);
  prep.run_generation();
  const World& w = prep.world();
  const Particles& p = w.particles();
  Packing pk;
  for (int a = 0; a < 3; ++a) {
    pk.box_lo[a] = w.walls()[2 * a].position;
    pk.box_hi[a] = w.walls()[2 * a + 1].position;
  }
  pk.centers.resize(p.size());
  pk.radii.resize(p.size());
  for (size_t s = 0; s < p.size(); ++s) {
    pk.centers[p.id[s]] = p.x[s];
    pk.radii[p.id[s]] = p.r[s];
  }
  const std::string tmp = path.string() + ".tmp";
  write_packing(tmp, pk,
                "triax calibrate: the " + name + " level's sample (" + std::to_string(p.size()) +
                    " spheres, porosity " + fmtg(w.porosity(), 4) + "), common to every candidate" +
                    (sample_keys_.empty() ? "" : " with these sample keys"));
  fs::rename(tmp, path);
  return path.string();
}

void Calibration::setup_levels() {
  TriaxConfig cfg = base_;
  cfg.test.threads = opt_.threads_per_test > 0 ? opt_.threads_per_test : base_.test.threads;
  const bool has_packing = !base_.sample.packing_file.empty();
  int64_t n_screen = opt_.screen_count;
  if (n_screen < 0) n_screen = base_.sample.count / 5 >= 1000 ? base_.sample.count / 5 : 0;
  screening_ = !has_packing && n_screen > 0 && n_screen < base_.sample.count;
  screen_count_ = screening_ ? n_screen : 0;
  full_ = {"full", false, true, "", "full", cfg.sample};
  full_elastic_ = {"full_elastic", true, true, "", "full", cfg.sample};
  full_.packing = full_elastic_.packing =
      has_packing ? base_.sample.packing_file : prepare_level_sample("full", cfg);
  if (screening_) {
    TriaxConfig s = cfg;
    s.sample.count = n_screen;
    // Same porosity, radii and slenderness: the box scales with the cube root of the count.
    s.sample.size *= std::cbrt(static_cast<double>(n_screen) / base_.sample.count);
    try {
      screen_ = {"screen", false, false, prepare_level_sample("screen", s), "screen", s.sample};
      screen_elastic_ = {"screen_elastic", true, false, screen_.packing, "screen", s.sample};
    } catch (const SimulationError& e) {
      log("no screening: the %lld-sphere screen sample could not be made (%s)",
          static_cast<long long>(n_screen), e.what());
      screening_ = false;
      screen_count_ = 0;
    }
  }
  if (!screening_) {
    screen_ = full_;
    screen_elastic_ = full_elastic_;
  }
  if (!sample_keys_.empty())
    log("%s free: every candidate grows its own sample (the level's seed, count and box, the "
        "base material), once per distinct value, kept in samples/",
        sample_keys_[0].c_str());
  if (!need_strength_) {
    // Only E and nu are targeted: the elastic levels are exact (a shear to elastic_strain is
    // the first part of the longer one, step for step).
    screen_ = screen_elastic_;
    full_ = full_elastic_;
  }
}

std::string Calibration::candidate_sample(const Level& L, const TriaxConfig& applied) {
  TriaxConfig g = base_;
  g.test.threads = opt_.threads_per_test > 0 ? opt_.threads_per_test : base_.test.threads;
  // The candidate's sample keys with the level's count and box (count and seed are never
  // free: ParameterSpace refuses them).
  g.sample = applied.sample;
  g.sample.count = L.sample.count;
  g.sample.size = L.sample.size;
  g.sample.packing_file.clear();
  // At the base config's values it is the level's own sample (the same generation).
  const std::vector<double> v = config_numbers(applied, sample_keys_);
  if (v == config_numbers(base_, sample_keys_)) return L.packing;
  std::string name = L.sample_name;
  for (size_t k = 0; k < v.size(); ++k)
    name += "_" + sample_keys_[k].substr(std::strlen("sample.")) + fmtg(v[k], 10);
  auto it = samples_.find(name);
  if (it != samples_.end()) return it->second;
  const std::string path = prepare_level_sample(name, g);
  samples_[name] = path;
  return path;
}

TriaxConfig Calibration::level_config(const Level& L, const std::vector<double>& x) {
  TriaxConfig c = space_.apply(x);
  c.sample.packing_file = sample_keys_.empty() ? L.packing : candidate_sample(L, c);
  if (L.elastic) c.test.axial_strain_max = std::max(opt_.elastic_strain, c.test.small_strain);
  c.test.snapshot_interval = 0;
  c.test.threads = opt_.threads_per_test > 0 ? opt_.threads_per_test : base_.test.threads;
  return c;
}

std::vector<Measure> Calibration::measures_at(const Level& L) const {
  if (L.elastic) return {Measure::E, Measure::Nu};
  return {Measure::E, Measure::Nu, Measure::Phi, Measure::Psi};
}

bool Calibration::counts(size_t s, const std::vector<Measure>& M, const Level& L) const {
  const Slot& sl = slots_[s];
  if (sl.curve < 0) return std::find(M.begin(), M.end(), sl.m) != M.end();
  return L.elastic ? sl.on_elastic : sl.on_full;
}

void Calibration::fill_curve_errors(TestRecord& rec, size_t row,
                                    const std::vector<CurvePoint>& curve) const {
  const TargetCurve* tc = curves_ ? curves_->at(target_.rows[row].sigma3) : nullptr;
  if (!tc || curve.empty()) return;
  for (int q = 0; q < kCurveQuantities; ++q)
    if (tc->has(CurveQuantity(q))) rec.curve_error[q] = curve_misfit(*tc, CurveQuantity(q), curve);
}

double Calibration::objective_of(const Eigen::VectorXd& r, const std::vector<Measure>& M,
                                 const Level& L, bool* ok) const {
  double sum = 0, w = 0;
  bool all = true;
  for (size_t s = 0; s < slots_.size(); ++s) {
    if (!counts(s, M, L)) continue;
    w += slots_[s].weight;
    if (std::isfinite(r[s]))
      sum += r[s] * r[s];
    else
      all = false;
  }
  if (ok) *ok = all && w > 0;
  return all && w > 0 ? sum / w : std::numeric_limits<double>::infinity();
}

void Calibration::consider_best(const Candidate& c) {
  if (!c.ok) return;
  // Candidates of one kind compare with each other: the best of the highest fidelity wins.
  if (c.full && (c.elastic == !need_strength_) &&
      (best_full_.id < 0 || c.objective < best_full_.objective))
    best_full_ = c;
  if (c.elastic == !need_strength_ && (best_any_.id < 0 || c.objective < best_any_.objective))
    best_any_ = c;
}

std::vector<Candidate> Calibration::evaluate(const std::string& phase, const Level& L,
                                             const std::vector<std::vector<double>>& us) {
  std::vector<Candidate> cands;
  std::vector<EvalJob> jobs;
  std::vector<std::pair<size_t, size_t>> job_slot;  // (candidate, row) per job
  std::map<std::string, size_t> key_to_job;
  std::vector<std::vector<int64_t>> test_of(us.size(),
                                            std::vector<int64_t>(target_.rows.size(), -1));
  std::vector<std::string> keys;
  for (size_t k = 0; k < us.size(); ++k) {
    Candidate c;
    c.id = next_candidate_++;
    c.phase = phase;
    c.level = L.name;
    c.full = L.full;
    c.elastic = L.elastic;
    c.u = us[k];
    for (double& v : c.u) v = std::clamp(v, 0.0, 1.0);
    c.x = space_.from_unit(c.u);
    c.r = Eigen::VectorXd::Constant(slots_.size(), kNan);
    TriaxConfig cfg;
    bool valid = true;
    try {
      cfg = level_config(L, c.x);
    } catch (const ConfigError& e) {
      log("candidate %lld refused by the config's validation: %s", (long long)c.id, e.what());
      valid = false;
    } catch (const SimulationError& e) {
      log("candidate %lld: its sample could not be generated: %s", (long long)c.id, e.what());
      valid = false;
    }
    for (size_t r = 0; r < target_.rows.size() && valid; ++r) {
      TriaxConfig tc = cfg;
      tc.test.sigma3 = target_.rows[r].sigma3;
      const std::string key = job_key(L.name, tc);
      TestRecord rec;
      rec.candidate = c.id;
      rec.phase = phase;
      rec.level = L.name;
      rec.params = c.x;
      rec.sigma3 = tc.test.sigma3;
      if (const JournalEntry* e = journal_->find(key)) {
        rec.result = e->result;
        rec.source = e->previous ? "journal" : "reused";
        rec.counted = e->previous;
        rec.elapsed = e->elapsed;
        elapsed_ = std::max(elapsed_, e->elapsed);
        ++(e->previous ? replayed_ : reused_);
        fill_errors(rec, r, L);
        fill_curve_errors(rec, r, e->result.curve);
        rec.result.curve.clear();
        notify_test(static_cast<int64_t>(tests_.size()), rec, key, {});
      } else if (auto it = key_to_job.find(key); it != key_to_job.end()) {
        test_of[k][r] = -2 - static_cast<int64_t>(it->second);  // same test as another job
        keys.push_back(key);
        continue;
      } else {
        key_to_job[key] = jobs.size();
        EvalJob j;
        j.id = static_cast<int64_t>(jobs.size());
        j.config = tc;
        j.label = phase + " #" + std::to_string(c.id) + " " + fmtg(tc.test.sigma3 / 1e3) + " kPa";
        j.keep_curve = curves_ || (opt_.events && opt_.events->keep_curves);
        jobs.push_back(std::move(j));
        job_slot.push_back({k, r});
      }
      keys.push_back(key);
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
    return c.test.axial_strain_max / std::sqrt(c.test.sigma3) * (L.full ? 5.0 : 1.0);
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
      const size_t row_index = job_slot[static_cast<size_t>(res.id)].second;
      fill_curve_errors(rec, row_index, res.curve);
      rec.elapsed = now_elapsed();
      elapsed_ = std::max(elapsed_, rec.elapsed);
      // A test cut short by the stop request is not a result: it runs again on resume.
      const bool cut = !res.ok && opt_.stop && opt_.stop->load();
      if (res.error != "not started" && !cut) {
        ++runs_;
        rec.counted = true;
        JournalEntry e;
        e.key = job_key(L.name, jobs[res.id].config);
        e.level = L.name;
        e.sigma3 = rec.sigma3;
        e.result = rec.result;
        // The curve terms are recomputed from the journaled curve on resume.
        if (curves_) e.result.curve = res.curve;
        e.elapsed = rec.elapsed;
        try {
          journal_->append(e);
        } catch (...) {
        }
      }
      ++done;
      const MacroParameters& m = res.summary.macro;
      log("  [%d/%zu] %-40s E %6.1f MPa  nu %.3f  phi %5.2f  psi %5.2f  %5.1f s%s%s", done,
          jobs.size(), jobs[res.id].label.c_str(), m.young_modulus / 1e6, m.poisson_ratio,
          m.peak_friction_deg, m.dilatancy_deg, res.wall_seconds,
          res.ok ? "" : "  FAILED: ", res.ok ? "" : res.error.c_str());
      fill_errors(rec, row_index, L);
      notify_test(job_test[res.id], rec, job_key(L.name, jobs[res.id].config), res.curve);
    });
  }
  // Residuals, objective, table rows.
  const std::vector<Measure> M = measures_at(L);
  for (size_t k = 0; k < cands.size(); ++k) {
    Candidate& c = cands[k];
    bool all_tests = true;
    for (size_t r = 0; r < target_.rows.size(); ++r) {
      int64_t t = test_of[k][r];
      if (t == -1) {
        all_tests = false;
        continue;
      }
      if (t <= -2) {  // shares the test of an earlier job in this batch
        const auto& js = job_slot[static_cast<size_t>(-2 - t)];
        t = test_of[js.first][js.second];
      }
      TestRecord& rec = tests_[t];
      if (!rec.result.ok) all_tests = false;
      const TargetRow& row = target_.rows[r];
      fill_errors(rec, r, L);
      for (size_t s = 0; s < slots_.size(); ++s) {
        if (slots_[s].row != int(r) || !counts(s, M, L)) continue;
        if (slots_[s].curve >= 0) {
          c.r[s] = rec.curve_error[slots_[s].curve] / tol_.curve_rel * std::sqrt(slots_[s].weight);
          continue;
        }
        double sim = measure_of(rec.result.summary, slots_[s].m);
        // A completed test without a dilatant regime has psi <= 0: 0 is its error's proxy.
        if (slots_[s].m == Measure::Psi && rec.result.ok && !std::isfinite(sim)) sim = 0;
        const double tgt = row.get(slots_[s].m);
        c.r[s] = normalised_term(slots_[s].m, sim, tgt, tol_) * std::sqrt(slots_[s].weight);
      }
      c.elapsed = std::max(c.elapsed, rec.elapsed);
    }
    bool ok = false;
    c.objective = objective_of(c.r, M, L, &ok);
    c.ok = ok && all_tests;
    if (!c.ok) c.objective = std::numeric_limits<double>::infinity();
    c.max_term = 0;
    for (size_t s = 0; s < slots_.size(); ++s)
      if (std::isfinite(c.r[s]))
        c.max_term = std::max(c.max_term, std::abs(c.r[s]) / std::sqrt(slots_[s].weight));
    consider_best(c);
    notify_candidate(c);
    std::string xs;
    for (size_t p = 0; p < c.x.size(); ++p)
      xs += (p ? " " : "") + space_.params()[p].name + "=" + fmtg(c.x[p], 4);
    const Candidate& best = best_so_far();
    log("candidate %lld (%s, %s): %s -> error %.4g (largest term %.3g; best %.4g at %s)",
        (long long)c.id, phase.c_str(), L.name.c_str(), xs.c_str(), c.objective, c.max_term,
        best.id >= 0 ? best.objective : kNan, best.id >= 0 ? best.level.c_str() : "-");
    candidates_.push_back(c);
  }
  (void)keys;
  try {
    write_tables();
  } catch (const std::exception& e) {
    log("warning: %s", e.what());
  }
  return cands;
}

// Levenberg-Marquardt-damped Gauss-Newton over the parameters P (indices into the free
// list, unit coordinates) against the measures M. The Jacobian is a forward-difference
// batch (all perturbations evaluated at once) unless `jac` brings one; each step updates it
// by Broyden's rank-one formula, so a step costs one candidate.
Candidate Calibration::gauss_newton(const std::string& phase, const Level& L,
                                    const std::vector<int>& P, const std::vector<Measure>& M,
                                    Candidate cur, int max_iter, Eigen::MatrixXd* jac,
                                    const Eigen::VectorXd* shift) {
  const int n = static_cast<int>(space_.size());
  const double h = 0.06;
  auto active = [&](size_t s, const Eigen::VectorXd& r) {
    return counts(s, M, L) && std::isfinite(r[s]);
  };
  // The residuals the step minimises: the level's own, or corrected by `shift`.
  auto R = [&](const Candidate& c) -> Eigen::VectorXd { return shift ? c.r + *shift : c.r; };
  auto F = [&](const Candidate& c) {
    return c.ok ? objective_of(R(c), M, L, nullptr) : std::numeric_limits<double>::infinity();
  };
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(slots_.size(), n);
  const bool have_jac = jac && jac->rows() == Eigen::Index(slots_.size()) && jac->cols() == n &&
                        jac->cwiseAbs().sum() > 0;
  const bool cur_here = cur.id >= 0 && cur.level == L.name;
  if (out_of_time()) return cur;
  if (have_jac && cur_here) {
    J = *jac;
  } else {
    std::vector<std::vector<double>> batch;
    if (!cur_here) batch.push_back(cur.u);
    std::vector<double> step(n, 0);
    if (!have_jac)
      for (int p : P) {
        std::vector<double> u = cur.u;
        step[p] = u[p] + h <= 1 ? h : -h;
        u[p] += step[p];
        batch.push_back(u);
      }
    std::vector<Candidate> res = evaluate(phase, L, batch);
    if (!cur_here) {
      cur = res.front();
      res.erase(res.begin());
    }
    if (!cur.ok) {
      log("%s: the start failed at the %s level; phase skipped", phase.c_str(), L.name.c_str());
      return cur;
    }
    if (have_jac) {
      J = *jac;
    } else {
      for (size_t k = 0; k < P.size(); ++k) {
        const int p = P[k];
        if (!res[k].ok) continue;
        for (size_t s = 0; s < slots_.size(); ++s)
          if (active(s, cur.r) && std::isfinite(res[k].r[s]))
            J(s, p) = (res[k].r[s] - cur.r[s]) / step[p];
      }
      // A perturbation may already be better than the start.
      for (const Candidate& c : res)
        if (c.ok && F(c) < F(cur)) cur = c;
    }
  }
  double lambda = 1e-3, trust = 0.2;
  for (int it = 0; it < max_iter && !out_of_time(); ++it) {
    const double f0 = F(cur);
    if (f0 < 1e-4) break;  // terms at 1 % of their tolerance: nothing left to gain
    std::vector<int> rows;
    for (size_t s = 0; s < slots_.size(); ++s)
      if (active(s, cur.r)) rows.push_back(int(s));
    Eigen::MatrixXd Jp(rows.size(), P.size());
    Eigen::VectorXd r(rows.size());
    const Eigen::VectorXd rc = R(cur);
    for (size_t a = 0; a < rows.size(); ++a) {
      r[a] = rc[rows[a]];
      for (size_t b = 0; b < P.size(); ++b) Jp(a, b) = J(rows[a], P[b]);
    }
    Eigen::MatrixXd A = Jp.transpose() * Jp;
    const Eigen::VectorXd g = Jp.transpose() * r;
    for (Eigen::Index d = 0; d < A.rows(); ++d) A(d, d) += lambda * A(d, d) + 1e-9;
    Eigen::VectorXd du = -A.ldlt().solve(g);
    if (!du.allFinite()) break;
    const double big = du.cwiseAbs().maxCoeff();
    if (big > trust) du *= trust / big;
    std::vector<double> u = cur.u;
    for (size_t b = 0; b < P.size(); ++b) u[P[b]] = std::clamp(u[P[b]] + du[b], 0.0, 1.0);
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    for (int p : P) d[p] = u[p] - cur.u[p];
    if (d.cwiseAbs().maxCoeff() < 2e-4) break;  // at a bound, or converged in u
    Candidate next = evaluate(phase, L, {u}).front();
    if (next.ok) {
      // Broyden: J += (dr - J d) d^T / (d^T d), on the rows both candidates measured.
      const Eigen::VectorXd Jd = J * d;
      for (size_t s = 0; s < slots_.size(); ++s)
        if (active(s, cur.r) && std::isfinite(next.r[s]))
          J.row(s) += (next.r[s] - cur.r[s] - Jd[s]) / d.squaredNorm() * d.transpose();
    }
    const double f1 = F(next);
    if (f1 < f0) {
      cur = next;
      lambda = std::max(lambda / 3, 1e-6);
      if (f1 > 0.98 * f0 && it > 0) break;  // no longer worth a DEM run per step
    } else {
      lambda *= 8;
      trust *= 0.5;
      if (trust < 0.01) break;
    }
  }
  if (jac) *jac = J;
  return cur;
}

// Output space mapping between the two levels. The screen sample misses the full one by an
// offset that changes slowly over the parameters (Labenne, 2,129 against 10,648 spheres at
// one point: E +40..50 %, phi +2 deg, psi +4.5 deg on the screen), too large for the screen
// optimum to be the full one. Each round runs the screen point on the full sample, takes the
// offset of every residual there (full - screen), and moves by Gauss-Newton on the screen
// level with that offset added: the search runs on cheap screen tests, the full sample only
// measures where it went. Ends when the full point is within every tolerance, when the
// corrected screen problem has no better point, after two rounds without gain on the full
// sample, or after kMaxRounds.
Candidate Calibration::space_mapping(Candidate scr, const std::vector<int>& P,
                                     const std::vector<Measure>& M, Eigen::MatrixXd* jac) {
  constexpr int kMaxRounds = 8;
  Candidate full_best;
  int stalled = 0;  // rounds in a row that gained < 2 % on the full sample
  for (int round = 1; round <= kMaxRounds && !out_of_time(); ++round) {
    notify_phase("full", full_.name);
    const Candidate f = evaluate("full", full_, {scr.u}).front();
    if (!f.ok) {
      log("full: candidate %lld failed on the full sample; mapping ends", (long long)f.id);
      break;
    }
    stalled = full_best.id >= 0 && f.objective > 0.98 * full_best.objective ? stalled + 1 : 0;
    if (full_best.id < 0 || f.objective < full_best.objective) full_best = f;
    if (f.max_term <= 1) break;  // every term within its tolerance on the full sample
    if (stalled >= 2) {
      log("mapping round %d: two rounds without gain on the full sample; mapping ends", round);
      break;
    }
    Eigen::VectorXd shift = f.r - scr.r;
    for (Eigen::Index k = 0; k < shift.size(); ++k)
      if (!std::isfinite(shift[k])) shift[k] = 0;
    std::string offsets;
    for (size_t s = 0; s < slots_.size(); ++s)
      if (counts(s, M, screen_) && shift[s] != 0) {
        char buf[48];
        std::snprintf(buf, sizeof buf, " %s@%g:%+.2f", slot_name(slots_[s]),
                      target_.rows[slots_[s].row].sigma3 / 1e3, shift[s]);
        offsets += buf;
      }
    log("mapping round %d: full - screen residual offsets (in tolerances)%s", round,
        offsets.c_str());
    notify_phase("mapped", screen_.name);
    const Candidate next = gauss_newton("mapped", screen_, P, M, scr, 5, jac, &shift);
    if (next.id == scr.id || !next.ok) {
      log("mapping round %d: no better point on the corrected screen level; mapping ends", round);
      break;
    }
    scr = next;
  }
  return full_best;
}

// Derivative-free joint refinement (NLopt BOBYQA; Sbplx for one parameter) on all free
// parameters at the top level, in unit coordinates, from the best point so far.
Candidate Calibration::refine(const Level& L, Candidate start) {
  const unsigned n = static_cast<unsigned>(space_.size());
  if (opt_.refine_evaluations <= 0 || out_of_time() || !start.ok || start.objective < 1e-4)
    return start;
  const std::vector<Measure> M = measures_at(L);
  nlopt::opt o(n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX, n);
  o.set_lower_bounds(std::vector<double>(n, 0.0));
  o.set_upper_bounds(std::vector<double>(n, 1.0));
  o.set_maxeval(opt_.refine_evaluations);
  o.set_xtol_abs(1e-3);
  o.set_ftol_rel(1e-3);
  o.set_initial_step(0.04);
  Candidate best = start;
  struct Ctx {
    Calibration* self;
    const Level* L;
    Candidate* best;
    nlopt::opt* o;
  } ctx{this, &L, &best, &o};
  o.set_min_objective(
      [](const std::vector<double>& u, std::vector<double>&, void* data) -> double {
        Ctx& c = *static_cast<Ctx*>(data);
        if (c.self->out_of_time()) {
          c.o->force_stop();
          return c.best->objective;
        }
        Candidate cand = c.self->evaluate("refine", *c.L, {u}).front();
        if (cand.ok && cand.objective < c.best->objective) *c.best = cand;
        return cand.ok ? cand.objective : 1e6;
      },
      &ctx);
  std::vector<double> u = start.u;
  for (double& v : u) v = std::clamp(v, 0.0, 1.0);
  double f = 0;
  try {
    o.optimize(u, f);
  } catch (const std::exception& e) {
    // forced stop (budget) or a round-off stop: the best so far is kept
  }
  return best;
}

void Calibration::write_tables() const {
  Table t;
  auto num = [&](const std::string& name, const std::string& unit) -> TableColumn& {
    t.columns.push_back({name, unit, false, {}, {}});
    return t.columns.back();
  };
  auto txt = [&](const std::string& name) -> TableColumn& {
    t.columns.push_back({name, "", true, {}, {}});
    return t.columns.back();
  };
  // Columns are created first, then filled (references stay valid once the vector is built).
  txt("phase"), txt("level"), num("evaluation", ""), num("candidate", ""), txt("source");
  for (const FreeParameter& p : space_.params()) num(p.key, "");
  num("sigma3_kPa", "kPa"), num("completed", ""), num("young_modulus_MPa", "MPa");
  num("poisson_ratio", ""), num("peak_friction_angle_deg", "deg"),
      num("dilatancy_angle_deg", "deg");
  num("peak_deviator_kPa", "kPa"), num("initial_porosity", ""), num("particles", ""),
      num("steps", "");
  num("err_E_rel", ""), num("err_nu_rel", ""), num("err_phi_deg", "deg"), num("err_psi_deg", "deg");
  if (curves_) num("err_q_curve_rel", ""), num("err_epsv_curve_rel", "");
  num("wall_s", "s"), num("elapsed_s", "s");
  txt("error");
  for (size_t k = 0; k < tests_.size(); ++k) {
    const TestRecord& r = tests_[k];
    const MacroParameters& m = r.result.summary.macro;
    size_t c = 0;
    auto put = [&](double v) { t.columns[c++].numbers.push_back(v); };
    auto puts = [&](const std::string& s) { t.columns[c++].texts.push_back(s); };
    puts(r.phase), puts(r.level), put(double(k)), put(double(r.candidate)), puts(r.source);
    for (double v : r.params) put(v);
    put(r.sigma3 / 1e3), put(r.result.ok ? 1 : 0), put(m.young_modulus / 1e6), put(m.poisson_ratio);
    put(m.peak_friction_deg), put(m.dilatancy_deg), put(m.peak_deviator / 1e3);
    put(r.result.summary.initial_porosity), put(double(r.result.summary.particles));
    put(double(r.result.summary.steps));
    for (int q = 0; q < kMeasures; ++q) put(r.error[q]);
    if (curves_)
      for (int q = 0; q < kCurveQuantities; ++q) put(r.curve_error[q]);
    put(r.result.wall_seconds), put(r.elapsed);
    puts(r.result.error);
  }
  write_table_csv((dir_ / "calibration.csv").string(), t);
  write_table_h5((dir_ / "calibration.h5").string(), "/evaluations", t,
                 {{"creator", "triax calibrate"},
                  {"target", opt_.target_origin},
                  {"base_config", to_toml(base_)}});
  // Error against candidate (the first figure).
  Table e;
  auto ecol = [&](const std::string& name, bool text) -> TableColumn& {
    e.columns.push_back({name, "", text, {}, {}});
    return e.columns.back();
  };
  ecol("candidate", false), ecol("phase", true), ecol("level", true);
  for (const FreeParameter& p : space_.params()) ecol(p.key, false);
  ecol("objective", false), ecol("largest_term", false), ecol("best_so_far", false);
  ecol("elapsed_s", false);
  double best = std::numeric_limits<double>::infinity();
  for (const Candidate& c : candidates_) {
    size_t k = 0;
    e.columns[k++].numbers.push_back(double(c.id));
    e.columns[k++].texts.push_back(c.phase);
    e.columns[k++].texts.push_back(c.level);
    for (double v : c.x) e.columns[k++].numbers.push_back(v);
    const bool top = c.ok && c.elastic == !need_strength_;
    if (top) best = std::min(best, c.objective);
    e.columns[k++].numbers.push_back(c.ok ? c.objective : kNan);
    e.columns[k++].numbers.push_back(c.ok ? c.max_term : kNan);
    e.columns[k++].numbers.push_back(std::isfinite(best) ? best : kNan);
    e.columns[k++].numbers.push_back(c.elapsed);
  }
  write_table_csv((dir_ / "candidates.csv").string(), e);
}

// The independent check: what `triax series --config DIR/calibrated.toml --pressures ...`
// does (the sample generated once from the calibrated config, one test per pressure from
// copies of it), with the tests run `jobs` at once. Writes DIR/verification/.
bool Calibration::verify(const std::vector<double>& x, json& out) {
  TriaxConfig cfg = space_.apply(x);
  const fs::path vdir = dir_ / "verification";
  fs::create_directories(vdir);
  notify_phase("verify", "series");
  log("verification: a series of the calibrated set on the config's own sample (freshly generated, "
      "or its packing file)");
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<TriaxialTest> prep;
  try {
    prep = std::make_unique<TriaxialTest>(cfg);
    while (prep->stage() == Stage::Generation && !(opt_.stop && opt_.stop->load()))
      prep->advance(1000);
  } catch (const std::exception& e) {
    log("verification: sample preparation failed: %s", e.what());
    return false;
  }
  if (prep->stage() == Stage::Generation) return false;
  const size_t n = target_.rows.size();
  std::vector<TestSummary> sums(n);
  std::vector<std::vector<CurvePoint>> curves(n);
  std::vector<std::string> errors(n);
  std::vector<bool> done(n, false);
  std::atomic<size_t> next{0};
  std::mutex m;
  auto work = [&]() {
    for (;;) {
      const size_t k = next.fetch_add(1);
      if (k >= n) return;
      TriaxConfig c = cfg;
      c.test.sigma3 = target_.rows[k].sigma3;
      if (opt_.threads_per_test > 0) c.test.threads = opt_.threads_per_test;
      try {
        TriaxialTest t(c, prep->world());
        while (t.advance(500))
          if (opt_.stop && opt_.stop->load()) t.request_stop("interrupted");
        sums[k] = t.summary();
        curves[k] = t.curve();
        done[k] = t.stage() == Stage::Done;
        if (!done[k]) errors[k] = t.progress().message;
      } catch (const std::exception& e) {
        errors[k] = e.what();
      }
      std::lock_guard<std::mutex> lock(m);
      const MacroParameters& mm = sums[k].macro;
      log("  verify %g kPa: E %.1f MPa  nu %.3f  phi %.2f  psi %.2f  %.1f s%s%s",
          target_.rows[k].sigma3 / 1e3, mm.young_modulus / 1e6, mm.poisson_ratio,
          mm.peak_friction_deg, mm.dilatancy_deg, sums[k].wall_seconds,
          done[k] ? "" : "  FAILED: ", errors[k].c_str());
    }
  };
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int workers = std::min({std::max(1, ev_.workers()), static_cast<int>(n), cores});
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  runs_ += static_cast<int64_t>(n);
  std::vector<MohrCircle> circles;
  json rows = json::array();
  json worst = {{"E_rel", 0.0}, {"nu_rel", 0.0}, {"phi_deg", 0.0}, {"psi_deg", 0.0}};
  const char* wkeys[kMeasures] = {"E_rel", "nu_rel", "phi_deg", "psi_deg"};
  bool all_done = true, within = true;
  for (size_t k = 0; k < n; ++k) {
    const TargetRow& row = target_.rows[k];
    char name[64];
    std::snprintf(name, sizeof name, "sigma3_%gkPa", row.sigma3 / 1e3);
    fs::create_directories(vdir / name);
    write_curve_csv((vdir / name / "curve.csv").string(), curves[k]);
    const TargetCurve* tc = curves_ ? curves_->at(row.sigma3) : nullptr;
    if (tc) write_target_curve((vdir / name / "target_curve.csv").string(), *tc);
    write_text_file((vdir / name / "summary.json").string(), summary_json(sums[k]));
    const MacroParameters& mm = sums[k].macro;
    if (std::isfinite(mm.peak_friction_deg)) {
      const double s = std::sin(mm.peak_friction_deg * M_PI / 180);
      circles.push_back({row.sigma3 * (1 + s) / (1 - s), row.sigma3});
    }
    all_done = all_done && done[k];
    json jr = {{"sigma3_kPa", row.sigma3 / 1e3},
               {"young_modulus_MPa", jnum(mm.young_modulus / 1e6)},
               {"poisson_ratio", jnum(mm.poisson_ratio)},
               {"peak_friction_angle_deg", jnum(mm.peak_friction_deg)},
               {"dilatancy_angle_deg", jnum(mm.dilatancy_deg)},
               {"completed", bool(done[k])}};
    if (!errors[k].empty()) jr["error"] = errors[k];
    const double tol[kMeasures] = {tol_.e_rel, tol_.nu_rel, tol_.phi_deg, tol_.psi_deg};
    const char* tk[kMeasures] = {"target_young_modulus_MPa", "target_poisson_ratio",
                                 "target_peak_friction_angle_deg", "target_dilatancy_angle_deg"};
    const char* ek[kMeasures] = {"error_E_rel", "error_nu_rel", "error_phi_deg", "error_psi_deg"};
    for (int q = 0; q < kMeasures; ++q) {
      if (!row.has(Measure(q))) continue;
      const double tv = row.get(Measure(q));
      const double err = raw_error(Measure(q), measure_of(sums[k], Measure(q)), tv);
      jr[tk[q]] = q == 0 ? tv / 1e6 : tv;
      jr[ek[q]] = jnum(err);
      if (row.w(Measure(q)) > 0) {
        if (!std::isfinite(err) || std::abs(err) > tol[q]) within = false;
        if (std::isfinite(err))
          worst[wkeys[q]] = std::max(worst[wkeys[q]].get<double>(), std::abs(err));
        else
          worst[wkeys[q]] = nullptr;
      }
    }
    for (int q = 0; tc && q < kCurveQuantities; ++q) {
      if (!tc->has(CurveQuantity(q))) continue;
      int points = 0;
      const double err = curve_misfit(*tc, CurveQuantity(q), curves[k], &points);
      const std::string key = std::string(curve_quantity_name(CurveQuantity(q))) + "_curve_rel";
      jr["error_" + key] = jnum(err);
      jr["curve_points_" + std::string(curve_quantity_name(CurveQuantity(q)))] = points;
      if (!std::isfinite(err) || err > tol_.curve_rel) within = false;
      if (!worst.contains(key)) worst[key] = 0.0;
      if (std::isfinite(err) && !worst[key].is_null())
        worst[key] = std::max(worst[key].get<double>(), err);
      else
        worst[key] = nullptr;
    }
    rows.push_back(jr);
  }
  if (opt_.events && opt_.events->on_verified) {
    std::vector<CalibrationVerificationRow> vr(n);
    for (size_t k = 0; k < n; ++k) {
      vr[k].sigma3 = target_.rows[k].sigma3;
      vr[k].completed = done[k];
      vr[k].error = errors[k];
      vr[k].summary = sums[k];
      vr[k].curve = curves[k];
    }
    opt_.events->on_verified(x, vr);
  }
  const CoulombEnvelope env = fit_envelope(circles);
  write_text_file((vdir / "envelope.json").string(), envelope_json(env, wall, sums));
  out = {
      {"per_target", rows},
      {"worst_abs_error", worst},
      {"within_tolerance", within && all_done},
      {"envelope_friction_angle_deg", jnum(env.friction_angle_deg)},
      {"wall_seconds", wall},
      {"completed", all_done},
      {"sample", "generated from calibrated.toml (its [sample] section), as `triax series` does"}};
  return all_done;
}

// The paper's Fig. 11 at the calibrated point: each free parameter moved alone to the ends
// of a +-0.1 step in unit coordinates (the bounds' log/linear scale), the others at their
// calibrated values, at the screen level (full strain), every target pressure. Writes
// DIR/figures/sensitivity.csv (one row per test: the moved key and its value, sigma3, E,
// nu, phi, psi; moved = "" for the centre).
void Calibration::sensitivity(const Candidate& best) {
  const Level& L = screen_;
  notify_phase("sensitivity", L.name);
  log("sensitivity: each free parameter alone around the calibrated point (%s level)",
      L.name.c_str());
  std::vector<std::vector<double>> us{best.u};
  std::vector<int> moved{-1};
  for (size_t p = 0; p < space_.size(); ++p)
    for (double d : {-0.1, 0.1}) {
      std::vector<double> u = best.u;
      u[p] = std::clamp(u[p] + d, 0.0, 1.0);
      if (u[p] == best.u[p]) continue;
      us.push_back(u);
      moved.push_back(int(p));
    }
  const size_t first = tests_.size();
  const std::vector<Candidate> cs = evaluate("sensitivity", L, us);
  Table t;
  for (const char* c : {"moved_key", "level"}) t.columns.push_back({c, "", true, {}, {}});
  for (const FreeParameter& p : space_.params()) t.columns.push_back({p.key, "", false, {}, {}});
  for (const char* c : {"sigma3_kPa", "young_modulus_MPa", "poisson_ratio",
                        "peak_friction_angle_deg", "dilatancy_angle_deg", "completed"})
    t.columns.push_back({c, "", false, {}, {}});
  for (size_t k = first; k < tests_.size(); ++k) {
    const TestRecord& r = tests_[k];
    size_t ci = 0;
    for (size_t c = 0; c < cs.size(); ++c)
      if (cs[c].id == r.candidate) ci = c;
    const MacroParameters& m = r.result.summary.macro;
    size_t c = 0;
    t.columns[c++].texts.push_back(moved[ci] < 0 ? "" : space_.params()[moved[ci]].key);
    t.columns[c++].texts.push_back(L.name);
    for (double v : r.params) t.columns[c++].numbers.push_back(v);
    for (double v : {r.sigma3 / 1e3, m.young_modulus / 1e6, m.poisson_ratio, m.peak_friction_deg,
                     m.dilatancy_deg, r.result.ok ? 1.0 : 0.0})
      t.columns[c++].numbers.push_back(v);
  }
  fs::create_directories(dir_ / "figures");
  write_table_csv((dir_ / "figures" / "sensitivity.csv").string(), t);
}

void Calibration::write_outputs(const Candidate& best, const json& verification, bool verified,
                                const std::string& stopped_by) const {
  const TriaxConfig cal = space_.apply(best.x);
  std::ostringstream toml;
  toml << "# Calibrated by `triax calibrate` against " << opt_.target_origin << "\n"
       << "# from " << (opt_.config_origin.empty() ? "<defaults>" : opt_.config_origin)
       << "; free: ";
  for (size_t p = 0; p < space_.size(); ++p)
    toml << (p ? ", " : "") << space_.params()[p].key << " = " << fmtg(best.x[p], 8);
  toml << "\n# Runs as is: triax series --config calibrated.toml --pressures ...\n\n";
  TriaxConfig written = cal;
  written.test.threads = base_.test.threads;
  toml << to_toml(written);
  write_text_file((dir_ / "calibrated.toml").string(), toml.str());

  json rep;
  rep["target"] = opt_.target_origin;
  rep["base_config"] = opt_.config_origin;
  rep["contact_law"] =
      base_.material.contact_law == ContactLaw::HertzMindlin ? "hertz_mindlin" : "linear";
  rep["tolerances"] = {{"E_rel", tol_.e_rel},
                       {"nu_rel", tol_.nu_rel},
                       {"phi_deg", tol_.phi_deg},
                       {"psi_deg", tol_.psi_deg}};
  if (curves_) {
    rep["target_curves"] = opt_.curves_origin;
    rep["tolerances"]["curve_rel"] = tol_.curve_rel;
  }
  json fp = json::array();
  for (size_t p = 0; p < space_.size(); ++p) {
    const FreeParameter& f = space_.params()[p];
    fp.push_back({{"name", f.name},
                  {"key", f.key},
                  {"lo", f.lo},
                  {"hi", f.hi},
                  {"log_scale", f.log_scale},
                  {"start", f.start},
                  {"calibrated", best.x[p]}});
  }
  rep["free"] = fp;
  std::map<std::string, int64_t> by_level;
  int64_t total = 0;
  for (const TestRecord& r : tests_)
    if (r.counted) ++by_level[r.level], ++total;
  if (verified || verification.contains("per_target"))
    by_level["verify"] += static_cast<int64_t>(target_.rows.size()), total += target_.rows.size();
  rep["runs"] = {{"total", total},
                 {"by_level", by_level},
                 {"replayed_from_journal", replayed_},
                 {"run_this_session", runs_},
                 {"reused_within_session", reused_},
                 {"candidates", candidates_.size()}};
  rep["stopped_by"] = stopped_by;
  rep["screen_count"] = screening_ ? json(screen_count_) : json(nullptr);
  // The best candidate on the calibration's own (common) sample.
  json cs = {{"candidate", best.id},
             {"level", best.level},
             {"objective", jnum(best.objective)},
             {"largest_term", jnum(best.max_term)}};
  json per = json::array();
  for (const TestRecord& r : tests_) {
    if (r.candidate != best.id) continue;
    const MacroParameters& m = r.result.summary.macro;
    per.push_back({{"sigma3_kPa", r.sigma3 / 1e3},
                   {"young_modulus_MPa", jnum(m.young_modulus / 1e6)},
                   {"poisson_ratio", jnum(m.poisson_ratio)},
                   {"peak_friction_angle_deg", jnum(m.peak_friction_deg)},
                   {"dilatancy_angle_deg", jnum(m.dilatancy_deg)},
                   {"error_E_rel", jnum(r.error[0])},
                   {"error_nu_rel", jnum(r.error[1])},
                   {"error_phi_deg", jnum(r.error[2])},
                   {"error_psi_deg", jnum(r.error[3])}});
    if (curves_) {
      per.back()["error_q_curve_rel"] = jnum(r.curve_error[0]);
      per.back()["error_epsv_curve_rel"] = jnum(r.curve_error[1]);
    }
  }
  cs["per_target"] = per;
  rep["calibration_sample"] = cs;
  rep["verification"] = verification;
  // On the calibration's own clock (earlier sessions included): the search alone, then
  // everything (search, verification and the sensitivity runs).
  rep["search_wall_seconds"] = search_elapsed_ >= 0 ? search_elapsed_ : elapsed_;
  rep["wall_seconds"] = std::max(elapsed_, now_elapsed());
  rep["evaluator"] = ev_.describe();
  write_text_file((dir_ / "report.json").string(), rep.dump(2) + "\n");
}

CalibrationOutcome Calibration::run() {
  dir_ = opt_.out_dir;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec)
    throw std::runtime_error("cannot create output directory '" + dir_.string() +
                             "': " + ec.message());
  // The journal's identity: everything that decides which tests run.
  std::ostringstream args;
  args << to_toml(base_) << "\ntarget=" << opt_.target_origin << "\nfree=";
  for (const std::string& f : opt_.free) args << f << ",";
  args << "\nbounds=";
  for (const std::string& b : opt_.bounds) args << b << ",";
  args << "\nscreen_count=" << opt_.screen_count << "\nelastic_strain=" << opt_.elastic_strain;
  if (curves_) args << "\ncurves=" << opt_.curves_origin;
  journal_ = std::make_unique<Journal>((dir_ / "journal.jsonl").string(), args.str());
  if (journal_->resumed()) {
    offset_ = journal_->last_elapsed();
    log("resuming from %s: %zu tests journaled (%.0f s of calibration time)%s",
        (dir_ / "journal.jsonl").c_str(), journal_->size(), offset_,
        journal_->header_matches() ? "" : "; the arguments differ: only identical tests replay");
  }
  t_session_ = std::chrono::steady_clock::now();
  log("%zu free parameters, %zu error terms at %zu pressures; evaluator: %s", space_.size(),
      slots_.size(), target_.rows.size(), ev_.describe().c_str());
  for (const FreeParameter& p : space_.params())
    log("  %-18s start %-10s bounds [%s, %s]%s", p.key.c_str(), fmtg(p.start).c_str(),
        fmtg(p.lo).c_str(), fmtg(p.hi).c_str(), p.log_scale ? " (log)" : "");
  if (curves_)
    for (const TargetCurve& tc : curves_->curves)
      log("target curve at %g kPa: %d q points, %d epsv points, to eps1 = %g%s", tc.sigma3 / 1e3,
          tc.count(CurveQuantity::Deviator), tc.count(CurveQuantity::Volumetric), tc.eps1.back(),
          tc.eps1.back() > base_.test.axial_strain_max * 1.001
              ? " (past test.axial_strain_max: the points beyond it are not compared)"
              : "");
  setup_levels();
  if (!screening_) log("no screening level (packing file, or the sample is already small)");

  std::vector<int> elastic_p, strength_p, all_p;
  for (size_t p = 0; p < space_.size(); ++p) {
    all_p.push_back(int(p));
    if (is_elastic_key(space_.params()[p].key)) elastic_p.push_back(int(p));
    if (is_strength_key(space_.params()[p].key)) strength_p.push_back(int(p));
  }
  std::vector<Measure> elastic_m, strength_m;
  for (Measure m : {Measure::E, Measure::Nu})
    if (target_.has(m)) elastic_m.push_back(m);
  for (Measure m : {Measure::Phi, Measure::Psi})
    if (target_.has(m)) strength_m.push_back(m);
  const std::vector<Measure> all_m = measures_at(full_);
  std::string stopped_by = "converged";

  Candidate cur;
  cur.u = space_.to_unit(space_.start());
  Eigen::MatrixXd jac;
  // 1 elastic: kn sets E nearly linearly, alpha sets nu (paper §6 step 1)
  if (!elastic_p.empty() && !elastic_m.empty()) {
    log("phase elastic: %zu parameters against E/nu at the %s level", elastic_p.size(),
        screen_elastic_.name.c_str());
    notify_phase("elastic", screen_elastic_.name);
    Candidate c = gauss_newton("elastic", screen_elastic_, elastic_p, elastic_m, cur, 6, nullptr);
    if (c.ok) cur = c;
  }
  // 2 strength: mu and beta the peak and the dilatancy, eta the post-peak (steps 2-3)
  if (need_strength_ && !strength_p.empty() && !strength_m.empty() && !out_of_time()) {
    log("phase strength: %zu parameters against phi/psi at the %s level", strength_p.size(),
        screen_.name.c_str());
    notify_phase("strength", screen_.name);
    Candidate start = cur;
    start.id = -1;  // not yet evaluated at this level
    Candidate c = gauss_newton("strength", screen_, strength_p, strength_m, start, 4, nullptr);
    if (c.ok) cur = c;
  }
  // 3 joint: every free parameter against every measure (the couplings: beta raises E, ...)
  const bool joint = need_strength_ || elastic_p.size() < space_.size();
  if (joint && !out_of_time()) {
    log("phase joint: %zu parameters at the %s level", space_.size(), screen_.name.c_str());
    notify_phase("joint", screen_.name);
    Candidate start = cur;
    if (start.level != screen_.name) start.id = -1;
    Candidate c = gauss_newton("joint", screen_, all_p, all_m, start, 3, &jac);
    if (c.ok) cur = c;
  }
  // 4 full: the screen optimum on the full sample, then output space mapping (above)
  if (screening_ && !out_of_time()) {
    log("phase full: the screen optimum on the full sample (%s level), corrected screen "
        "steps between",
        full_.name.c_str());
    Candidate start = cur;
    if (start.level != screen_.name || start.id < 0) {
      start.id = -1;
      start = evaluate("joint", screen_, {start.u}).front();
    }
    if (start.ok) {
      Candidate c = space_mapping(start, all_p, all_m, &jac);
      if (c.ok) cur = c;
    }
  }
  // 5 refine: derivative-free joint refinement on the full level
  if (!out_of_time()) {
    Candidate start = best_full_.id >= 0 ? best_full_ : cur;
    if (start.level != full_.name) {
      start.id = -1;
      start = evaluate("full", full_, {start.u}).front();
    }
    if (start.ok && !out_of_time()) {
      log("phase refine: NLopt %s from candidate %lld (error %.4g), at most %d candidates",
          space_.size() >= 2 ? "BOBYQA" : "Sbplx", (long long)start.id, start.objective,
          opt_.refine_evaluations);
      notify_phase("refine", full_.name);
      refine(full_, start);
    }
  }
  const bool interrupted = opt_.stop && opt_.stop->load();
  if (interrupted)
    stopped_by = "interrupted";
  else if (elapsed_ > opt_.budget_minutes * 60)
    stopped_by = "budget";
  Candidate best = best_so_far();
  CalibrationOutcome out;
  if (best.id < 0) {
    log("no candidate completed every test; nothing calibrated");
    write_tables();
    out.exit_code = interrupted ? 3 : 1;
    out.runs = runs_;
    out.replayed = replayed_;
    return out;
  }
  search_elapsed_ = elapsed_;
  log("best: candidate %lld (%s level), error %.4g; search %.0f s, %lld tests run, %lld replayed",
      (long long)best.id, best.level.c_str(), best.objective, elapsed_, (long long)runs_,
      (long long)replayed_);
  json verification = json::object();
  bool verified = false;
  if (!interrupted) {
    write_outputs(best, verification, false, stopped_by);  // something usable before the check
    verified = verify(best.x, verification);
    if (opt_.sensitivity && !(opt_.stop && opt_.stop->load())) sensitivity(best);
  }
  write_tables();
  write_outputs(best, verification, verified, stopped_by);
  out.calibrated = best.x;
  out.runs = runs_;
  out.replayed = replayed_;
  out.verified = verified;
  out.within_tolerance = verified && verification.value("within_tolerance", false);
  if (verified && !opt_.quiet) {
    std::fprintf(stderr, "calibrate: verification (the series of calibrated.toml):\n");
    std::printf("%10s %10s %10s %8s %8s %9s %9s %9s %9s\n", "sigma3_kPa", "E_MPa", "E_lab", "nu",
                "nu_lab", "phi_deg", "phi_lab", "psi_deg", "psi_lab");
    for (const json& r : verification["per_target"]) {
      auto g = [&](const char* k) {
        return r.contains(k) && !r[k].is_null() ? r[k].get<double>() : kNan;
      };
      std::printf("%10.0f %10.2f %10.2f %8.3f %8.3f %9.2f %9.2f %9.2f %9.2f", g("sigma3_kPa"),
                  g("young_modulus_MPa"), g("target_young_modulus_MPa"), g("poisson_ratio"),
                  g("target_poisson_ratio"), g("peak_friction_angle_deg"),
                  g("target_peak_friction_angle_deg"), g("dilatancy_angle_deg"),
                  g("target_dilatancy_angle_deg"));
      if (curves_)
        std::printf("  curve misfit q %.3f epsv %.3f", g("error_q_curve_rel"),
                    g("error_epsv_curve_rel"));
      std::printf("\n");
    }
  }
  out.exit_code = interrupted ? 3 : (verified ? 0 : 1);
  return out;
}

}  // namespace

double normalised_term(Measure m, double sim, double target, const Tolerances& tol) {
  if (!std::isfinite(sim)) return std::numeric_limits<double>::quiet_NaN();
  switch (m) {
    case Measure::E:  // log form: linear in log kn (E ~ kn), = relative error near 0
      return sim > 0 ? std::log(sim / target) / tol.e_rel
                     : std::numeric_limits<double>::quiet_NaN();
    case Measure::Nu:
      return (sim / target - 1) / tol.nu_rel;
    case Measure::Phi:
      return (sim - target) / tol.phi_deg;
    case Measure::Psi:
      return (sim - target) / tol.psi_deg;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

CalibrationTargets load_calibration_targets(const std::string& table_path,
                                            const std::string& curves_path) {
  if (table_path.empty() && curves_path.empty())
    throw TargetError(
        "calibrate needs a target: a table (--target) and/or measured curves "
        "(--target-curves)");
  CalibrationTargets t;
  t.table_path = table_path;
  t.curves_path = curves_path;
  if (!table_path.empty()) t.table = load_target_table(table_path);
  if (!curves_path.empty()) {
    t.curves = load_target_curves(curves_path);
    if (table_path.empty()) t.table.origin = curves_path;
    add_curve_pressures(t.table, t.curves);
  }
  return t;
}

void CalibrationTargets::apply_to(CalibrationOptions& opt) const {
  opt.target_origin = table_path.empty() ? curves_path : table_path;
  opt.curves = curves_path.empty() ? nullptr : &curves;
  opt.curves_origin = curves_path;
}

CalibrationOutcome run_calibration(const TriaxConfig& base, const TargetTable& target,
                                   const CalibrationOptions& opt, Evaluator& evaluator) {
  Calibration c(base, target, opt, evaluator);
  return c.run();
}

}  // namespace triax::studies
