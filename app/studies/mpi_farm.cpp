// The MPI back end. Rank 0 keeps the queue and hands one job at a time to each free rank
// (jobs differ in duration), preferring a job whose sample that rank already prepared; it
// runs jobs itself on a thread too, so no core idles. Only rank 0's main thread and the
// workers' main threads call MPI (MPI_THREAD_FUNNELED). Messages: a job (TOML config,
// directory, label) out, a result (summary, curve) back, a stop to release the workers.
#include <mpi.h>

#include <chrono>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "app/formats/config_file.hpp"
#include "app/studies/farm.hpp"
#include "app/studies/sample_cache.hpp"
#include "app/studies/wire.hpp"

namespace triax::studies {

namespace {
constexpr int kTagJob = 1, kTagResult = 2, kTagStop = 3;

void send(const Wire& w, int dest, int tag) {
  MPI_Send(w.bytes().data(), static_cast<int>(w.bytes().size()), MPI_BYTE, dest, tag,
           MPI_COMM_WORLD);
}

Wire receive(int source, int tag, MPI_Status* st) {
  MPI_Status probe;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &probe);
  int n = 0;
  MPI_Get_count(&probe, MPI_BYTE, &n);
  std::vector<char> b(static_cast<size_t>(n));
  MPI_Recv(b.data(), n, MPI_BYTE, probe.MPI_SOURCE, probe.MPI_TAG, MPI_COMM_WORLD, st);
  return Wire(std::move(b));
}

class MpiFarm final : public Farm {
 public:
  explicit MpiFarm(const FarmOptions& o) : opts_(o), cache_(o.sample_cache) {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      owns_mpi_ = true;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    // One job at a time per rank; a single rank uses --jobs slots.
    local_slots_ = size_ == 1 ? std::max(1, opts_.jobs) : 1;
    // Jobs at once on this node: the ranks that share its memory (times the local slots).
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &node_ranks_);
    MPI_Comm_free(&node);
  }
  ~MpiFarm() override {
    if (rank_ == 0) {
      Wire w;
      for (int r = 1; r < size_; ++r) send(w, r, kTagStop);
    }
    if (owns_mpi_) MPI_Finalize();
  }

  bool is_root() const override { return rank_ == 0; }
  int workers() const override { return size_ - 1 + local_slots_; }
  std::string describe() const override {
    return "MPI, " + std::to_string(size_) + (size_ == 1 ? " rank" : " ranks") +
           (size_ == 1 ? ", " + std::to_string(local_slots_) + " jobs at once" : "");
  }

  void serve() override {
    if (rank_ == 0) return;
    for (;;) {
      MPI_Status st;
      Wire w = receive(0, MPI_ANY_TAG, &st);
      if (st.MPI_TAG == kTagStop) return;
      FarmJob job;
      job.id = w.get<int64_t>();
      job.keep_curve = w.get<int32_t>() != 0;
      job.out_dir = w.get_string();
      job.label = w.get_string();
      const std::string toml = w.get_string();
      job.checkpoint = w.get<CheckpointPolicy>();
      job.resume = w.get<int32_t>() != 0;
      FarmResult r;
      try {
        job.config = parse_config(toml, job.label.empty() ? "job" : job.label);
        share(job.config);
        r = run_job(job, opts_.share_samples ? &cache_ : nullptr, opts_.stop, {}, rank_);
      } catch (const std::exception& e) {
        r.id = job.id;
        r.status = JobStatus::Failed;
        r.error = e.what();
      }
      r.worker = rank_;
      Wire out;
      put_result(out, r);
      send(out, 0, kTagResult);
    }
  }

  std::vector<FarmResult> run(const std::vector<FarmJob>& jobs, const FarmEvents& ev) override {
    std::vector<FarmResult> results(jobs.size());
    for (size_t k = 0; k < jobs.size(); ++k) results[k].id = jobs[k].id;
    std::deque<size_t> pending;
    for (size_t k = 0; k < jobs.size(); ++k) pending.push_back(k);
    std::vector<std::string> keys(jobs.size());
    for (size_t k = 0; k < jobs.size(); ++k) keys[k] = sample_key(jobs[k].config);
    // Workers: local slots 0..L-1 (threads here), then ranks 1..N-1 as L..L+N-2.
    const int n_workers = workers();
    std::vector<std::optional<size_t>> running(n_workers);
    std::vector<std::string> last_key(n_workers);
    struct LocalEvent {
      size_t k;
      std::optional<CurvePoint> point;  // set: a curve point; unset: the job ended
      FarmResult result;
    };
    std::mutex mu;
    std::deque<LocalEvent> local_events;
    std::vector<std::thread> threads(local_slots_);
    size_t finished = 0, started = 0;

    auto stopping = [&] { return opts_.stop && opts_.stop->load(); };
    auto pick = [&](int worker) -> std::optional<size_t> {
      if (pending.empty() || stopping()) return std::nullopt;
      auto it = pending.begin();
      for (auto j = pending.begin(); j != pending.end(); ++j)
        if (!keys[*j].empty() && keys[*j] == last_key[worker]) {
          it = j;
          break;
        }
      if (keys[*it] != last_key[worker] || keys[*it].empty()) {
        // Not one of ours: prefer a sample no other worker holds, else the first.
        for (auto j = pending.begin(); j != pending.end(); ++j) {
          bool held = false;
          for (int w = 0; w < n_workers; ++w)
            held = held || (!keys[*j].empty() && keys[*j] == last_key[w]);
          if (!held) {
            it = j;
            break;
          }
        }
      }
      const size_t k = *it;
      pending.erase(it);
      return k;
    };
    auto start = [&](int worker, size_t k) {
      running[worker] = k;
      last_key[worker] = keys[k];
      ++started;
      const FarmJob& job = jobs[k];
      if (worker < local_slots_) {
        if (threads[worker].joinable()) threads[worker].join();
        threads[worker] = std::thread([&, k, worker]() {
          std::function<void(const CurvePoint&)> on_point;
          if (ev.on_point)
            on_point = [&, k](const CurvePoint& p) {
              std::lock_guard lock(mu);
              local_events.push_back({k, p, {}});
            };
          FarmJob mine = jobs[k];
          share(mine.config);
          FarmResult r =
              run_job(mine, opts_.share_samples ? &cache_ : nullptr, opts_.stop, on_point, 0);
          std::lock_guard lock(mu);
          local_events.push_back({k, std::nullopt, std::move(r)});
        });
      } else {
        Wire w;
        w.put(job.id);
        w.put<int32_t>(job.keep_curve ? 1 : 0);
        w.put(job.out_dir);
        w.put(job.label);
        w.put(to_toml(job.config));
        w.put(job.checkpoint);
        w.put<int32_t>(job.resume ? 1 : 0);
        send(w, worker - local_slots_ + 1, kTagJob);
      }
      if (ev.on_started)
        ev.on_started(job.id, worker < local_slots_ ? 0 : worker - local_slots_ + 1);
    };
    auto finish = [&](int worker, FarmResult r) {
      const size_t k = *running[worker];
      running[worker].reset();
      ++finished;
      if (ev.on_finished) ev.on_finished(r);
      results[k] = std::move(r);
    };

    const auto tick = std::chrono::duration<double>(ev.tick_seconds > 0 ? ev.tick_seconds : 1.0);
    auto last_tick = std::chrono::steady_clock::now();
    for (;;) {
      for (int w = 0; w < n_workers; ++w)
        if (!running[w])
          if (auto k = pick(w)) start(w, *k);
      if (finished == started && (pending.empty() || stopping())) break;
      bool any = false;
      // Results from the ranks.
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &st);
      if (flag) {
        Wire w = receive(st.MPI_SOURCE, kTagResult, &st);
        FarmResult r = get_result(w);
        finish(st.MPI_SOURCE - 1 + local_slots_, std::move(r));
        any = true;
      }
      // Events of the local slots.
      std::deque<LocalEvent> evs;
      {
        std::lock_guard lock(mu);
        evs.swap(local_events);
      }
      for (LocalEvent& e : evs) {
        any = true;
        if (e.point) {
          if (ev.on_point) ev.on_point(jobs[e.k].id, *e.point);
          continue;
        }
        for (int w = 0; w < local_slots_; ++w)
          if (running[w] && *running[w] == e.k) {
            finish(w, std::move(e.result));
            break;
          }
      }
      const auto now = std::chrono::steady_clock::now();
      if (now - last_tick >= tick) {
        last_tick = now;
        if (ev.on_tick) ev.on_tick();
      }
      // Polling keeps MPI off the workers' threads; 2 ms of latency per job is nothing
      // next to a test, and the sleep leaves the core to them.
      if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    for (auto& t : threads)
      if (t.joinable()) t.join();
    return results;
  }

 private:
  void share(TriaxConfig& c) const {
    if (opts_.share_cores && c.test.threads == 0)
      c.test.threads = core_share(node_ranks_ * local_slots_);
  }
  FarmOptions opts_;
  SampleCache cache_;
  int rank_ = 0, size_ = 1;
  int local_slots_ = 1;
  int node_ranks_ = 1;
  bool owns_mpi_ = false;
};
}  // namespace

std::unique_ptr<Farm> make_mpi_farm(const FarmOptions& opts) {
  return std::make_unique<MpiFarm>(opts);
}

}  // namespace triax::studies
