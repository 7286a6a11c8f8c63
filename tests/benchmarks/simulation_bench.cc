// One closed-loop simulation of the paper's Fig. 4 task (6 s horizon):
// continuous (RK4, dt = 1e-4) and sampled at 1 kHz (one RK4 sub-step per
// sample). Run: build/tests/benchmarks/tsm_bench_simulation --benchmark_repetitions=9
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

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

// A 600 s run of the paper's plant at 1 kHz: the simulator (sampled, one RK4
// step of 1 ms per sample, no observer) against the same equations written
// out by hand, as the floor of the per-sample work: the Hong 2002 plant
// (M = diag(m1 + m2, m2), G = (0, g m2 q2), eq. 10), the law of eqs. (13),
// (24), (45) with the plant as the nominal model, held over the sample (a
// zero-order hold), the acceleration-level disturbance d(t) = 3 sin(t)
// evaluated at each RK4 stage, q_d of problems/yu2005_fig4.json.
constexpr double kLongHorizon = 600.0;

void BM_PaperPlant600sSimulator(benchmark::State& state) {
  tsm::ProblemSpec spec = tsm::LoadProblemSpec(TSM_SOURCE_DIR "/problems/yu2005_fig4.json");
  tsm::SimulationOptions options = spec.simulation;
  options.implementation = tsm::Implementation::kSampled;
  options.sample_rate_hz = 1000.0;
  options.dt = 1e-3;
  options.horizon = kLongHorizon;
  options.max_steps = 10'000'000;
  const tsm::ClosedLoop loop = tsm::MakeClosedLoop(spec, spec.controller.law);
  for (auto _ : state) benchmark::DoNotOptimize(tsm::Simulate(loop, options, {}));
}

double Sig(double x, double p) { return std::copysign(std::pow(std::fabs(x), p), x); }

void BM_PaperPlant600sHandWritten(benchmark::State& state) {
  const double m1 = 18.8, m2 = 13.2, g = 9.8, k1 = 16, k2 = 16, rho = 0.2, beta = 0.5, gamma = 1.48,
               h = 1e-3;
  const double a[2] = {0.6, 1.0}, w[2] = {1.5, 2.0}, m[2] = {m1 + m2, m2};
  for (auto _ : state) {
    double q[2] = {3.0, 3.0}, qd[2] = {0.0, 0.0};
    const long samples = static_cast<long>(kLongHorizon / h + 0.5);
    for (long k = 0; k < samples; ++k) {
      const double t = k * h;
      double tau[2];
      for (int i = 0; i < 2; ++i) {  // eqs. (13), (45), (24)
        const double sn = std::sin(w[i] * t), cs = std::cos(w[i] * t);
        const double e = q[i] - a[i] * sn, ed = qd[i] - a[i] * w[i] * cs;
        const double s = e + beta * Sig(ed, gamma);
        const double v = -a[i] * w[i] * w[i] * sn - (k1 * s + k2 * Sig(s, rho)) -
                         Sig(ed, 2.0 - gamma) / (beta * gamma);
        tau[i] = m[i] * v + (i == 1 ? g * m2 * q[1] : 0.0);
      }
      // RK4 under the held τ; the disturbance at each stage's time.
      auto f = [&](double tt, const double* x, double* dx) {
        const double d = 3.0 * std::sin(tt);
        dx[0] = x[2];
        dx[1] = x[3];
        dx[2] = tau[0] / m[0] + d;
        dx[3] = (tau[1] - g * m2 * x[1]) / m[1] + d;
      };
      const double x0[4] = {q[0], q[1], qd[0], qd[1]};
      double k1v[4], k2v[4], k3v[4], k4v[4], x[4];
      f(t, x0, k1v);
      for (int j = 0; j < 4; ++j) x[j] = x0[j] + 0.5 * h * k1v[j];
      f(t + 0.5 * h, x, k2v);
      for (int j = 0; j < 4; ++j) x[j] = x0[j] + 0.5 * h * k2v[j];
      f(t + 0.5 * h, x, k3v);
      for (int j = 0; j < 4; ++j) x[j] = x0[j] + h * k3v[j];
      f(t + h, x, k4v);
      for (int j = 0; j < 4; ++j) {
        x[j] = x0[j] + h / 6.0 * (k1v[j] + 2.0 * k2v[j] + 2.0 * k3v[j] + k4v[j]);
      }
      q[0] = x[0];
      q[1] = x[1];
      qd[0] = x[2];
      qd[1] = x[3];
    }
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(qd);
  }
}

BENCHMARK(BM_PaperPlant600sSimulator)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperPlant600sHandWritten)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fig4Continuous)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fig4Sampled1kHz)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
