// One closed-loop simulation of the paper's Fig. 4 task (6 s horizon):
// continuous (RK4, dt = 1e-4) and sampled at 1 kHz (one RK4 sub-step per
// sample). Run: build/tests/benchmarks/tsm_bench_simulation --benchmark_repetitions=9
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "tsm/sim/metrics.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/study/spec_simulation.h"

namespace {

void RunFig4(benchmark::State& state, bool sampled) {
  tsm::ProblemSpec spec = tsm::LoadProblemSpec(TSM_SOURCE_DIR "/problems/yu2005_fig4.json");
  tsm::SimulationOptions options = spec.simulation;
  if (sampled) {
    options.implementation = tsm::Implementation::kSampled;
    options.sample_rate_hz = 1000.0;
    options.dt = 1e-3;
  }
  const tsm::ClosedLoop loop = tsm::MakeClosedLoop(spec, spec.controller.law);
  const tsm::MetricThresholds thresholds = tsm::SpecThresholds(spec);
  for (auto _ : state) {
    tsm::MetricsAccumulator metrics(thresholds, spec.torque_limit, options.horizon);
    const tsm::SimulationResult result = tsm::Simulate(loop, options, {&metrics});
    benchmark::DoNotOptimize(metrics.Finish(result.ok()));
  }
}

void BM_Fig4Continuous(benchmark::State& state) { RunFig4(state, false); }
void BM_Fig4Sampled1kHz(benchmark::State& state) { RunFig4(state, true); }

BENCHMARK(BM_Fig4Continuous)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fig4Sampled1kHz)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
