// A small fork-join pool for the step loop. Work is split statically (thread t always
// gets the t-th contiguous block), so results never depend on scheduling. Workers spin
// briefly between dispatches (a step has several short parallel phases) and then sleep
// on a futex, so an idle engine costs no CPU. OpenMP's passive waiting cost ~1 ms per
// parallel region on a loaded 2-core machine, more than a whole step.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace triax {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);  // threads >= 1; threads - 1 workers are started
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls f(begin, end) for static blocks of [0, n), at least `grain` items each, one
  // block per thread; returns when all blocks are done. Small ranges run inline: waking a
  // peer costs more than the work.
  template <class F>
  void for_range(int64_t n, F&& f, int64_t grain = 1) {
    const int parts =
        static_cast<int>(std::clamp<int64_t>(n / std::max<int64_t>(grain, 1), 1, size()));
    if (parts == 1) {
      f(int64_t{0}, n);
      return;
    }
    struct Ctx {
      F* f;
      int64_t n;
      int parts;
    } ctx{&f, n, parts};
    dispatch(
        [](void* c, int t) {
          auto* x = static_cast<Ctx*>(c);
          if (t < x->parts) (*x->f)(x->n * t / x->parts, x->n * (t + 1) / x->parts);
        },
        &ctx);
  }

  // How many blocks for_blocks splits n items into: one per thread, `grain` items or more
  // each (1 when n is small).
  int blocks(int64_t n, int64_t grain = 1) const {
    return static_cast<int>(std::clamp<int64_t>(n / std::max<int64_t>(grain, 1), 1, size()));
  }

  // Calls f(b, begin, end) for the static blocks b < parts of [0, n), block b being
  // [n b / parts, n (b + 1) / parts), for per-block results combined in block order.
  template <class F>
  void for_blocks(int64_t n, int parts, F&& f) {
    parts = std::clamp(parts, 1, size());
    if (parts == 1) {
      f(0, int64_t{0}, n);
      return;
    }
    for_threads([&](int t) {
      if (t < parts) f(t, n * t / parts, n * (t + 1) / parts);
    });
  }

  // Calls f(thread_index) on every thread.
  template <class F>
  void for_threads(F&& f) {
    if (size() == 1) {
      f(0);
      return;
    }
    dispatch([](void* c, int t) { (*static_cast<F*>(c))(t); }, &f);
  }

 private:
  using Task = void (*)(void*, int);
  void dispatch(Task task, void* ctx);
  void worker(int index);

  std::vector<std::thread> workers_;
  std::atomic<uint64_t> epoch_{0};
  std::atomic<int> remaining_{0};
  std::atomic<bool> stop_{false};
  Task task_ = nullptr;
  void* ctx_ = nullptr;
};

// Holds a pool for an object that may be copied (a World): copies start without one and
// make their own on first use.
class PoolHandle {
 public:
  PoolHandle() = default;
  PoolHandle(const PoolHandle&) {}
  PoolHandle& operator=(const PoolHandle&) { return *this; }
  ThreadPool& get(int threads) {
    if (!pool_ || pool_->size() != threads) pool_ = std::make_unique<ThreadPool>(threads);
    return *pool_;
  }

 private:
  std::unique_ptr<ThreadPool> pool_;
};

}  // namespace triax
