// The local back end: J worker threads in this process pull jobs from one queue; their
// events are queued and delivered on the thread that called run().
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <variant>

#include "app/studies/farm.hpp"
#include "app/studies/sample_cache.hpp"

namespace triax::studies {

namespace {

class LocalFarm final : public Farm {
 public:
  explicit LocalFarm(const FarmOptions& o) : opts_(o), cache_(o.sample_cache) {
    if (opts_.jobs < 1) opts_.jobs = 1;
  }

  int workers() const override { return opts_.jobs; }
  std::string describe() const override {
    return "local, " + std::to_string(opts_.jobs) + (opts_.jobs == 1 ? " job" : " jobs") +
           " at once";
  }

  std::vector<FarmResult> run(const std::vector<FarmJob>& jobs, const FarmEvents& ev) override {
    struct Started {
      int64_t id;
      int worker;
    };
    struct Point {
      int64_t id;
      CurvePoint p;
    };
    struct Finished {
      size_t k;
      FarmResult r;
    };
    using Event = std::variant<Started, Point, Finished>;
    std::mutex mu;
    std::condition_variable cv;
    std::deque<Event> events;
    std::vector<size_t> pending(jobs.size());
    for (size_t k = 0; k < jobs.size(); ++k) pending[k] = k;
    std::vector<std::string> keys(jobs.size());
    if (opts_.share_samples)
      for (size_t k = 0; k < jobs.size(); ++k) keys[k] = sample_key(jobs[k].config);
    std::vector<FarmResult> results(jobs.size());
    for (size_t k = 0; k < jobs.size(); ++k) results[k].id = jobs[k].id;

    // Next job for a free worker: one whose sample is ready, else one that needs a sample
    // nobody is preparing, else the first (it waits for the sample being prepared).
    auto take = [&]() -> std::optional<size_t> {
      if (pending.empty() || (opts_.stop && opts_.stop->load())) return std::nullopt;
      size_t pick = 0;
      bool found = false;
      for (size_t n = 0; n < pending.size() && !found; ++n)
        if (keys[pending[n]].empty() || cache_.ready(keys[pending[n]])) pick = n, found = true;
      for (size_t n = 0; n < pending.size() && !found; ++n)
        if (!cache_.has(keys[pending[n]])) pick = n, found = true;
      const size_t k = pending[pick];
      pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(pick));
      return k;
    };

    auto worker = [&](int slot) {
      for (;;) {
        std::optional<size_t> k;
        {
          std::lock_guard lock(mu);
          k = take();
          if (!k) return;
          events.push_back(Started{jobs[*k].id, slot});
        }
        cv.notify_all();
        const FarmJob& job = jobs[*k];
        std::function<void(const CurvePoint&)> on_point;
        if (ev.on_point)
          on_point = [&, id = job.id](const CurvePoint& p) {
            {
              std::lock_guard lock(mu);
              events.push_back(Point{id, p});
            }
            cv.notify_all();
          };
        FarmResult r =
            run_job(job, opts_.share_samples ? &cache_ : nullptr, opts_.stop, on_point, slot);
        {
          std::lock_guard lock(mu);
          events.push_back(Finished{*k, std::move(r)});
        }
        cv.notify_all();
      }
    };

    const int n_threads = static_cast<int>(std::min<size_t>(opts_.jobs, jobs.size()));
    std::vector<std::thread> threads;
    for (int s = 0; s < n_threads; ++s) threads.emplace_back(worker, s);
    size_t finished = 0;
    size_t started = 0;
    const auto tick = std::chrono::duration<double>(ev.tick_seconds > 0 ? ev.tick_seconds : 1.0);
    auto last_tick = std::chrono::steady_clock::now();
    std::unique_lock lock(mu);
    while (finished < started || finished < jobs.size()) {
      cv.wait_for(lock, std::chrono::duration_cast<std::chrono::milliseconds>(tick),
                  [&] { return !events.empty(); });
      while (!events.empty()) {
        Event e = std::move(events.front());
        events.pop_front();
        lock.unlock();
        if (auto* s = std::get_if<Started>(&e)) {
          ++started;
          if (ev.on_started) ev.on_started(s->id, s->worker);
        } else if (auto* p = std::get_if<Point>(&e)) {
          if (ev.on_point) ev.on_point(p->id, p->p);
        } else {
          Finished& f = std::get<Finished>(e);
          ++finished;
          if (ev.on_finished) ev.on_finished(f.r);
          results[f.k] = std::move(f.r);
        }
        lock.lock();
      }
      const auto now = std::chrono::steady_clock::now();
      if (now - last_tick >= tick) {
        last_tick = now;
        lock.unlock();
        if (ev.on_tick) ev.on_tick();
        lock.lock();
      }
      // Stopped: no more jobs start; done once the running ones have returned.
      // (Every taken job's Started is queued under the lock that took it, so once the queue
      // is drained, finished == started means nothing is running.)
      if (opts_.stop && opts_.stop->load() && finished == started) break;
    }
    lock.unlock();
    for (auto& t : threads) t.join();
    return results;
  }

 private:
  FarmOptions opts_;
  SampleCache cache_;
};

}  // namespace

std::unique_ptr<Farm> make_local_farm(const FarmOptions& opts) {
  return std::make_unique<LocalFarm>(opts);
}

}  // namespace triax::studies
