// Falsifying problems/puma560_track.json (study/falsifier.h): the search of
// 1,000 evaluations (target: at most 5 minutes on this 2-core machine),
// against the same number of random samples of the spec's robustness
// section scored alike, in the same run (the cost of the simulations alone).
// Both on 2 threads. Run:
// build/tests/benchmarks/tsm_bench_falsify --benchmark_repetitions=3
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>

#include "tsm/study/falsifier.h"

namespace {

constexpr int kBudget = 1000;

tsm::ProblemSpec Load() {
  std::filesystem::current_path(TSM_SOURCE_DIR);
  return tsm::LoadProblemSpec("problems/puma560_track.json");
}

void BM_FalsifyPuma560Track(benchmark::State& state) {
  const tsm::ProblemSpec spec = Load();
  const tsm::RobustnessSetup setup = tsm::MakeRobustnessSetup(spec);
  tsm::ThreadPool pool(2);
  tsm::FalsifyOptions o;
  o.budget = kBudget;
  o.compare_random = false;
  o.pool = &pool;
  for (auto _ : state) benchmark::DoNotOptimize(tsm::Falsify(spec, setup, o).worst.margin.value);
}

void BM_RandomPuma560Track(benchmark::State& state) {
  const tsm::ProblemSpec spec = Load();
  const tsm::RobustnessSetup setup = tsm::MakeRobustnessSetup(spec);
  tsm::ThreadPool pool(2);
  std::vector<double> margins(kBudget);
  for (auto _ : state) {
    pool.ForEach(kBudget, [&](std::size_t k) {
      margins[k] = tsm::MarginUnder(spec,
                                    tsm::DrawSample(setup.sampling, spec.disturbance.bound,
                                                    spec.simulation.horizon, 1, k),
                                    false)
                       .value;
    });
    benchmark::DoNotOptimize(margins.data());
  }
}

}  // namespace

BENCHMARK(BM_FalsifyPuma560Track)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_RandomPuma560Track)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_MAIN();
