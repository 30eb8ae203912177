#include "app/studies/calibration/farm_evaluator.hpp"

namespace triax::studies {

namespace {

class FarmEvaluator final : public Evaluator {
 public:
  explicit FarmEvaluator(Farm& farm) : farm_(farm) {}

  std::vector<EvalResult> evaluate(const std::vector<EvalJob>& jobs,
                                   const std::function<void(const EvalResult&)>& on_done) override {
    std::vector<FarmJob> batch;
    batch.reserve(jobs.size());
    for (const EvalJob& j : jobs) {
      FarmJob f;
      f.id = j.id;
      f.config = j.config;
      f.label = j.label;
      f.keep_curve = j.keep_curve;
      batch.push_back(std::move(f));
    }
    FarmEvents ev;
    ev.on_finished = [&](const FarmResult& r) {
      if (on_done) on_done(convert(r));
    };
    const std::vector<FarmResult> res = farm_.run(batch, ev);
    std::vector<EvalResult> out;
    out.reserve(res.size());
    for (const FarmResult& r : res) out.push_back(convert(r));
    // Jobs the farm never started (stop): reported as such, not journaled.
    if (on_done)
      for (const EvalResult& r : out)
        if (r.error == "not started") on_done(r);
    return out;
  }
  int workers() const override { return farm_.workers(); }
  std::string describe() const override { return farm_.describe(); }

 private:
  static EvalResult convert(const FarmResult& r) {
    EvalResult e;
    e.id = r.id;
    e.ok = r.status == JobStatus::Done;
    e.error = r.status == JobStatus::Pending ? "not started" : r.error;
    if (r.status == JobStatus::Stopped && e.error.empty()) e.error = "stopped";
    e.summary = r.summary;
    e.curve = r.curve;
    e.wall_seconds = r.wall_seconds;
    return e;
  }
  Farm& farm_;
};

}  // namespace

std::unique_ptr<Evaluator> make_farm_evaluator(Farm& farm) {
  return std::make_unique<FarmEvaluator>(farm);
}

}  // namespace triax::studies
