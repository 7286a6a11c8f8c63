#pragma once
// A fixed set of worker threads that runs batches of independent jobs, the
// calling thread among them. One pool serves a whole tuning run or
// robustness study, so no threads are started per candidate or sample.
// Which thread runs a job never changes its result: callers write job k's
// result to slot k (or sort what a sink collected), so the outcome is the
// same whatever the thread count.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tsm {

/// `requested` threads, or one per core when it is 0 (what `--threads 0` means).
int ThreadCount(int requested);

class ThreadPool {
 public:
  /// `threads` workers in all, the caller's included (<= 1: the caller alone).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Threads that run a batch, the caller's included.
  int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// Runs job(k) once for every k in [0, count) and returns when all have
  /// finished. After a job throws, or once `stop` reads true, no further job
  /// starts (those in flight finish); the first exception is rethrown here.
  /// A call from inside one of this pool's jobs runs on the calling thread;
  /// calls from several outside threads take turns.
  void ForEach(std::size_t count, const std::function<void(std::size_t)>& job,
               const std::atomic<bool>* stop = nullptr);

 private:
  struct Batch {
    const std::function<void(std::size_t)>* job = nullptr;
    std::size_t count = 0;
    const std::atomic<bool>* stop = nullptr;
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;  ///< the first one, under mutex_
  };
  void WorkerLoop();
  void Drain(Batch& batch);

  std::vector<std::thread> workers_;
  std::mutex batch_turn_;  ///< one batch at a time
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  Batch* batch_ = nullptr;
  std::uint64_t generation_ = 0;
  std::size_t workers_done_ = 0;  ///< workers finished with the current batch
  bool quit_ = false;
};

/// job(k) for every k in [0, count): on `pool` when given, else in order on
/// the calling thread.
inline void ForEachOn(ThreadPool* pool, std::size_t count,
                      const std::function<void(std::size_t)>& job) {
  if (pool) {
    pool->ForEach(count, job);
  } else {
    for (std::size_t k = 0; k < count; ++k) job(k);
  }
}

/// Calls sink(index, work(index)) for every index: `work` on the pool's
/// threads, `sink` one call at a time in completion order (whatever it
/// builds must not depend on that order). Stops early like ForEach; the
/// first exception of `work` or `sink` reaches the caller.
template <typename Result>
void ForEachIndex(ThreadPool& pool, const std::vector<std::uint64_t>& indices,
                  const std::function<Result(std::uint64_t)>& work,
                  const std::function<void(std::uint64_t, Result&&)>& sink,
                  const std::atomic<bool>* stop = nullptr) {
  std::mutex sink_mutex;
  pool.ForEach(
      indices.size(),
      [&](std::size_t k) {
        Result r = work(indices[k]);
        const std::lock_guard<std::mutex> lock(sink_mutex);
        sink(indices[k], std::move(r));
      },
      stop);
}

}  // namespace tsm
