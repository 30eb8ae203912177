#include "engine/thread_pool.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define TRIAX_PAUSE() _mm_pause()
#else
#define TRIAX_PAUSE() std::this_thread::yield()
#endif

namespace triax {

namespace {
constexpr int kPauseSpins = 1 << 11;  // busy-wait first: phases are a few us apart
constexpr int kSpins = 1 << 14;       // then yield (the peer may be descheduled), then sleep

inline void backoff(int spins) {
  if (spins < kPauseSpins)
    TRIAX_PAUSE();
  else
    std::this_thread::yield();
}
}  // namespace

ThreadPool::ThreadPool(int threads) {
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { worker(t); });
}

ThreadPool::~ThreadPool() {
  stop_.store(true, std::memory_order_release);
  epoch_.fetch_add(1, std::memory_order_acq_rel);
  epoch_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::dispatch(Task task, void* ctx) {
  task_ = task;
  ctx_ = ctx;
  remaining_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  epoch_.fetch_add(1, std::memory_order_release);
  epoch_.notify_all();
  task(ctx, 0);
  int spins = 0;
  for (int left; (left = remaining_.load(std::memory_order_acquire)) != 0;) {
    if (++spins < kSpins)
      TRIAX_PAUSE();
    else
      remaining_.wait(left, std::memory_order_acquire);
  }
}

void ThreadPool::worker(int index) {
  uint64_t seen = 0;
  for (;;) {
    uint64_t e;
    int spins = 0;
    while ((e = epoch_.load(std::memory_order_acquire)) == seen) {
      if (++spins < kSpins)
        TRIAX_PAUSE();
      else
        epoch_.wait(seen, std::memory_order_acquire);
    }
    seen = e;
    if (stop_.load(std::memory_order_acquire)) return;
    task_(ctx_, index);
    if (remaining_.fetch_sub(1, std::memory_order_acq_rel) == 1) remaining_.notify_one();
  }
}

}  // namespace triax
