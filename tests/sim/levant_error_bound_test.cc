// The error bounds of Levant's differentiator (design/levant_error_set.h)
// against the controller's own differentiator (ControllerHardware) on
// signals whose |q̈| is at the bound L: bang-bang accelerations switching
// inside the samples, integrated exactly, through a quantising encoder; and
// the bound's order in the sample period against Levant's (2003) accuracy
// O(L T) of the first derivative without noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tsm/design/arm_certificate.h"
#include "tsm/design/levant_error_set.h"
#include "tsm/sim/controller_hardware.h"
#include "tsm/sim/measurement_bounds.h"

namespace tsm {
namespace {

struct Case {
  double period, lipschitz, quantum, qdot0;
};

// q(t) with q̈ = ±L, piecewise constant, exactly integrated.
struct BangBang {
  double q = 0.0, qdot = 0.0, accel = 0.0;
  void Advance(double dt) {
    q += dt * qdot + 0.5 * dt * dt * accel;
    qdot += dt * accel;
  }
};

// The largest |v_k − q̇(t_k)| over the run, and in `worst` sample by sample
// the largest over the runs so far. `mode`: 0 switches every sample, 1 with
// probability 0.1, 2 with 0.01, 3 greedily against the estimate's error.
void RunOnce(const Case& c, int mode, int samples, std::mt19937& rng, std::vector<double>& worst) {
  ControllerHardwareOptions o;
  o.velocity_estimate = VelocityEstimate::kLevant;
  o.lipschitz = c.lipschitz;
  if (c.quantum > 0.0) o.quantization = Vec::Constant(1, c.quantum);
  ControllerHardware hw(o, c.period, 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  BangBang x;
  x.q = u(rng);  // a random phase against the encoder's counts
  x.qdot = c.qdot0;
  x.accel = u(rng) < 0.5 ? c.lipschitz : -c.lipschitz;
  const double p = mode == 0 ? 1.0 : mode == 1 ? 0.1 : 0.01;
  double error = 0.0;
  for (int k = 0; k < samples; ++k) {
    Vec q = Vec::Constant(1, x.q), qdot = Vec::Constant(1, x.qdot);
    hw.Measure(q, qdot);
    error = qdot(0) - x.qdot;
    worst[k] = std::max(worst[k], std::fabs(error));
    if (mode == 3) {  // q̈ against the error's sign: the error grows fastest
      x.accel = error > 0.0 ? c.lipschitz : -c.lipschitz;
      x.Advance(c.period);
    } else if (u(rng) < p) {
      const double at = u(rng) * c.period;
      x.Advance(at);
      x.accel = -x.accel;
      x.Advance(c.period - at);
    } else {
      x.Advance(c.period);
    }
  }
}

TEST(LevantErrorBoundTest, NoRunLeavesTheBoundAtAnySampleAndTheLateRunsComeClose) {
  const Case cases[] = {{1e-3, 50.0, 0.0, 0.0},
                        {1e-3, 50.0, 2.0 * M_PI / (1 << 20), 2.0},
                        {1e-3, 50.0, 2.0 * M_PI / (1 << 14), -1.0},
                        {5e-4, 100.0, 2.0 * M_PI / (1 << 16), 3.0}};
  std::mt19937 rng(20261225);
  for (const Case& c : cases) {
    const LevantDifferentiator d{c.period, c.lipschitz, 0.5 * c.quantum, 0.0};
    const LevantErrorSet steady = SteadyLevantError(d);
    const LevantErrorSet start = LevantErrorFrom(d, c.qdot0);
    ASSERT_TRUE(steady.ok) << steady.reason;
    ASSERT_TRUE(start.ok) << start.reason;
    const int samples = 3000;
    std::vector<double> worst(samples, 0.0);
    for (int run = 0; run < 40; ++run) RunOnce(c, run % 4, samples, rng, worst);
    double late = 0.0;  // the last third: settled
    for (int k = 0; k < samples; ++k) {
      ASSERT_LE(worst[k], start.estimate_error) << "sample " << k << ", T = " << c.period;
      if (k >= 2 * samples / 3) late = std::max(late, worst[k]);
    }
    EXPECT_LE(late, steady.estimate_error);
    // Tight to a small factor: the interval paving's excess over the runs.
    EXPECT_GT(late, 0.3 * steady.estimate_error) << "T = " << c.period;
  }
}

TEST(LevantErrorBoundTest, WithoutNoiseTheSteadyBoundIsOfOrderLT) {
  // Levant (2003): |z1 − f'| <= μ L T in the absence of noise.
  const double l = 50.0;
  const LevantErrorSet at_1ms = SteadyLevantError({1e-3, l, 0.0, 0.0});
  const LevantErrorSet at_half = SteadyLevantError({5e-4, l, 0.0, 0.0});
  ASSERT_TRUE(at_1ms.ok && at_half.ok);
  const double ratio = at_half.estimate_error / at_1ms.estimate_error;
  EXPECT_GT(ratio, 0.4);
  EXPECT_LT(ratio, 0.6);
  EXPECT_GT(at_1ms.estimate_error, kLevantLambda0 * l * 1e-3);  // the jump of one sample
  EXPECT_LT(at_1ms.estimate_error, 10.0 * l * 1e-3);
}

TEST(LevantErrorBoundTest, WhenTheNoiseDominatesTheBoundGrowsAsItsSquareRoot) {
  // Levant (2003): |z1 − f'| <= μ √(L ε) for a noise of magnitude ε ≫ L T².
  const double t = 1e-3, l = 50.0;
  const LevantErrorSet small = SteadyLevantError({t, l, 4e-4, 0.0});
  const LevantErrorSet large = SteadyLevantError({t, l, 1.6e-3, 0.0});
  ASSERT_TRUE(small.ok && large.ok);
  const double ratio = large.estimate_error / small.estimate_error;
  EXPECT_GT(ratio, 1.6);
  EXPECT_LT(ratio, 2.4);
}

TEST(LevantErrorBoundTest, ANoiseFarAboveTheSamplesMotionHasNoSetAndSaysWhy) {
  // A 10-bit encoder: the paving's cells cannot resolve the error's 10 %
  // margin (λ0 = 1.1 against |q̈| = L) over a set this wide.
  const LevantErrorSet set = SteadyLevantError({1e-3, 50.0, 6.4e-3, 0.0});
  EXPECT_FALSE(set.ok);
  EXPECT_NE(set.reason.find("levant"), std::string::npos) << set.reason;
}

// What the certificate takes of a spec with a Levant estimate: the error
// set's bound as the law's q̇ input error, and the check that |q̈| stays
// within L wherever the state goes (else the set would not hold).
TEST(LevantErrorBoundTest, TheCertificateTakesTheSetsBoundAndChecksL) {
  SimulationOptions o;
  o.implementation = Implementation::kSampled;
  o.sample_rate_hz = 1000.0;
  o.hardware.velocity_estimate = VelocityEstimate::kLevant;
  o.hardware.lipschitz = 50.0;
  o.hardware.quantization = Vec::Constant(2, 2.0 * M_PI / (1 << 20));
  const SampledErrorBounds b = ErrorBoundsOf(o, 2);
  ASSERT_TRUE(b.reason.empty()) << b.reason;
  const LevantErrorSet set = SteadyLevantError({1e-3, 50.0, M_PI / (1 << 20), 0.0});
  for (const SampledMeasurement& m : b.measurement) {
    ASSERT_TRUE(m.levant);
    EXPECT_EQ(m.edot_error, set.estimate_error);
    EXPECT_EQ(m.velocity_lag, 0.0);
  }
  EXPECT_EQ(LevantLimitReason(b.measurement, Vec::Constant(2, 50.0), "set"), "");
  const std::string r = LevantLimitReason(b.measurement, (Vec(2) << 10.0, 51.0).finished(), "set");
  EXPECT_NE(r.find("joint 2: |qddot| may reach 51"), std::string::npos) << r;
}

}  // namespace
}  // namespace tsm
