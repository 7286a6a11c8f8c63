// Whole tunings (all stages and the final verification), wall time:
// problems/yu2005_fig4_tune.json (1 and 2 threads; target: at most 10 s on
// 2), problems/planar_2r_tune.json (2 threads; target: at most 20 s) and
// problems/puma560_tune.json (6 joints, 30 parameters, KDL dynamics; 2
// threads; target: at most 120 s); and the sample-rate search of `tsm-tune
// rates` on the paper's task (default rates, continuous and bisection; the
// paper's gains; target: at most 15 s on 2 threads); and the Pareto front of
// problems/yu2005_fig4_pareto.json (NSGA-II 64 x 60, verification included;
// target: at most 60 s on 2 threads). Run:
//   build/tests/benchmarks/tsm_bench_tuning --benchmark_repetitions=3
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>

#include "thread_sweep.h"
#include "tsm/spec/tuning_spec.h"
#include "tsm/study/rate_sweep.h"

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

void BM_RatesFig4(benchmark::State& state) {
  const tsm::ProblemSpec spec =
      tsm::LoadProblemSpec(std::string(TSM_SOURCE_DIR "/problems/yu2005_fig4_tune.json"));
  const tsm::TuningSetup setup = tsm::MakeTuningSetup(spec, static_cast<int>(state.range(0)));
  const tsm::RateSweepBase base = tsm::MakeRateSweepBase(spec, setup.deployment);
  int rates = 0;
  for (auto _ : state) {
    const tsm::RateSweep s = tsm::SweepRates(setup.problem, *setup.options.start, base, {});
    if (!s.min_sample_rate_hz) state.SkipWithError(s.reason.c_str());
    rates = static_cast<int>(s.rates.size() + s.bisection.size()) + 1;
  }
  state.counters["rates"] = rates;
}

void BM_ParetoFig4(benchmark::State& state) {
  const tsm::ProblemSpec spec =
      tsm::LoadProblemSpec(std::string(TSM_SOURCE_DIR "/problems/yu2005_fig4_pareto.json"));
  const tsm::TuningSetup setup = tsm::MakeTuningSetup(spec, static_cast<int>(state.range(0)));
  int evaluations = 0, points = 0;
  for (auto _ : state) {
    const tsm::ParetoTuningResult r = tsm::TunePareto(setup.problem, setup.options, *setup.pareto);
    if (r.status != tsm::TuningStatus::kOk) state.SkipWithError(r.message.c_str());
    evaluations = r.evaluations;
    points = static_cast<int>(r.front.size());
  }
  state.counters["candidates"] = evaluations;
  state.counters["points"] = points;
}

BENCHMARK(BM_ParetoFig4)->Apply(tsm::bench::TwoThreads)->Unit(benchmark::kSecond);
BENCHMARK(BM_RatesFig4)->Apply(tsm::bench::TwoThreads)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TuneFig4)->Apply(tsm::bench::OneAndTwoThreads);
BENCHMARK(BM_TunePlanar2r)->Apply(tsm::bench::TwoThreads);
BENCHMARK(BM_TunePuma560)->Apply(tsm::bench::TwoThreads);

}  // namespace

BENCHMARK_MAIN();
