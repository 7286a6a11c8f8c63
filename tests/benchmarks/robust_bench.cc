// A whole robustness study of the paper's Fig. 4 task: 10,000 samples, 6 s
// horizon, 1 kHz sampled (problems/yu2005_fig4_robust.json with its
// implementations reduced to [1000]), checkpoint, summary, figures and
// report included; 1 and 2 threads, wall time. Run:
//   build/tests/benchmarks/tsm_bench_robust --benchmark_repetitions=3
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <filesystem>

#include "thread_sweep.h"
#include "tsm/report/robust_report.h"
#include "tsm/spec/robustness_spec.h"
#include "tsm/study/robust_run.h"

namespace {

void BM_Robust10kFig4Sampled1kHz(benchmark::State& state) {
  nlohmann::json j = tsm::ReadJsonFile(TSM_SOURCE_DIR "/problems/yu2005_fig4_robust.json");
  j["robustness"]["samples"] = 10000;
  j["robustness"]["implementations"] = {1000};
  const tsm::ProblemSpec spec = tsm::ParseProblemSpec(j, "yu2005_fig4_robust.json");
  const tsm::RobustStudy study =
      tsm::MakeRobustStudy({{"spec", spec}}, tsm::MakeRobustnessSetup(spec));
  tsm::StudyRunOptions options;
  options.threads = static_cast<int>(state.range(0));
  std::string dir = (std::filesystem::temp_directory_path() / "tsm_bench_robust_XXXXXX").string();
  if (mkdtemp(dir.data()) == nullptr) state.SkipWithError("mkdtemp failed");
  for (auto _ : state) {
    std::filesystem::remove(tsm::CheckpointPath(dir));
    const tsm::StudyRunResult r = tsm::RunRobustStudy(study, dir, options);
    if (!r.complete) state.SkipWithError("study incomplete");
    benchmark::DoNotOptimize(tsm::WriteRobustReport(dir, r.content, options.shard));
  }
  state.counters["samples_per_s"] = benchmark::Counter(
      10000.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}

BENCHMARK(BM_Robust10kFig4Sampled1kHz)->Apply(tsm::bench::OneAndTwoThreads);

}  // namespace

BENCHMARK_MAIN();
