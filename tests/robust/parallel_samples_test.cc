// RunSamplesInParallel (tsm/robust/parallel_samples.h): every index is run
// and sunk exactly once whatever the thread count, a worker's exception is
// rethrown after the workers join, and the stop flag ends the run early.
#include "tsm/robust/parallel_samples.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace tsm {
namespace {

std::vector<std::uint64_t> Indices(std::uint64_t n, std::uint64_t stride = 1) {
  std::vector<std::uint64_t> out;
  for (std::uint64_t i = 0; i < n; ++i) out.push_back(3 + stride * i);
  return out;
}

// A deterministic function of the index that takes a little time.
double Work(std::uint64_t index) {
  double x = static_cast<double>(index);
  for (int k = 0; k < 2000; ++k) x = x * 0.999 + 1.0 / (1.0 + static_cast<double>(k));
  return x;
}

std::map<std::uint64_t, double> RunAll(const std::vector<std::uint64_t>& indices, int threads,
                                       std::map<std::uint64_t, int>* work_calls = nullptr) {
  std::map<std::uint64_t, double> results;
  std::map<std::uint64_t, int> sink_calls;
  std::mutex calls_mutex;
  const std::function<double(std::uint64_t)> work = [&](std::uint64_t i) {
    if (work_calls != nullptr) {
      const std::lock_guard<std::mutex> lock(calls_mutex);
      ++(*work_calls)[i];
    }
    return Work(i);
  };
  const std::function<void(std::uint64_t, double&&)> sink = [&](std::uint64_t i, double&& r) {
    ++sink_calls[i];  // under the function's lock
    results[i] = r;
  };
  RunSamplesInParallel(indices, threads, work, sink);
  for (const auto& [i, n] : sink_calls)
    EXPECT_EQ(n, 1) << "index " << i << " sunk " << n << " times";
  return results;
}

TEST(RunSamplesInParallelTest, VisitsEveryIndexOnce) {
  const std::vector<std::uint64_t> indices = Indices(500, 7);
  for (int threads : {1, 2, 4, 8}) {
    std::map<std::uint64_t, int> work_calls;
    const std::map<std::uint64_t, double> results = RunAll(indices, threads, &work_calls);
    ASSERT_EQ(results.size(), indices.size()) << threads << " threads";
    ASSERT_EQ(work_calls.size(), indices.size()) << threads << " threads";
    for (std::uint64_t i : indices) {
      EXPECT_EQ(results.count(i), 1u) << i;
      EXPECT_EQ(work_calls[i], 1) << "index " << i << " run " << work_calls[i] << " times";
    }
  }
}

TEST(RunSamplesInParallelTest, ResultsDoNotDependOnTheThreadCount) {
  const std::vector<std::uint64_t> indices = Indices(300);
  const std::map<std::uint64_t, double> one = RunAll(indices, 1);
  EXPECT_EQ(RunAll(indices, 2), one);
  EXPECT_EQ(RunAll(indices, 3), one);
  EXPECT_EQ(RunAll(indices, 4), one);
  // 0 or negative threads run on the calling thread alone.
  EXPECT_EQ(RunAll(indices, 0), one);
  EXPECT_EQ(RunAll(indices, -2), one);
}

TEST(RunSamplesInParallelTest, EmptyIndexListRunsNothing) {
  int calls = 0;
  RunSamplesInParallel<int>(
      {}, 4, [&](std::uint64_t) { return ++calls; }, [&](std::uint64_t, int&&) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(RunSamplesInParallelTest, WorkerExceptionIsRethrownAfterJoining) {
  for (int threads : {1, 4}) {
    std::atomic<int> sunk{0};
    std::atomic<int> started{0};
    const std::function<int(std::uint64_t)> work = [&](std::uint64_t i) {
      ++started;
      if (i == 40) throw std::runtime_error("sample 40 failed");
      return static_cast<int>(i);
    };
    const std::function<void(std::uint64_t, int&&)> sink = [&](std::uint64_t, int&&) { ++sunk; };
    try {
      RunSamplesInParallel(Indices(1000, 1), threads, work, sink);
      FAIL() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "sample 40 failed");
    }
    // The run stops handing out indices after the failure.
    EXPECT_LT(started.load(), 1000) << threads << " threads";
    EXPECT_LT(sunk.load(), 1000);
  }
}

TEST(RunSamplesInParallelTest, SinkExceptionIsRethrown) {
  const std::function<int(std::uint64_t)> work = [](std::uint64_t i) {
    return static_cast<int>(i);
  };
  const std::function<void(std::uint64_t, int&&)> sink = [](std::uint64_t i, int&&) {
    if (i == 10) throw std::logic_error("sink failed");
  };
  EXPECT_THROW(RunSamplesInParallel(Indices(100, 1), 3, work, sink), std::logic_error);
}

TEST(RunSamplesInParallelTest, StopFlagEndsTheRunEarly) {
  for (int threads : {1, 2, 4}) {
    std::atomic<bool> stop{false};
    int sunk = 0;
    const std::function<int(std::uint64_t)> work = [](std::uint64_t i) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      return static_cast<int>(i);
    };
    const std::function<void(std::uint64_t, int&&)> sink = [&](std::uint64_t, int&&) {
      if (++sunk == 20) stop.store(true);
    };
    RunSamplesInParallel(Indices(10000, 1), threads, work, sink, &stop);
    // The samples in flight when the flag was set still finish (and are sunk).
    EXPECT_GE(sunk, 20) << threads << " threads";
    EXPECT_LE(sunk, 20 + threads) << threads << " threads";
  }
  // A flag already set runs nothing.
  std::atomic<bool> stop{true};
  int calls = 0;
  RunSamplesInParallel<int>(
      Indices(10, 1), 2, [&](std::uint64_t) { return 0; }, [&](std::uint64_t, int&&) { ++calls; },
      &stop);
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace tsm
