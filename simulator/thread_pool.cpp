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

void ThreadPool::Run(const Job& job) {
  {
    std::lock_guard lock(mutex_);
    next_.store(0, std::memory_order_relaxed);
    job_ = &job;
    busy_ = static_cast<unsigned>(workers_.size());
    ++generation_;
  }
  wake_.notify_all();
  Work(job);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return busy_ == 0; });
  job_ = nullptr;
}

void ThreadPool::WorkerLoop() {
  std::uint64_t seen = 0;
  while (true) {
    const Job* job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    Work(*job);
    {
      std::lock_guard lock(mutex_);
      if (--busy_ == 0) done_.notify_one();
    }
  }
}

}  // namespace swarmanoid::sim
