#pragma once
// Runs independent samples on a fixed set of worker threads. Each sample's
// result is handed to a sink, one at a time, in completion order; whatever
// the sink builds must therefore not depend on that order (the study sorts
// by sample index).
#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tsm {

/// Calls sink(index, work(index)) for every index, `work` on `threads`
/// workers and `sink` under a lock. Stops early (finishing the samples in
/// flight) when `stop` becomes true. The first exception of a worker or the
/// sink is rethrown after all workers have joined.
template <typename Result>
void RunSamplesInParallel(const std::vector<std::uint64_t>& indices, int threads,
                          const std::function<Result(std::uint64_t)>& work,
                          const std::function<void(std::uint64_t, Result&&)>& sink,
                          const std::atomic<bool>* stop = nullptr) {
  std::atomic<size_t> next{0};
  std::mutex mutex;
  std::exception_ptr error;
  auto worker = [&]() {
    for (;;) {
      if (stop != nullptr && stop->load()) return;
      const size_t k = next.fetch_add(1);
      if (k >= indices.size()) return;
      try {
        Result r = work(indices[k]);
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) sink(indices[k], std::move(r));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next.store(indices.size());
      }
    }
  };
  const int n = std::max(1, threads);
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace tsm
