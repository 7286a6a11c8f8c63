// What a box of the entry's tube remembers (design/tube_memory.h): the
// commands a delay holds back, applied in order and switching inside the
// sample for a fractional delay; and the q̇ estimate's error, whose interval
// is checked against the error of the estimate itself in exactly integrated
// runs of a double integrator with a quantised q, the disturbance switching
// inside the samples.
#include "tsm/design/tube_memory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace tsm {
namespace {

constexpr double kPeriod = 1e-3;  // [s]

TubeMemoryRule DelayRule(double age_samples, bool switches) {
  SampledMeasurement m;
  m.age = age_samples * kPeriod;
  m.command_switches = switches;
  return TubeMemoryRule::Of(m, kPeriod);
}

// The commands applied at samples 0, 1, ... when the law computes k + 1 at
// sample k, and no torque acts before the first command (−7 here).
std::vector<Enclosure> AppliedOverSamples(const TubeMemoryRule& rule, int samples) {
  const Enclosure unactuated(-7.0);
  BoxMemory memory = BoxMemory::Start(rule);
  std::vector<Enclosure> out;
  for (int k = 0; k < samples; ++k) {
    const Enclosure computed(k + 1.0);
    out.push_back(Applied(rule, memory, computed, unactuated, k));
    memory = NextMemory(rule, memory, computed, out.back(), Enclosure(0.0), 0.0, k);
  }
  return out;
}

void ExpectEqual(const Enclosure& a, double lo, double hi) {
  EXPECT_EQ(a.lower(), lo);
  EXPECT_EQ(a.upper(), hi);
}

TEST(TubeMemoryTest, ACommandTwoSamplesLateIsAppliedTwoSamplesAfterItWasComputed) {
  const std::vector<Enclosure> applied = AppliedOverSamples(DelayRule(2.0, false), 5);
  ExpectEqual(applied[0], -7.0, -7.0);
  ExpectEqual(applied[1], -7.0, -7.0);
  ExpectEqual(applied[2], 1.0, 1.0);  // computed at sample 0
  ExpectEqual(applied[3], 2.0, 2.0);
  ExpectEqual(applied[4], 3.0, 3.0);
}

TEST(TubeMemoryTest, AFractionalDelaySwitchesInsideTheSampleToTheNextCommand) {
  // half a sample: the command of sample k − 1 until t_k + T/2, then that of k
  const std::vector<Enclosure> applied = AppliedOverSamples(DelayRule(1.0, true), 3);
  ExpectEqual(applied[0], -7.0, 1.0);
  ExpectEqual(applied[1], 1.0, 2.0);
  ExpectEqual(applied[2], 2.0, 3.0);
}

TEST(TubeMemoryTest, WithoutADelayTheCommandIsAppliedAtOnce) {
  const std::vector<Enclosure> applied = AppliedOverSamples(DelayRule(0.0, false), 2);
  ExpectEqual(applied[0], 1.0, 1.0);
  ExpectEqual(applied[1], 2.0, 2.0);
}

// ë = u + w with u held over each sample and |w| <= w̄ switching sign at a
// random instant inside each sample, integrated exactly; q measured through
// an encoder of resolution `step`, q̇ estimated by v_k = v_(k−1) + α (d_k −
// v_(k−1)) from the measured q̇ at sample 0. The estimate's error v_k − q̇_k
// lies in the remembered interval at every sample; returns how close it
// comes to the interval's nearer end, over the interval's width (0: at it).
double ClosestToTheEnds(double alpha, std::uint64_t seed) {
  const double step = 2.0 * M_PI / (1 << 16), w_bar = 3.0;
  SampledMeasurement m;
  m.e_error = 0.5 * step;
  m.edot_error = 2.0 * m.e_error / kPeriod;
  m.velocity_lag = kPeriod * ((1.0 - alpha) / alpha + 0.5);
  m.velocity_memory = 1.0 - alpha;
  const TubeMemoryRule rule = TubeMemoryRule::Of(m, kPeriod);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double q = 0.3, qdot = -1.0;
  auto measure = [&] { return std::round(q / step) * step; };
  double q_measured = measure(), v = qdot;
  BoxMemory memory = BoxMemory::Start(rule);
  double closest = 1.0;
  for (int k = 0; k < 3000; ++k) {
    const Enclosure& in = memory.estimate_error;
    EXPECT_TRUE(in.lower() <= v - qdot && v - qdot <= in.upper()) << "sample " << k;
    closest = std::min(closest, std::min(v - qdot - in.lower(), in.upper() - v + qdot) / width(in));
    const double u = 40.0 * std::sin(k / 37.0) - 20.0 * std::copysign(1.0, std::sin(k / 5.0));
    const double split = unit(rng) * kPeriod, w0 = unit(rng) < 0.5 ? w_bar : -w_bar;
    for (auto [span, w] : {std::pair{split, w0}, std::pair{kPeriod - split, -w0}}) {
      q += qdot * span + 0.5 * (u + w) * span * span;
      qdot += (u + w) * span;
    }
    memory = NextMemory(rule, memory, Enclosure(u), Enclosure(u), Enclosure(0.0), w_bar, k);
    const double next = measure();
    v += alpha * ((next - q_measured) / kPeriod - v);
    q_measured = next;
  }
  return closest;
}

TEST(TubeMemoryTest, TheEstimatesErrorStaysInTheRememberedIntervalInExactRuns) {
  for (double alpha : {1.0, 1.0 - std::exp(-2.0 * M_PI * 200.0 * kPeriod)}) {
    SCOPED_TRACE("alpha " + std::to_string(alpha));
    const double closest = ClosestToTheEnds(alpha, 20261225);
    RecordProperty("closest_over_width_" + std::to_string(alpha), std::to_string(closest));
    // The interval follows the command, not a bound over it. Measured: the
    // run comes within 0.4 % of its width to an end for a backward
    // difference, 19 % for the filter (the encoder's errors are not adversarial).
    EXPECT_LT(closest, 0.25);
  }
}

}  // namespace
}  // namespace tsm
