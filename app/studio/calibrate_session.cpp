#include "app/studio/calibrate_session.hpp"

#include <algorithm>
#include <chrono>
#include <map>

#include "app/formats/config_file.hpp"
#include "app/studies/calibration/farm_evaluator.hpp"
#include "app/studies/farm.hpp"
#include "engine/packing_io.hpp"

namespace triax::studio {

using namespace triax::studies;

const char* calibration_state_name(CalibrationState s) {
  switch (s) {
    case CalibrationState::Running:
      return "running";
    case CalibrationState::Done:
      return "done";
    case CalibrationState::Stopped:
      return "stopped";
    case CalibrationState::Failed:
      return "failed";
  }
  return "?";
}

CalibrateSession::CalibrateSession(CalibrationSetup setup) : setup_(std::move(setup)) {
  targets_ = load_calibration_targets(setup_.target_path, setup_.curves_path);  // TargetError
  const ParameterSpace space(setup_.base, setup_.free, setup_.bounds);          // ConfigError: key
  work_.params = space.params();
  work_.phase = "starting";
  published_ = std::make_shared<const CalibrationProgress>(work_);
  thread_ = std::thread([this] { run(); });
}

CalibrateSession::~CalibrateSession() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

std::shared_ptr<const CalibrationProgress> CalibrateSession::progress() const {
  std::lock_guard lock(mu_);
  return published_;
}

void CalibrateSession::publish() {
  ++work_.serial;
  auto p = std::make_shared<const CalibrationProgress>(work_);  // the copy: outside the lock
  std::lock_guard lock(mu_);
  published_ = std::move(p);
}

void CalibrateSession::run() {
  const auto t0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  // Curves by test key: a test asked again (reused) or replayed shows the curve it had.
  std::map<std::string, SharedCurve> curves;
  CalibrationEvents ev;
  ev.keep_curves = true;
  ev.on_message = [&](const std::string& line) {
    work_.last_message = line;
    work_.wall_seconds = wall();
    publish();
  };
  ev.on_phase = [&](const std::string& phase, const std::string& level) {
    work_.phase = phase;
    work_.level = level;
    publish();
  };
  ev.on_test = [&](const CalibrationTestEvent& e) {
    CalibrationTestRow r;
    r.evaluation = e.evaluation;
    r.candidate = e.candidate;
    r.phase = e.phase;
    r.level = e.level;
    r.source = e.source;
    r.params = e.params;
    r.sigma3 = e.sigma3;
    r.ok = e.ok;
    r.error = e.error;
    r.macro = e.summary.macro;
    r.error_terms = e.error_terms;
    r.curve_terms = e.curve_terms;
    r.wall_seconds = e.wall_seconds;
    if (!e.curve.empty()) {
      r.curve = std::make_shared<const std::vector<CurvePoint>>(e.curve);
      if (e.ok) curves[e.key] = r.curve;
    } else if (auto it = curves.find(e.key); it != curves.end()) {
      r.curve = it->second;
    }
    work_.tests.push_back(std::move(r));
    work_.wall_seconds = wall();
    publish();
  };
  ev.on_candidate = [&](const CalibrationCandidateEvent& e) {
    CalibrationCandidatePoint c;
    c.id = e.candidate;
    c.phase = e.phase;
    c.level = e.level;
    c.x = e.x;
    c.ok = e.ok;
    c.decisive = e.decisive;
    c.objective = e.objective;
    c.largest_term = e.largest_term;
    c.best_objective = e.best_objective;
    work_.candidates.push_back(std::move(c));
    work_.best_candidate = e.best_candidate;
    work_.best_objective = e.best_objective;
    work_.best_x = e.best_x;
    work_.wall_seconds = wall();
    publish();
  };
  ev.on_verified = [&](const std::vector<double>& x,
                       const std::vector<CalibrationVerificationRow>& rows) {
    work_.verified_x = x;
    work_.verification.clear();
    for (const CalibrationVerificationRow& r : rows) {
      CalibrationVerifyRow v;
      v.sigma3 = r.sigma3;
      v.completed = r.completed;
      v.macro = r.summary.macro;
      v.curve = std::make_shared<const std::vector<CurvePoint>>(r.curve);
      work_.verification.push_back(std::move(v));
    }
    publish();
  };

  CalibrationOptions co = setup_;
  co.quiet = true;  // the log lines come through on_message
  // As the CLI: J tests at once share the cores (cores / J engine threads each) unless the
  // config names a thread count. The thread count does not change the results.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::max(1, setup_.jobs);
  co.threads_per_test =
      setup_.base.test.threads > 0 ? setup_.base.test.threads : std::max(1, cores / jobs);
  co.growth_threads = std::min(cores, co.threads_per_test * jobs);  // the tests wait for it
  co.stop = &stop_;
  co.events = &ev;
  try {
    FarmOptions fo;
    fo.jobs = jobs;
    fo.stop = &stop_;
    auto farm = make_local_farm(fo);
    auto evaluator = make_farm_evaluator(*farm);
    const CalibrationOutcome out = run_calibration(setup_.base, targets_, co, *evaluator);
    work_.exit_code = out.exit_code;
    work_.calibrated = out.calibrated;
    work_.runs = out.runs;
    work_.replayed = out.replayed;
    work_.verified = out.verified;
    work_.within_tolerance = out.within_tolerance;
    work_.state = out.exit_code == 0   ? CalibrationState::Done
                  : out.exit_code == 3 ? CalibrationState::Stopped
                                       : CalibrationState::Failed;
    if (out.exit_code == 1) work_.error = work_.last_message;
  } catch (const ConfigError& e) {
    work_.state = CalibrationState::Failed;
    work_.exit_code = 2;
    work_.error = e.what();
  } catch (const PackingError& e) {
    work_.state = CalibrationState::Failed;
    work_.exit_code = 2;
    work_.error = e.what();
  } catch (const std::exception& e) {
    work_.state = CalibrationState::Failed;
    work_.exit_code = 1;
    work_.error = std::string("calibration failed: ") + e.what();
  }
  work_.phase = calibration_state_name(work_.state);
  work_.wall_seconds = wall();
  publish();
  finished_.store(true);
}

}  // namespace triax::studio
