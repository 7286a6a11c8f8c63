#include "tsm/common/thread_pool.h"

#include <algorithm>
#include <thread>

namespace tsm {
namespace {

// The pool whose job the current thread is running, to run nested batches
// inline instead of waiting for workers that are busy with the outer one.
thread_local const ThreadPool* current_pool = nullptr;

}  // namespace

int ThreadCount(int requested) {
  return requested > 0 ? requested
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

ThreadPool::ThreadPool(int threads) {
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { WorkerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::Drain(Batch& batch) {
  const ThreadPool* outer = current_pool;
  current_pool = this;
  for (;;) {
    if (batch.stop != nullptr && batch.stop->load()) break;
    const std::size_t k = batch.next.fetch_add(1);
    if (k >= batch.count) break;
    try {
      (*batch.job)(k);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!batch.error) batch.error = std::current_exception();
      batch.next.store(batch.count);
    }
  }
  current_pool = outer;
}

void ThreadPool::WorkerLoop() {
  std::uint64_t seen = 0;
  for (;;) {
    Batch* batch = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || generation_ != seen; });
      if (quit_) return;
      seen = generation_;
      batch = batch_;
    }
    Drain(*batch);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      ++workers_done_;
    }
    finished_.notify_one();
  }
}

void ThreadPool::ForEach(std::size_t count, const std::function<void(std::size_t)>& job,
                         const std::atomic<bool>* stop) {
  Batch batch;
  batch.job = &job;
  batch.count = count;
  batch.stop = stop;
  if (workers_.empty() || current_pool == this || count <= 1) {
    Drain(batch);
  } else {
    const std::lock_guard<std::mutex> turn(batch_turn_);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      batch_ = &batch;
      workers_done_ = 0;
      ++generation_;
    }
    wake_.notify_all();
    Drain(batch);
    // Every worker takes part in every batch: wait until all have left it
    // before `batch` goes out of scope.
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [&] { return workers_done_ == workers_.size(); });
    batch_ = nullptr;
  }
  if (batch.error) std::rethrow_exception(batch.error);
}

}  // namespace tsm
