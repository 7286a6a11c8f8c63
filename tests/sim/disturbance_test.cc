// Disturbance signals (src/tsm/sim/disturbance.h) and the plant acceleration
// with a disturbance at torque or acceleration level (closed_loop.h).
#include "tsm/sim/disturbance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "paper_example.h"
#include "tsm/common/error.h"
#include "tsm/sim/closed_loop.h"

namespace tsm {
namespace {

using test::V2;

TEST(SinusoidDisturbanceTest, ValuesAndBound) {
  const SinusoidDisturbance d(V2(3.0, -2.0), V2(1.0, 5.0), V2(0.0, 0.5));
  for (double t : {0.0, 0.3, 1.7, 4.0}) {
    const Vec v = d.Evaluate(t);
    EXPECT_DOUBLE_EQ(v(0), 3.0 * std::sin(t));
    EXPECT_DOUBLE_EQ(v(1), -2.0 * std::sin(5.0 * t + 0.5));
  }
  EXPECT_EQ(d.Bound(), V2(3.0, 2.0));  // |a|, also for a negative amplitude
  double peak0 = 0.0, peak1 = 0.0;
  for (int k = 0; k <= 100000; ++k) {
    const Vec v = d.Evaluate(1e-4 * k);
    peak0 = std::max(peak0, std::fabs(v(0)));
    peak1 = std::max(peak1, std::fabs(v(1)));
  }
  EXPECT_LE(peak0, 3.0);
  EXPECT_LE(peak1, 2.0);
  EXPECT_GT(peak0, 3.0 * (1.0 - 1e-6));  // the bound is attained (t = π/2)
  EXPECT_GT(peak1, 2.0 * (1.0 - 1e-6));
}

TEST(ConstantDisturbanceTest, ValueAndBound) {
  const ConstantDisturbance d(V2(-4.0, 1.5));
  EXPECT_EQ(d.Evaluate(0.0), V2(-4.0, 1.5));
  EXPECT_EQ(d.Evaluate(123.0), V2(-4.0, 1.5));
  EXPECT_EQ(d.Bound(), V2(4.0, 1.5));
}

TEST(StepDisturbanceTest, ZeroBeforeValueFromTheStepOn) {
  const StepDisturbance d(V2(2.0, -3.0), 1.25);
  EXPECT_EQ(d.Evaluate(0.0), V2(0.0, 0.0));
  EXPECT_EQ(d.Evaluate(std::nextafter(1.25, 0.0)), V2(0.0, 0.0));
  EXPECT_EQ(d.Evaluate(1.25), V2(2.0, -3.0));  // t >= t_step
  EXPECT_EQ(d.Evaluate(10.0), V2(2.0, -3.0));
  EXPECT_EQ(d.Bound(), V2(2.0, 3.0));
  EXPECT_THROW(StepDisturbance(V2(1.0, 1.0), -0.1), InvalidArgument);
}

// ---------------------------------------------------------- BandLimitedNoise

constexpr double kLow = 20.0, kHigh = 40.0;  // [Hz]
constexpr int kComponents = 8;

BandLimitedNoise Noise(std::uint64_t seed) {
  return BandLimitedNoise(V2(0.5, 2.0), kLow, kHigh, kComponents, seed);
}

TEST(BandLimitedNoiseTest, DeterministicForASeedDifferentForAnother) {
  const BandLimitedNoise a = Noise(7), b = Noise(7), c = Noise(8);
  int differ = 0;
  for (int k = 0; k < 1000; ++k) {
    const double t = 0.00137 * k;
    EXPECT_EQ(a.Evaluate(t), b.Evaluate(t));  // bit-identical
    if ((a.Evaluate(t) - c.Evaluate(t)).cwiseAbs().minCoeff() > 1e-6) ++differ;
  }
  EXPECT_GT(differ, 950);
}

TEST(BandLimitedNoiseTest, BoundedSmoothZeroMeanAndInBand) {
  const BandLimitedNoise noise = Noise(42);
  EXPECT_EQ(noise.Bound(), V2(0.5, 2.0));
  const double h = 1e-4, duration = 20.0;
  const int n = static_cast<int>(duration / h);
  const Vec amp = noise.Bound();
  Vec prev = noise.Evaluate(0.0), sum = Vec::Zero(2), sum2 = Vec::Zero(2), peak = Vec::Zero(2);
  Vec proj_low_s = Vec::Zero(2), proj_low_c = Vec::Zero(2);
  Vec proj_high_s = Vec::Zero(2), proj_high_c = Vec::Zero(2);
  int crossings[2] = {0, 0}, joints_differ = 0;
  double max_increment_ratio = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double t = k * h;
    const Vec v = noise.Evaluate(t);
    for (int i = 0; i < 2; ++i) {
      peak(i) = std::max(peak(i), std::fabs(v(i)));
      sum(i) += v(i) * h;
      sum2(i) += v(i) * v(i) * h;
      if ((v(i) > 0.0) != (prev(i) > 0.0)) ++crossings[i];
      // Bernstein: |x'| ≤ Σ (A/K) ω_k ≤ A 2π f_high, so |Δx| ≤ A 2π f_high h.
      max_increment_ratio = std::max(max_increment_ratio,
                                     std::fabs(v(i) - prev(i)) / (amp(i) * 2 * M_PI * kHigh * h));
      proj_low_s(i) += v(i) * std::sin(2 * M_PI * 5.0 * t) * h;
      proj_low_c(i) += v(i) * std::cos(2 * M_PI * 5.0 * t) * h;
      proj_high_s(i) += v(i) * std::sin(2 * M_PI * 100.0 * t) * h;
      proj_high_c(i) += v(i) * std::cos(2 * M_PI * 100.0 * t) * h;
    }
    if (std::fabs(v(0) / amp(0) - v(1) / amp(1)) > 1e-3) ++joints_differ;
    prev = v;
  }
  EXPECT_LE(max_increment_ratio, 1.0);
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    EXPECT_LE(peak(i), amp(i));         // declared bound
    EXPECT_GT(peak(i), 0.25 * amp(i));  // not degenerate (RMS is A/√(2K) = A/4)
    EXPECT_LT(std::fabs(sum(i) / duration), 0.01 * amp(i));  // no DC
    // Mean square of K unit-free sinusoids of amplitude A/K: K (A/K)²/2.
    const double ms = sum2(i) / duration, expected_ms = amp(i) * amp(i) / (2.0 * kComponents);
    EXPECT_NEAR(ms, expected_ms, 0.3 * expected_ms);
    // Sturm–Hurwitz: spectrum ≥ f_low gives ≥ 2 f_low zeros per second; a
    // trigonometric sum with frequencies ≤ f_high has ≤ 2 f_high per second.
    const double rate = crossings[i] / duration;
    EXPECT_GE(rate, 2.0 * kLow * 0.95);
    EXPECT_LE(rate, 2.0 * kHigh * 1.05);
    // Nothing at 5 Hz or 100 Hz: Fourier coefficients (2/T)∫x e^{-jωt} ≈ 0.
    EXPECT_LT(std::hypot(proj_low_s(i), proj_low_c(i)) * 2.0 / duration, 0.01 * amp(i));
    EXPECT_LT(std::hypot(proj_high_s(i), proj_high_c(i)) * 2.0 / duration, 0.01 * amp(i));
  }
  EXPECT_GT(joints_differ, n * 9 / 10);  // joints have their own frequencies
}

TEST(BandLimitedNoiseTest, RejectsInvalidBandAndComponents) {
  EXPECT_THROW(BandLimitedNoise(V2(1.0, 1.0), -1.0, 10.0, 4, 0), InvalidArgument);
  EXPECT_THROW(BandLimitedNoise(V2(1.0, 1.0), 10.0, 10.0, 4, 0), InvalidArgument);
  EXPECT_THROW(BandLimitedNoise(V2(1.0, 1.0), 10.0, 5.0, 4, 0), InvalidArgument);
  EXPECT_THROW(BandLimitedNoise(V2(1.0, 1.0), 1.0, 5.0, 0, 0), InvalidArgument);
}

// ------------------------------------------------------------- Disturbance

TEST(DisturbanceTest, SumOfSignalsAndOfBounds) {
  Disturbance none;
  EXPECT_EQ(none.Evaluate(1.0, 2), V2(0.0, 0.0));
  EXPECT_EQ(none.SignalBound(2), V2(0.0, 0.0));
  Disturbance d;
  d.signals.push_back(std::make_shared<ConstantDisturbance>(V2(1.0, -2.0)));
  d.signals.push_back(std::make_shared<SinusoidDisturbance>(V2(3.0, 3.0), V2(1.0, 1.0), V2(0, 0)));
  const double t = 0.4;
  EXPECT_NEAR(d.Evaluate(t, 2)(0), 1.0 + 3.0 * std::sin(t), 1e-15);
  EXPECT_NEAR(d.Evaluate(t, 2)(1), -2.0 + 3.0 * std::sin(t), 1e-15);
  EXPECT_EQ(d.SignalBound(2), V2(4.0, 5.0));
  EXPECT_EQ(ToString(DisturbanceLevel::kTorque), "torque");
  EXPECT_EQ(ToString(DisturbanceLevel::kAcceleration), "acceleration");
}

// Hong et al. plant (docs/paper.md): M = diag(m1 + m2, m2), C = 0, G = g [0, m2 q2].
// Torque level: q̈ = M⁻¹(τ + τ_d − G); acceleration level: q̈ = M⁻¹(τ − G) + d.
TEST(DisturbanceTest, SameAsComparesKindsAndValuesBitForBit) {
  const SinusoidDisturbance a(V2(3.0, 3.0), V2(1.0, 1.0), V2(0.0, 0.0));
  const SinusoidDisturbance b(V2(3.0, 3.0), V2(1.0, 1.0), V2(0.0, 0.0));
  const SinusoidDisturbance other_phase(V2(3.0, 3.0), V2(1.0, 1.0), V2(0.0, -0.0));
  const ConstantDisturbance c(V2(3.0, 3.0)), c2(V2(3.0, 3.0)), minus(V2(-3.0, -3.0));
  const StepDisturbance step(V2(3.0, 3.0), 1.0), step2(V2(3.0, 3.0), 1.0), later(V2(3.0, 3.0), 2.0);
  const BandLimitedNoise noise(V2(1.0, 1.0), 1.0, 5.0, 4, 7), noise2(V2(1.0, 1.0), 1.0, 5.0, 4, 7);
  EXPECT_TRUE(a.SameAs(b));
  EXPECT_FALSE(a.SameAs(other_phase));  // 0 and -0 differ bit for bit
  EXPECT_FALSE(a.SameAs(c));
  EXPECT_TRUE(c.SameAs(c2));
  EXPECT_FALSE(c.SameAs(minus));
  EXPECT_FALSE(c.SameAs(step));
  EXPECT_TRUE(step.SameAs(step2));
  EXPECT_FALSE(step.SameAs(later));
  EXPECT_TRUE(noise.SameAs(noise));
  EXPECT_FALSE(noise.SameAs(noise2));  // only the same object, by default

  Disturbance d1, d2;
  d1.signals = {std::make_shared<ConstantDisturbance>(V2(1.0, 2.0))};
  d2.signals = {std::make_shared<ConstantDisturbance>(V2(1.0, 2.0))};
  EXPECT_TRUE(d1.SameAs(d2));
  d2.level = DisturbanceLevel::kTorque;
  EXPECT_FALSE(d1.SameAs(d2));
  d2.level = d1.level;
  d2.signals.push_back(d2.signals.front());
  EXPECT_FALSE(d1.SameAs(d2));
}

TEST(ClosedLoopTest, PlantAccelerationAtBothDisturbanceLevels) {
  ClosedLoop loop = test::Fig4Loop();
  loop.disturbance.signals = {std::make_shared<ConstantDisturbance>(V2(1.0, 2.0))};
  const Vec q = V2(0.3, -0.7), qdot = V2(5.0, -1.0), tau = V2(10.0, 20.0);
  const double m1 = 18.8, m2 = 13.2, g = 9.8;
  loop.disturbance.level = DisturbanceLevel::kAcceleration;
  Vec a = loop.PlantAcceleration(0.0, q, qdot, tau);
  EXPECT_NEAR(a(0), 10.0 / (m1 + m2) + 1.0, 1e-12);
  EXPECT_NEAR(a(1), (20.0 - g * m2 * -0.7) / m2 + 2.0, 1e-12);
  loop.disturbance.level = DisturbanceLevel::kTorque;
  a = loop.PlantAcceleration(0.0, q, qdot, tau);
  EXPECT_NEAR(a(0), (10.0 + 1.0) / (m1 + m2), 1e-12);
  EXPECT_NEAR(a(1), (20.0 + 2.0 - g * m2 * -0.7) / m2, 1e-12);
}

TEST(ClosedLoopTest, ValidateNamesTheMismatch) {
  ClosedLoop loop = test::Fig4Loop();
  EXPECT_NO_THROW(loop.Validate());
  ClosedLoop bad = loop;
  bad.q0 = Vec::Zero(3);
  EXPECT_THROW(bad.Validate(), InvalidArgument);
  bad = loop;
  bad.torque_limit = TorqueLimit::None(0);  // the default: must be set per joint
  EXPECT_THROW(bad.Validate(), InvalidArgument);
  bad = loop;
  bad.disturbance.signals.push_back(std::make_shared<ConstantDisturbance>(Vec::Zero(1)));
  EXPECT_THROW(bad.Validate(), InvalidArgument);
  bad = loop;
  bad.reference.reset();
  EXPECT_THROW(bad.Validate(), InvalidArgument);
}

}  // namespace
}  // namespace tsm
