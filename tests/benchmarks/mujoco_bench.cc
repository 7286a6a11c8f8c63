// The MuJoCo plant engine's overhead: (a) one 6 s closed-loop run on
// robots/planar_2r.urdf sampled at 1 kHz with MuJoCo integrating the plant
// (TSM law on the KDL nominal model, metrics observed), (b) the same number
// of raw mj_step calls (6,000) on the same compiled model, (c) the run with
// the simulator's own RK4 for comparison. The ratio (a)/(b) is the cost of
// the controller, the observers and the simulator around MuJoCo. The same
// three for problems/puma560_track.json (6 joints, 1 kHz, 12,000 plant steps
// of 0.5 ms; target (a)/(b) <= 3). Run:
// build/tests/benchmarks/tsm_bench_mujoco --benchmark_repetitions=9
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "support/planar_urdf_loop.h"
#include "tsm/sim/metrics.h"
#include "tsm/sim/simulator.h"
#include "tsm/spec/engine_spec.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/study/spec_simulation.h"

namespace {

constexpr double kStep = 1e-3;  // 1 kHz, one substep per sample

tsm::SimulationOptions Sampled1kHz() {
  tsm::SimulationOptions o;
  o.horizon = 6.0;
  o.implementation = tsm::Implementation::kSampled;
  o.sample_rate_hz = 1000.0;
  o.dt = kStep;
  return o;
}

const tsm::test::PlanarUrdfLoop& Planar() {
  static const tsm::test::PlanarUrdfLoop planar(TSM_SOURCE_DIR "/robots/planar_2r.urdf");
  return planar;
}

void RunLoop(benchmark::State& state, const tsm::ClosedLoop& loop) {
  const tsm::SimulationOptions options = Sampled1kHz();
  for (auto _ : state) {
    tsm::MetricsAccumulator metrics(tsm::test::PlanarUrdfThresholds(), loop.torque_limit,
                                    options.horizon);
    const tsm::SimulationResult result = tsm::Simulate(loop, options, {&metrics});
    benchmark::DoNotOptimize(metrics.Finish(result.ok()));
  }
}

void BM_MujocoLoopSampled1kHz(benchmark::State& state) {
  RunLoop(state, Planar().WithMujoco(kStep));
}

void BM_OwnLoopSampled1kHz(benchmark::State& state) { RunLoop(state, Planar().loop); }

// `steps` mj_step calls from q0 under a constant torque: MuJoCo's own cost
// of a run's plant.
void RawMjSteps(benchmark::State& state, const tsm::MujocoEngine& engine, const tsm::Vec& q0,
                int steps) {
  const mjModel* m = &engine.model();
  const std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  for (auto _ : state) {
    mj_resetData(m, d.get());
    for (int i = 0; i < engine.dof(); ++i) {
      d->qpos[engine.qpos_address(i)] = q0(i);
      d->qfrc_applied[engine.dof_address(i)] = 10.0;
    }
    for (int k = 0; k < steps; ++k) mj_step(m, d.get());
    benchmark::DoNotOptimize(d->qpos[0]);
  }
}

void BM_RawMjStep6000(benchmark::State& state) {
  const tsm::MujocoEngine engine(*Planar().plant, [] {
    tsm::MujocoOptions o;
    o.timestep = kStep;
    return o;
  }());
  RawMjSteps(state, engine, Planar().loop.q0,
             static_cast<int>(Sampled1kHz().horizon / kStep + 0.5));
}

// problems/puma560_track.json on `engine` ("kdl": the own RK4, with the
// plant's and the nominal model's dynamics by orocos-kdl).
const tsm::ProblemSpec& Puma(const std::string& engine) {
  static const tsm::ProblemSpec own =
      tsm::LoadProblemSpec(TSM_SOURCE_DIR "/problems/puma560_track.json");
  static const tsm::ProblemSpec mujoco = [] {
    tsm::ProblemSpec s = own;
    tsm::SelectEngine(s, "mujoco");
    return s;
  }();
  static const tsm::ProblemSpec kdl = [] {
    nlohmann::json j = tsm::ReadJsonFile(TSM_SOURCE_DIR "/problems/puma560_track.json");
    for (const char* model : {"plant", "nominal"}) j[model]["dynamics"] = "kdl";
    return tsm::ParseProblemSpec(j, TSM_SOURCE_DIR "/problems/puma560_track.json");
  }();
  return engine == "mujoco" ? mujoco : engine == "kdl" ? kdl : own;
}

void RunPuma(benchmark::State& state, const std::string& engine) {
  const tsm::ProblemSpec& spec = Puma(engine);
  for (auto _ : state) {
    benchmark::DoNotOptimize(tsm::SimulateSpec(spec, spec.controller.law, /*record=*/false));
  }
}

// The run alone, as the raw mj_step calls are: the closed loop, its metrics
// and the thresholds (the analysis behind the reach band, d̄ of eq. 28 over
// 1,001 instants x 15 points) built once, outside the timing.
void BM_Puma560TrackOwnRunOnly(benchmark::State& state) {
  const tsm::ProblemSpec& spec = Puma("tsm");
  const tsm::ClosedLoop loop = tsm::MakeClosedLoop(spec, spec.controller.law);
  const tsm::MetricThresholds thresholds = tsm::SpecThresholds(spec);
  for (auto _ : state) {
    tsm::MetricsAccumulator metrics(thresholds, spec.torque_limit, spec.simulation.horizon);
    const tsm::SimulationResult result = tsm::Simulate(loop, spec.simulation, {&metrics});
    benchmark::DoNotOptimize(metrics.Finish(result.ok()));
  }
}

void BM_Puma560TrackMujoco(benchmark::State& state) { RunPuma(state, "mujoco"); }
void BM_Puma560TrackOwn(benchmark::State& state) { RunPuma(state, "tsm"); }
void BM_Puma560TrackOwnKdl(benchmark::State& state) { RunPuma(state, "kdl"); }

void BM_Puma560RawMjSteps(benchmark::State& state) {
  const tsm::ProblemSpec& spec = Puma("mujoco");
  const auto& engine = dynamic_cast<const tsm::MujocoEngine&>(*spec.plant_engine);
  RawMjSteps(state, engine, spec.q0,
             static_cast<int>(spec.simulation.horizon / spec.simulation.dt + 0.5));
}

// A robustness sample's engine: ForPlant of a plant with scaled links (a copy
// of the compiled model), against compiling the same plant anew.
void BM_PumaSampleEngineByCopy(benchmark::State& state) {
  const tsm::ProblemSpec& spec = Puma("mujoco");
  const auto scaled = spec.plant->WithScaledLinks(tsm::Vec::Constant(spec.dof, 1.05));
  for (auto _ : state) benchmark::DoNotOptimize(spec.plant_engine->ForPlant(*scaled));
}
void BM_PumaSampleEngineCompiled(benchmark::State& state) {
  const tsm::ProblemSpec& spec = Puma("mujoco");
  const auto scaled = spec.plant->WithScaledLinks(tsm::Vec::Constant(spec.dof, 1.05));
  for (auto _ : state) {
    const tsm::MujocoEngine engine(dynamic_cast<const tsm::UrdfManipulator&>(*scaled));
    benchmark::DoNotOptimize(&engine);
  }
}

BENCHMARK(BM_PumaSampleEngineByCopy)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PumaSampleEngineCompiled)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MujocoLoopSampled1kHz)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RawMjStep6000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OwnLoopSampled1kHz)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Puma560TrackMujoco)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Puma560RawMjSteps)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Puma560TrackOwn)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Puma560TrackOwnRunOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Puma560TrackOwnKdl)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
