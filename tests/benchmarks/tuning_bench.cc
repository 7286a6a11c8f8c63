// Whole tunings (all stages and the final verification), wall time:
// problems/yu2005_fig4_tune.json (1 and 2 threads; target: at most 10 s on
// 2), problems/planar_2r_tune.json (2 threads; target: at most 20 s) and
// problems/puma560_tune.json (6 joints, 30 parameters, KDL dynamics; 2
// threads; target: at most 120 s). Run:
//   build/tests/benchmarks/tsm_bench_tuning --benchmark_repetitions=3
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>

#include "thread_sweep.h"
#include "tsm/spec/tuning_spec.h"

namespace {

void Tune(benchmark::State& state, const char* file) {
  const tsm::ProblemSpec spec =
      tsm::LoadProblemSpec(std::string(TSM_SOURCE_DIR "/problems/") + file);
  const tsm::TuningSetup setup = tsm::MakeTuningSetup(spec, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const tsm::TuningResult r = tsm::Tune(setup.problem, setup.options);
    if (r.status != tsm::TuningStatus::kOk) state.SkipWithError(r.message.c_str());
    benchmark::DoNotOptimize(r.gains);
  }
}

void BM_TuneFig4(benchmark::State& state) { Tune(state, "yu2005_fig4_tune.json"); }
void BM_TunePlanar2r(benchmark::State& state) { Tune(state, "planar_2r_tune.json"); }
void BM_TunePuma560(benchmark::State& state) { Tune(state, "puma560_tune.json"); }

BENCHMARK(BM_TuneFig4)->Apply(tsm::bench::OneAndTwoThreads);
BENCHMARK(BM_TunePlanar2r)->Apply(tsm::bench::TwoThreads);
BENCHMARK(BM_TunePuma560)->Apply(tsm::bench::TwoThreads);

}  // namespace

BENCHMARK_MAIN();
