// A whole tuning of problems/yu2005_fig4_tune.json (all stages and the final
// verification), wall time. Run:
//   build/tests/benchmarks/tsm_bench_tuning --benchmark_repetitions=3
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "thread_sweep.h"
#include "tsm/spec/tuning_spec.h"

namespace {

void BM_TuneFig4(benchmark::State& state) {
  const tsm::ProblemSpec spec =
      tsm::LoadProblemSpec(TSM_SOURCE_DIR "/problems/yu2005_fig4_tune.json");
  const tsm::TuningSetup setup = tsm::MakeTuningSetup(spec, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const tsm::TuningResult r = tsm::Tune(setup.problem, setup.options);
    if (r.status != tsm::TuningStatus::kOk) state.SkipWithError(r.message.c_str());
    benchmark::DoNotOptimize(r.gains);
  }
}

BENCHMARK(BM_TuneFig4)->Apply(tsm::bench::OneAndTwoThreads);

}  // namespace

BENCHMARK_MAIN();
