#pragma once
// A fixed pool of threads for the parallel phases of a tick. ParallelFor splits [0, n) into
// contiguous chunks taken from an atomic counter; the caller's thread works too. Work on
// different indices must be independent, which makes the result the same for any thread count.
#include <atomic>
#include <cstdint>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

namespace swarmanoid::sim {

class ThreadPool {
 public:
  explicit ThreadPool(unsigned threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  unsigned Size() const { return static_cast<unsigned>(workers_.size()) + 1; }

  // Calls fn(begin, end) over chunks covering [0, n) and returns when all are done. fn must
  // not throw (callers catch per item and report after the phase).
  template <typename F>
  void ParallelFor(std::size_t n, F&& fn) {
    if (n == 0) return;
    if (workers_.empty() || n < 64) {
      fn(std::size_t{0}, n);
      return;
    }
    Job job;
    job.n = n;
    job.chunk = std::max<std::size_t>(16, n / (Size() * 8));
    job.context = &fn;
    job.call = [](void* context, std::size_t b, std::size_t e) { (*static_cast<F*>(context))(b, e); };
    Run(job);
  }

 private:
  struct Job {
    std::size_t n = 0;
    std::size_t chunk = 1;
    void* context = nullptr;
    void (*call)(void*, std::size_t, std::size_t) = nullptr;
  };
  void Run(const Job& job);
  void Work(const Job& job);
  void WorkerLoop();

  std::vector<std::thread> workers_;
  // A new job is published by bumping generation_; workers spin on it briefly (the phases of a
  // tick follow each other within microseconds) and then sleep on wake_.
  std::atomic<const Job*> job_{nullptr};
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<unsigned> busy_{0};
  std::atomic<std::size_t> next_{0};
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  bool stop_ = false;  // guarded by mutex_
};

}  // namespace swarmanoid::sim
