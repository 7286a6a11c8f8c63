// Whole robustness studies, checkpoint, summary, figures and report
// included, wall time, 10,000 samples each:
//   - the paper's Fig. 4 task, 6 s horizon, 1 kHz sampled
//     (problems/yu2005_fig4_robust.json with its implementations reduced to
//     [1000]), 1 and 2 threads;
//   - the PUMA 560 task (problems/puma560_track.json: 6 joints, KDL
//     dynamics, 6 s, 1 kHz sampled), 2 threads (target: at most 10 min).
// Run:
//   build/tests/benchmarks/tsm_bench_robust --benchmark_repetitions=3
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

#include "support/temp_dir.h"
#include "thread_sweep.h"
#include "tsm/report/robust_report.h"
#include "tsm/spec/robustness_spec.h"
#include "tsm/study/robust_run.h"

namespace {

// The study of `spec` with 10,000 samples of its own gains, in a fresh folder.
void RunTenThousand(benchmark::State& state, const tsm::ProblemSpec& spec) {
  const tsm::RobustStudy study =
      tsm::MakeRobustStudy({{"spec", spec}}, tsm::MakeRobustnessSetup(spec));
  tsm::StudyRunOptions options;
  options.threads = static_cast<int>(state.range(0));
  const tsm::test::TempDir temp;  // removed when the benchmark ends
  const std::string dir = temp.path().string();
  for (auto _ : state) {
    std::filesystem::remove(tsm::CheckpointPath(dir));
    const tsm::StudyRunResult r = tsm::RunRobustStudy(study, dir, options);
    if (!r.complete) state.SkipWithError("study incomplete");
    benchmark::DoNotOptimize(tsm::WriteRobustReport(dir, r.content, options.shard));
  }
  state.counters["samples_per_s"] = benchmark::Counter(
      10000.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

tsm::ProblemSpec TenThousandSamples(const char* file, const nlohmann::json& implementations) {
  nlohmann::json j = tsm::ReadJsonFile(std::string(TSM_SOURCE_DIR "/problems/") + file);
  j["robustness"]["samples"] = 10000;
  j["robustness"]["implementations"] = implementations;
  return tsm::ParseProblemSpec(j, std::string(TSM_SOURCE_DIR "/problems/") + file);
}

void BM_Robust10kFig4Sampled1kHz(benchmark::State& state) {
  RunTenThousand(state, TenThousandSamples("yu2005_fig4_robust.json", {1000}));
}

void BM_Robust10kPuma560(benchmark::State& state) {
  RunTenThousand(state, TenThousandSamples("puma560_track.json", {1000}));
}

BENCHMARK(BM_Robust10kFig4Sampled1kHz)->Apply(tsm::bench::OneAndTwoThreads);
BENCHMARK(BM_Robust10kPuma560)->Apply(tsm::bench::TwoThreads);

}  // namespace

BENCHMARK_MAIN();
