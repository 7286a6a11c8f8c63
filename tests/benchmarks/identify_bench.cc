// Identification of a 7-joint arm from 20,000 samples: the Panda's chain
// (tests/support/random_chain.h) with rotor inertia, viscous and Coulomb
// friction, torques from the recursive Newton–Euler algorithm plus noise along
// a Fourier-series motion; the whole estimate (regressor, compression, base
// parameters, weighted least squares, Ceres refinement, the standard
// deviations with the Newey–West lag `identify` takes at 1 kHz and the default
// 20 Hz filter) against the same without the refinement, in the same run. Run:
// build/tests/benchmarks/tsm_bench_identify --benchmark_repetitions=3
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "support/fourier_motion.h"
#include "support/random_chain.h"
#include "tsm/common/random.h"
#include "tsm/identify/identification.h"
#include "tsm/identify/zero_phase_filter.h"
#include "tsm/model/rigid_body_dynamics.h"

namespace {

constexpr long kSamples = 20'000;

tsm::MotionSamples PandaSamples() {
  tsm::Rng rng(5);
  const tsm::RigidBodyChain chain = tsm::test::PandaChain();
  tsm::MotionSamples s = tsm::test::FourierMotion(rng, chain.n, kSamples * 1e-3, 1000.0, 5, 0.4);
  tsm::RigidBodyWorkspace<double> ws;
  tsm::Vec tau;
  for (long k = 0; k < kSamples; ++k) {
    const tsm::Vec qd = s.qdot.row(k).transpose();
    tsm::Rnea(chain, tsm::Vec(s.q.row(k).transpose()), qd, tsm::Vec(s.qddot.row(k).transpose()), ws,
              tau);
    for (int j = 0; j < chain.n; ++j) {
      s.tau(k, j) = tau(j) + 1.0 * qd(j) + 0.5 * std::copysign(1.0, qd(j)) + 0.05 * rng.Normal();
    }
  }
  return s;
}

void RunIdentify(benchmark::State& state, bool refine) {
  const tsm::MotionSamples samples = PandaSamples();
  const tsm::RigidBodyChain prior = tsm::test::PandaChain();
  tsm::IdentificationOptions options;
  options.rotor_inertia = true;
  options.friction = tsm::FrictionColumns::kViscousCoulomb;
  options.refine = refine;
  options.correlation_lag = tsm::CorrelationLag(1000.0, 20.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(tsm::Identify(prior, tsm::Friction::None(prior.n), samples, options));
  }
}

void BM_IdentifyPanda20kSamples(benchmark::State& state) { RunIdentify(state, true); }
void BM_IdentifyPanda20kSamplesLinearOnly(benchmark::State& state) { RunIdentify(state, false); }

BENCHMARK(BM_IdentifyPanda20kSamples)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IdentifyPanda20kSamplesLinearOnly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
