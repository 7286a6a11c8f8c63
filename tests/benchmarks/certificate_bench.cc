// The certified bound of the sampled law (study/spec_certificate.h) of the
// paper's 2-joint task, the 7-joint Panda track and the 6-joint PUMA 560
// track at 1 kHz, against
// one 6 s simulation of the same spec in the same run; and with the entry
// time of the runs from each spec's initial state. The Panda's torque
// limits are lifted: with them its certificate does not exist (README,
// "The certified bound"), and the benchmark measures the computation that
// succeeds. Run:
// build/tests/benchmarks/tsm_bench_certificate --benchmark_repetitions=3
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>

#include "tsm/spec/design_spec.h"
#include "tsm/study/spec_certificate.h"
#include "tsm/study/spec_simulation.h"

namespace {

tsm::ProblemSpec Load(const char* name, bool lift_limits) {
  std::filesystem::current_path(TSM_SOURCE_DIR);
  tsm::ProblemSpec spec = tsm::LoadProblemSpec(std::string("problems/") + name);
  if (lift_limits) spec.torque_limit = tsm::TorqueLimit::None(spec.dof);
  return spec;
}

// With `entry`, also the entry time of the runs from the spec's initial state.
void Certify(benchmark::State& state, const char* name, bool lift_limits, bool entry = false) {
  const tsm::ProblemSpec spec = Load(name, lift_limits);
  const tsm::Analysis analysis = tsm::Analyze(spec);
  for (auto _ : state) {
    const tsm::SpecCertificate c = tsm::CertifySampled(spec, analysis, spec.simulation, {}, entry);
    if (!c.certified()) state.SkipWithError(c.reason.c_str());
    if (c.entry && !c.entry->entered()) state.SkipWithError(c.entry->reason.c_str());
    benchmark::DoNotOptimize(c.joints.data());
  }
}

void Simulate(benchmark::State& state, const char* name, bool lift_limits) {
  const tsm::ProblemSpec spec = Load(name, lift_limits);
  for (auto _ : state) benchmark::DoNotOptimize(tsm::SimulateSpec(spec, "", false).joints.data());
}

BENCHMARK_CAPTURE(Certify, Fig4, "yu2005_fig4_1khz.json", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Simulate, Fig4, "yu2005_fig4_1khz.json", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Certify, Panda7, "panda_track.json", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Simulate, Panda7, "panda_track.json", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Certify, Puma560, "puma560_track.json", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Simulate, Puma560, "puma560_track.json", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Certify, Fig4Entry, "yu2005_fig4_1khz.json", false, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Certify, Puma560Entry, "puma560_track.json", false, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Certify, Panda7Entry, "panda_track.json", true, true)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
