#include "app/studies/calibration_evaluator.hpp"

#include <chrono>
#include <mutex>
#include <thread>

#include "engine/error.hpp"
#include "engine/packing_io.hpp"

namespace triax::studies {

EvalResult run_eval_job(const EvalJob& job, const std::atomic<bool>* stop) {
  EvalResult r;
  r.id = job.id;
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<TriaxialTest> test;
  try {
    test = std::make_unique<TriaxialTest>(job.config);
    while (test->advance(500)) {
      if (stop && stop->load()) test->request_stop("interrupted");
    }
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  if (test) {
    r.summary = test->summary();
    if (job.keep_curve) r.curve = test->curve();
    r.ok = test->stage() == Stage::Done;
    if (!r.ok && r.error.empty()) r.error = test->progress().message;
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

namespace {

class LocalEvaluator final : public Evaluator {
 public:
  LocalEvaluator(int jobs, const std::atomic<bool>* stop) : jobs_(std::max(1, jobs)), stop_(stop) {}

  std::vector<EvalResult> evaluate(const std::vector<EvalJob>& jobs,
                                   const std::function<void(const EvalResult&)>& on_done) override {
    std::vector<EvalResult> out(jobs.size());
    std::atomic<size_t> next{0};
    std::mutex m;
    auto work = [&]() {
      for (;;) {
        const size_t k = next.fetch_add(1);
        if (k >= jobs.size()) return;
        EvalResult r;
        if (stop_ && stop_->load()) {
          r.id = jobs[k].id;
          r.error = "not started";
        } else {
          r = run_eval_job(jobs[k], stop_);
        }
        std::lock_guard<std::mutex> lock(m);
        out[k] = std::move(r);
        if (on_done) on_done(out[k]);
      }
    };
    const int n = std::min<int>(jobs_, static_cast<int>(jobs.size()));
    std::vector<std::thread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    return out;
  }
  int workers() const override { return jobs_; }
  std::string describe() const override {
    return "local, " + std::to_string(jobs_) + (jobs_ == 1 ? " test" : " tests") + " at once";
  }

 private:
  int jobs_;
  const std::atomic<bool>* stop_;
};

}  // namespace

std::unique_ptr<Evaluator> make_local_evaluator(int jobs, const std::atomic<bool>* stop) {
  return std::make_unique<LocalEvaluator>(jobs, stop);
}

}  // namespace triax::studies
