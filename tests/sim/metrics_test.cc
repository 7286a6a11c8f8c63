// Metrics on hand-made observation sequences with closed-form answers.
// Definitions under test: src/tsm/sim/metrics.h (settle time = the first
// t_k after which the signal stays in the band up to the end; left-rectangle
// weights for the ZOH; chattering = windowed total variation / window length).
#include "tsm/sim/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace tsm {
namespace {

Vec V1(double a) {
  Vec v(1);
  v << a;
  return v;
}

// ---------------------------------------------------------------- BandHold

TEST(BandHoldTest, SettleTimeIsStartOfFinalStayNotFirstEntry) {
  BandHold hold(1.0);
  const double t[] = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
  const double x[] = {2.0, 0.5, 3.0, -0.5, 0.9, -1.0};  // enters at 1, leaves at 2, back at 3
  for (int k = 0; k < 6; ++k) hold.Observe(t[k], x[k]);
  ASSERT_TRUE(hold.settle_time().has_value());
  EXPECT_DOUBLE_EQ(*hold.settle_time(), 3.0);  // not 1.0 (first entry)
}

TEST(BandHoldTest, EmptyWhenNotHeldAtTheEnd) {
  BandHold hold(1.0);
  hold.Observe(0.0, 0.1);
  hold.Observe(1.0, 0.2);
  hold.Observe(2.0, 1.5);  // leaves at the last observation
  EXPECT_FALSE(hold.settle_time().has_value());
}

TEST(BandHoldTest, NeverInBandIsEmptyAndAlwaysInBandIsFirstInstant) {
  BandHold never(0.1), always(10.0);
  for (int k = 0; k < 5; ++k) {
    never.Observe(0.5 + k, 1.0);
    always.Observe(0.5 + k, -1.0);
  }
  EXPECT_FALSE(never.settle_time().has_value());
  ASSERT_TRUE(always.settle_time().has_value());
  EXPECT_DOUBLE_EQ(*always.settle_time(), 0.5);
}

TEST(BandHoldTest, BandIsClosedAndSymmetric) {
  BandHold hold(1.0);
  hold.Observe(0.0, 5.0);
  hold.Observe(1.0, -1.0);  // |x| = band counts as inside
  hold.Observe(2.0, 1.0);
  ASSERT_TRUE(hold.settle_time().has_value());
  EXPECT_DOUBLE_EQ(*hold.settle_time(), 1.0);
}

TEST(BandHoldTest, NaNNeverCountsAsInsideTheBand) {
  BandHold hold(1.0);
  hold.Observe(0.0, 0.0);
  hold.Observe(1.0, std::numeric_limits<double>::quiet_NaN());
  hold.Observe(2.0, 0.0);
  ASSERT_TRUE(hold.settle_time().has_value());
  EXPECT_DOUBLE_EQ(*hold.settle_time(), 2.0);
  hold.Observe(3.0, std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(hold.settle_time().has_value());
}

// ------------------------------------------------------ MetricsAccumulator

MetricThresholds OneJoint(double band = 0.1, double window = 1.0, double cutoff_hz = 50.0) {
  MetricThresholds th;
  th.q_band = V1(band);
  th.qdot_band = V1(band);
  th.s_band = V1(band);
  th.final_window = window;
  th.hf_cutoff_hz = cutoff_hz;
  return th;
}

StepRecord Record(double t, double e, double tau_cmd, double tau) {
  StepRecord r;
  r.t = t;
  r.q = V1(e);
  r.qdot = V1(e);
  r.e = V1(e);
  r.edot = V1(e);
  r.s = V1(e);
  r.tau_cmd = V1(tau_cmd);
  r.tau = V1(tau);
  r.disturbance = V1(0.0);
  return r;
}

// Observes tau_k at t_k = k h, k = 0..N, with zero error.
template <class Tau>
JointMetrics RunTorque(const MetricThresholds& th, double h, int n, Tau tau,
                       const TorqueLimit& limit = TorqueLimit::None(1)) {
  MetricsAccumulator acc(th, limit, n * h);
  for (int k = 0; k <= n; ++k) {
    const double cmd = tau(k);
    const double applied = limit.Apply(V1(cmd))(0);
    acc.Observe(Record(k * h, 0.0, cmd, applied));
  }
  return acc.Finish(true).at(0);
}

// Square wave: τ_k = +A (k even), −A (k odd), h = 1e-4 s, T = 6 s, w = 1.5 s.
// Closed forms: N jumps of 2A → total variation 2AN; the window holds w/h
// jumps → chattering index 2A/h; ∫τ² = A²T → rms A; peak A.
TEST(MetricsAccumulatorTest, SquareWaveTorqueClosedForms) {
  const double a = 7.0, h = 1e-4, w = 1.5;
  const int n = 60000;
  const JointMetrics m =
      RunTorque(OneJoint(0.1, w), h, n, [&](int k) { return k % 2 == 0 ? a : -a; });
  EXPECT_NEAR(m.torque_total_variation, 2.0 * a * n, 1e-6 * 2.0 * a * n);
  EXPECT_NEAR(m.chattering_index, 2.0 * a / h, 1e-6 * 2.0 * a / h);
  EXPECT_NEAR(m.rms_torque, a, 1e-9 * a);
  EXPECT_DOUBLE_EQ(m.peak_torque, a);
  EXPECT_DOUBLE_EQ(m.saturation_fraction, 0.0);
  // First-order discrete high-pass y_k = c (y_(k-1) + τ_k − τ_(k-1)),
  // c = RC/(RC + h), RC = 1/(2π f_c): in steady state |y| = 2cA/(1 + c)
  // (→ A for a 5 kHz square wave through a 50 Hz high-pass).
  const double rc = 1.0 / (2.0 * M_PI * 50.0), c = rc / (rc + h);
  EXPECT_NEAR(m.tau_hf_rms, 2.0 * c * a / (1.0 + c), 1e-9 * a);
  EXPECT_NEAR(m.tau_hf_rms, a, 0.02 * a);
}

// A square wave of period 2 s toggling at t = 1, 2, ..., 6 (the last toggle
// is the final sample): 6 jumps of 2A; the final window [4.5, 6] holds the
// jumps at t = 5 and t = 6: chattering = 2·2A/1.5.
TEST(MetricsAccumulatorTest, SlowSquareWaveCountsOnlyJumpsInsideTheWindow) {
  const double a = 3.0, h = 1e-3;
  const int n = 6000;
  const JointMetrics m = RunTorque(OneJoint(0.1, 1.5), h, n, [&](int k) {
    return (k / 1000) % 2 == 0 ? a : -a;  // toggles at k = 1000, 2000, ..., 6000
  });
  EXPECT_NEAR(m.torque_total_variation, 6 * 2.0 * a, 1e-9);
  EXPECT_NEAR(m.chattering_index, 2 * 2.0 * a / 1.5, 1e-6);
  EXPECT_NEAR(m.rms_torque, a, 1e-9);
}

// A 1 Hz sine through the 50 Hz high-pass: |H(j2πf)| = (f/f_c)/sqrt(1 + (f/f_c)²),
// so the high-passed RMS is A |H| / √2 = 0.01414 A; τ's own RMS is A/√2.
TEST(MetricsAccumulatorTest, SlowSineIsMostlyRemovedByTheHighPass) {
  const double a = 100.0, h = 1e-4, f = 1.0, fc = 50.0;
  const int n = 60000;
  const JointMetrics m = RunTorque(OneJoint(0.1, 1.5, fc), h, n,
                                   [&](int k) { return a * std::sin(2.0 * M_PI * f * k * h); });
  const double gain = (f / fc) / std::sqrt(1.0 + (f / fc) * (f / fc));
  EXPECT_NEAR(m.tau_hf_rms, a * gain / std::sqrt(2.0), 0.01 * a * gain / std::sqrt(2.0));
  EXPECT_NEAR(m.rms_torque, a / std::sqrt(2.0), 1e-3 * a);
  // TV of a sin over 6 whole periods = 6 · 4A; the window holds 1.5 periods = 6A.
  EXPECT_NEAR(m.torque_total_variation, 24.0 * a, 1e-3 * a);
  EXPECT_NEAR(m.chattering_index, 6.0 * a / 1.5, 1e-3 * a);
}

TEST(MetricsAccumulatorTest, ConstantTorqueHasNoVariationAndNoHighFrequency) {
  const JointMetrics m = RunTorque(OneJoint(), 1e-3, 6000, [](int) { return -42.0; });
  EXPECT_DOUBLE_EQ(m.torque_total_variation, 0.0);
  EXPECT_DOUBLE_EQ(m.chattering_index, 0.0);
  EXPECT_DOUBLE_EQ(m.tau_hf_rms, 0.0);
  EXPECT_NEAR(m.rms_torque, 42.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.peak_torque, 42.0);
}

// |τ_cmd| = 20 > limit 10 on [0, 2), 5 on [2, 6]: saturated 2 s of 6 (left
// rectangles: the interval after t_k carries τ_cmd(t_k)); the applied τ is
// clipped, so peak = 10 and ∫τ² = 10²·2 + 5²·4.
TEST(MetricsAccumulatorTest, SaturationFractionAndClippedTorque) {
  const TorqueLimit limit(V1(10.0));
  const JointMetrics m = RunTorque(
      OneJoint(), 1e-3, 6000, [](int k) { return k < 2000 ? -20.0 : 5.0; }, limit);
  EXPECT_NEAR(m.saturation_fraction, 2.0 / 6.0, 1e-9);
  EXPECT_DOUBLE_EQ(m.peak_torque, 10.0);
  EXPECT_NEAR(m.rms_torque, std::sqrt((100.0 * 2.0 + 25.0 * 4.0) / 6.0), 1e-9);
  EXPECT_NEAR(m.torque_total_variation, 15.0, 1e-12);  // one jump −10 → 5
}

// Error sequence: 0.5 until t = 1, a spike of 2 at t = 3 (before the final
// window [4, 6]), 0.05 with a bump of −0.08 at t = 5, band 0.1.
TEST(MetricsAccumulatorTest, SettleTimesFinalWindowAndMaxima) {
  const double h = 0.5;
  MetricsAccumulator acc(OneJoint(0.1, 2.0), TorqueLimit::None(1), 6.0);
  EXPECT_DOUBLE_EQ(acc.final_window_start(), 4.0);
  for (int k = 0; k <= 12; ++k) {
    const double t = k * h;
    double e = t < 1.0 ? 0.5 : 0.05;
    if (t == 3.0) e = 2.0;
    if (t == 5.0) e = -0.08;
    acc.Observe(Record(t, e, 0.0, 0.0));
  }
  const JointMetrics m = acc.Finish(true).at(0);
  ASSERT_TRUE(m.settle_time_q && m.settle_time_qdot && m.reach_time_s);
  EXPECT_DOUBLE_EQ(*m.settle_time_q, 3.5);  // back in the band after the spike at 3.0
  EXPECT_DOUBLE_EQ(*m.settle_time_qdot, 3.5);
  EXPECT_DOUBLE_EQ(*m.reach_time_s, 3.5);
  EXPECT_DOUBLE_EQ(m.final_abs_q_error, 0.08);
  EXPECT_DOUBLE_EQ(m.final_abs_qdot_error, 0.08);
  EXPECT_DOUBLE_EQ(m.final_abs_s, 0.08);
  EXPECT_DOUBLE_EQ(m.max_abs_q_error, 2.0);
  EXPECT_DOUBLE_EQ(m.max_abs_qdot_error, 2.0);
}

TEST(MetricsAccumulatorTest, RunThatEndedEarlyHasNoSettleTimes) {
  MetricsAccumulator acc(OneJoint(0.1, 1.5), TorqueLimit::None(1), 6.0);
  for (int k = 0; k <= 20; ++k) acc.Observe(Record(0.1 * k, k < 5 ? 1.0 : 0.0, 1.0, 1.0));
  const JointMetrics held = acc.Finish(true).at(0);
  ASSERT_TRUE(held.settle_time_q.has_value());  // in band from t = 0.5 on
  EXPECT_NEAR(*held.settle_time_q, 0.5, 1e-12);
  const JointMetrics early = acc.Finish(false).at(0);
  EXPECT_FALSE(early.settle_time_q.has_value());
  EXPECT_FALSE(early.settle_time_qdot.has_value());
  EXPECT_FALSE(early.reach_time_s.has_value());
  EXPECT_DOUBLE_EQ(early.peak_torque, 1.0);  // the other metrics are still reported
  EXPECT_DOUBLE_EQ(early.max_abs_q_error, 1.0);
}

// The same sequence as above, cut at t = 1.0 and t = 0.3: each bound from
// the prefix is at most the completed run's value (closed forms: settle 0.5,
// ∫τ² over T = 2 s of τ = 1 → RMS 1; a prefix of length L → sqrt(L/T)).
TEST(MetricsAccumulatorTest, AtLeastBoundsTheCompletedRun) {
  const double horizon = 2.0;
  MetricsAccumulator acc(OneJoint(0.1, 1.5), TorqueLimit::None(1), horizon);
  for (int k = 0; k <= 20; ++k) {
    acc.Observe(Record(0.1 * k, k < 5 ? 1.0 : 0.0, 1.0, 1.0));
    const JointMetrics m = acc.AtLeast().at(0);
    const double t = 0.1 * k;
    EXPECT_NEAR(m.rms_torque, std::sqrt(t / horizon), 1e-12) << t;
    EXPECT_DOUBLE_EQ(m.peak_torque, 1.0);
    ASSERT_TRUE(m.settle_time_q && m.settle_time_qdot);
    // Outside the band up to 0.4 s: the settle time is at least now; after,
    // it is the entry at 0.5 s.
    EXPECT_NEAR(*m.settle_time_q, k < 5 ? t : 0.5, 1e-12) << t;
    EXPECT_LE(*m.settle_time_q, 0.5 + 1e-12);
  }
  const JointMetrics done = acc.Finish(true).at(0);
  EXPECT_NEAR(done.rms_torque, 1.0, 1e-12);
  EXPECT_NEAR(*done.settle_time_q, 0.5, 1e-12);
}

TEST(MetricsAccumulatorTest, JointsAreIndependent) {
  MetricThresholds th;
  th.q_band = th.qdot_band = th.s_band = Vec::Constant(2, 0.1);
  MetricsAccumulator acc(th, TorqueLimit::None(2), 1.0);
  for (int k = 0; k <= 10; ++k) {
    StepRecord r;
    r.t = 0.1 * k;
    r.e = r.edot = r.s = r.q = r.qdot = Vec::Zero(2);
    r.e(1) = r.edot(1) = r.s(1) = k < 10 ? 0.0 : 1.0;  // joint 2 leaves at the end
    r.tau = r.tau_cmd = Vec::Zero(2);
    r.tau(0) = r.tau_cmd(0) = (k % 2) ? 1.0 : -1.0;
    r.disturbance = Vec::Zero(2);
    acc.Observe(r);
  }
  const auto m = acc.Finish(true);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_TRUE(m[0].settle_time_q.has_value());
  EXPECT_FALSE(m[1].settle_time_q.has_value());
  EXPECT_NEAR(m[0].torque_total_variation, 20.0, 1e-12);
  EXPECT_DOUBLE_EQ(m[1].torque_total_variation, 0.0);
}

}  // namespace
}  // namespace tsm
