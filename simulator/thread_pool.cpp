#include "simulator/thread_pool.h"

#include <algorithm>

namespace swarmanoid::sim {

ThreadPool::ThreadPool(unsigned threads) {
  for (unsigned i = 1; i < std::max(1u, threads); ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::Work(const Job& job) {
  while (true) {
    const std::size_t begin = next_.fetch_add(job.chunk, std::memory_order_relaxed);
    if (begin >= job.n) break;
    job.call(job.context, begin, std::min(job.n, begin + job.chunk));
  }
}

namespace {

// Spin iterations before a thread blocks: long enough to bridge the gap between two phases of
// a tick, short enough not to burn a core between runs.
constexpr int kSpins = 4000;

inline void CpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__) || defined(__arm__)
  asm volatile("yield");
#endif
}

}  // namespace

void ThreadPool::Run(const Job& job) {
  next_.store(0, std::memory_order_relaxed);
  busy_.store(static_cast<unsigned>(workers_.size()), std::memory_order_relaxed);
  job_.store(&job, std::memory_order_relaxed);
  {
    std::lock_guard lock(mutex_);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  Work(job);
  for (int i = 0; i < kSpins; ++i) {
    if (busy_.load(std::memory_order_acquire) == 0) return;
    CpuRelax();
  }
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return busy_.load(std::memory_order_acquire) == 0; });
}

void ThreadPool::WorkerLoop() {
  std::uint64_t seen = 0;
  while (true) {
    bool fresh = false;
    for (int i = 0; i < kSpins && !fresh; ++i) {
      fresh = generation_.load(std::memory_order_acquire) != seen;
      if (!fresh) CpuRelax();
    }
    if (!fresh) {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_.load(std::memory_order_acquire) != seen; });
      if (stop_) return;
    }
    seen = generation_.load(std::memory_order_acquire);
    Work(*job_.load(std::memory_order_relaxed));
    if (busy_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard lock(mutex_);
      done_.notify_one();
    }
  }
}

}  // namespace swarmanoid::sim
