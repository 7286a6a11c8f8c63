// ThreadPool and ForEachIndex (tsm/common/thread_pool.h): every job is run
// (and sunk) exactly once whatever the thread count, a worker's exception
// reaches the caller after the batch ends, the stop flag ends a batch early,
// and one pool serves many batches, nested ones included.
#include "tsm/common/thread_pool.h"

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
  ThreadPool pool(threads);
  ForEachIndex(pool, indices, work, sink);
  for (const auto& [i, n] : sink_calls)
    EXPECT_EQ(n, 1) << "index " << i << " sunk " << n << " times";
  return results;
}

TEST(ForEachIndexTest, VisitsEveryIndexOnce) {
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

TEST(ForEachIndexTest, ResultsDoNotDependOnTheThreadCount) {
  const std::vector<std::uint64_t> indices = Indices(300);
  const std::map<std::uint64_t, double> one = RunAll(indices, 1);
  EXPECT_EQ(RunAll(indices, 2), one);
  EXPECT_EQ(RunAll(indices, 3), one);
  EXPECT_EQ(RunAll(indices, 4), one);
  // 0 or negative threads run on the calling thread alone.
  EXPECT_EQ(RunAll(indices, 0), one);
  EXPECT_EQ(RunAll(indices, -2), one);
}

TEST(ForEachIndexTest, EmptyIndexListRunsNothing) {
  int calls = 0;
  ThreadPool pool(4);
  ForEachIndex<int>(
      pool, {}, [&](std::uint64_t) { return ++calls; }, [&](std::uint64_t, int&&) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ForEachIndexTest, WorkerExceptionIsRethrownAfterJoining) {
  for (int threads : {1, 4}) {
    std::atomic<int> sunk{0};
    std::atomic<int> started{0};
    // Each other sample takes 2 ms, so that the workers that did not fail
    // cannot run through all 1,000 before the failure is seen, however the
    // machine schedules them (instant samples made this check a race).
    const std::function<int(std::uint64_t)> work = [&](std::uint64_t i) {
      ++started;
      if (i == 40) throw std::runtime_error("sample 40 failed");
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      return static_cast<int>(i);
    };
    const std::function<void(std::uint64_t, int&&)> sink = [&](std::uint64_t, int&&) { ++sunk; };
    ThreadPool pool(threads);
    try {
      ForEachIndex(pool, Indices(1000, 1), work, sink);
      FAIL() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "sample 40 failed");
    }
    // The run stops handing out indices after the failure.
    EXPECT_LT(started.load(), 1000) << threads << " threads";
    EXPECT_LT(sunk.load(), 1000);
  }
}

TEST(ForEachIndexTest, SinkExceptionIsRethrown) {
  const std::function<int(std::uint64_t)> work = [](std::uint64_t i) {
    return static_cast<int>(i);
  };
  const std::function<void(std::uint64_t, int&&)> sink = [](std::uint64_t i, int&&) {
    if (i == 10) throw std::logic_error("sink failed");
  };
  ThreadPool pool(3);
  EXPECT_THROW(ForEachIndex(pool, Indices(100, 1), work, sink), std::logic_error);
}

TEST(ForEachIndexTest, StopFlagEndsTheRunEarly) {
  for (int threads : {1, 2, 4}) {
    std::atomic<bool> stop{false};
    int sunk = 0;
    const std::function<int(std::uint64_t)> work = [](std::uint64_t i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      return static_cast<int>(i);
    };
    const std::function<void(std::uint64_t, int&&)> sink = [&](std::uint64_t, int&&) {
      if (++sunk == 20) stop.store(true);
    };
    ThreadPool pool(threads);
    ForEachIndex(pool, Indices(10000, 1), work, sink, &stop);
    // The samples in flight when the flag was set still finish (and are sunk).
    EXPECT_GE(sunk, 20) << threads << " threads";
    EXPECT_LE(sunk, 20 + threads) << threads << " threads";
  }
  // A flag already set runs nothing.
  std::atomic<bool> stop{true};
  int calls = 0;
  ThreadPool pool(2);
  ForEachIndex<int>(
      pool, Indices(10, 1), [&](std::uint64_t) { return 0; },
      [&](std::uint64_t, int&&) { ++calls; }, &stop);
  EXPECT_EQ(calls, 0);
}

TEST(ThreadPoolTest, SizeCountsTheCaller) {
  EXPECT_EQ(ThreadPool(1).size(), 1);
  EXPECT_EQ(ThreadPool(0).size(), 1);
  EXPECT_EQ(ThreadPool(-3).size(), 1);
  EXPECT_EQ(ThreadPool(3).size(), 3);
}

TEST(ThreadPoolTest, ManyBatchesOnOnePoolRunEveryJobOnce) {
  ThreadPool pool(3);
  for (std::size_t count : {0, 1, 2, 3, 7, 64, 1000}) {
    std::vector<std::atomic<int>> runs(count);
    pool.ForEach(count, [&](std::size_t k) { ++runs[k]; });
    for (std::size_t k = 0; k < count; ++k) EXPECT_EQ(runs[k].load(), 1) << k << " of " << count;
  }
}

TEST(ThreadPoolTest, ResultsBySlotDoNotDependOnTheThreadCount) {
  auto run = [](int threads) {
    ThreadPool pool(threads);
    std::vector<double> out(257);
    pool.ForEach(out.size(), [&](std::size_t k) { out[k] = Work(k); });
    return out;
  };
  const std::vector<double> one = run(1);
  EXPECT_EQ(run(2), one);
  EXPECT_EQ(run(4), one);
}

TEST(ThreadPoolTest, WorkerExceptionReachesTheCaller) {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    std::atomic<int> started{0};
    try {
      pool.ForEach(1000, [&](std::size_t k) {  // 2 ms a job: no race (see above)
        ++started;
        if (k == 5) throw std::invalid_argument("job 5 failed");
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      });
      FAIL() << "no exception with " << threads << " threads";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "job 5 failed");
    }
    EXPECT_LT(started.load(), 1000) << threads << " threads";
    // The pool is usable again after a failed batch.
    std::atomic<int> runs{0};
    pool.ForEach(50, [&](std::size_t) { ++runs; });
    EXPECT_EQ(runs.load(), 50);
  }
}

TEST(ThreadPoolTest, ExceptionThrownOnAWorkerThreadReachesTheCaller) {
  ThreadPool pool(2);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> thrown{false};
  try {
    pool.ForEach(10000, [&](std::size_t) {
      if (std::this_thread::get_id() != caller && !thrown.exchange(true)) {
        throw std::runtime_error("from a worker");
      }
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    });
    // The caller may have run every job before the worker woke up.
    EXPECT_FALSE(thrown.load());
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "from a worker");
  }
}

TEST(ThreadPoolTest, StopFlagEndsABatch) {
  ThreadPool pool(2);
  std::atomic<bool> stop{false};
  std::atomic<int> runs{0};
  pool.ForEach(
      100000,
      [&](std::size_t) {
        if (++runs == 30) stop.store(true);
      },
      &stop);
  EXPECT_GE(runs.load(), 30);
  EXPECT_LE(runs.load(), 30 + pool.size());
}

TEST(ThreadPoolTest, NestedBatchesRunOnTheCallingThread) {
  ThreadPool pool(3);
  std::vector<std::atomic<int>> runs(8 * 16);
  pool.ForEach(8, [&](std::size_t i) {
    const std::thread::id outer = std::this_thread::get_id();
    pool.ForEach(16, [&](std::size_t k) {
      EXPECT_EQ(std::this_thread::get_id(), outer);
      ++runs[16 * i + k];
    });
  });
  for (std::size_t k = 0; k < runs.size(); ++k) EXPECT_EQ(runs[k].load(), 1) << k;
}

TEST(ThreadPoolTest, BatchesFromSeveralThreadsTakeTurns) {
  ThreadPool pool(2);
  std::atomic<int> runs{0};
  auto submit = [&] {
    for (int b = 0; b < 20; ++b) pool.ForEach(25, [&](std::size_t) { ++runs; });
  };
  std::thread a(submit), b(submit);
  a.join();
  b.join();
  EXPECT_EQ(runs.load(), 2 * 20 * 25);
}

}  // namespace
}  // namespace tsm
