// The simulator's sampled implementation (src/tsm/sim/simulator.h): the
// zero-order hold, the controller hardware's delay, measurement noise and
// the torque limit; and concurrent runs on one shared ClosedLoop.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "paper_example.h"
#include "tsm/sim/simulator.h"
#include "tsm/sim/trajectory.h"

namespace tsm {
namespace {

using test::Outcome;
using test::V2;

// --------------------------------------------------- (e) sampled implementation

// 1 kHz with sub-step dt = 2.5e-4: four observations per sample period, and
// the applied τ is the same at all four (zero-order hold).
TEST(SimulatorSampledTest, TorqueIsHeldBetweenSamples) {
  SimulationOptions o = test::SampledOptions(1000.0, 2.5e-4);
  o.horizon = 0.5;
  EXPECT_DOUBLE_EQ(o.ObservationInterval(), 2.5e-4);
  TrajectoryRecorder rec;
  const SimulationResult r = Simulate(test::Fig4Loop(), o, {&rec});
  ASSERT_TRUE(r.ok()) << r.message;
  const auto& rs = rec.records();
  ASSERT_EQ(rs.size(), 2001u);  // 500 periods × 4 + the final instant
  int changes = 0;
  for (size_t k = 0; k + 1 < rs.size(); ++k) {
    EXPECT_NEAR(rs[k].t, 2.5e-4 * k, 1e-12);
    const size_t sample = k / 4 * 4;  // the record at the start of this period
    EXPECT_EQ(rs[k].tau, rs[sample].tau) << "t = " << rs[k].t;
    EXPECT_EQ(rs[k].tau_cmd, rs[sample].tau_cmd) << "t = " << rs[k].t;
    if (k % 4 == 0 && k > 0 && rs[k].tau != rs[k - 1].tau) ++changes;
  }
  EXPECT_GT(changes, 490);  // and it does change at (nearly) every sample
  // The state itself moves within a period (the plant is integrated).
  EXPECT_NE(rs[1].q, rs[0].q);
}

// A one-sample delay in a closed loop: the torque applied over sample k is
// the one the law computed at sample k − 1, and zero over the first sample
// (tests/sim/controller_hardware_test.cc checks the pieces on their own).
TEST(SimulatorSampledTest, OneSampleDelayAppliesTheCommandOneSampleLate) {
  SimulationOptions o = test::SampledOptions(1000.0, 1e-3);
  o.horizon = 0.2;
  o.hardware.delay_samples = 1;
  TrajectoryRecorder rec;
  const SimulationResult r = Simulate(test::Fig4Loop(), o, {&rec});
  ASSERT_TRUE(r.ok()) << r.message;
  const auto& rs = rec.records();
  ASSERT_EQ(rs.size(), 201u);  // one observation per sample and the final instant
  EXPECT_EQ(rs[0].tau, Vec::Zero(2));
  EXPECT_NE(rs[0].tau_cmd, Vec::Zero(2));
  for (size_t k = 1; k < rs.size(); ++k) EXPECT_EQ(rs[k].tau, rs[k - 1].tau_cmd) << k;
}

// Half a sample of delay, with two substeps per sample: the command of
// sample k is applied from the midpoint of its interval, so the first half
// of each interval still holds the previous command.
TEST(SimulatorSampledTest, HalfASampleOfDelaySwitchesTheTorqueAtTheIntervalsMidpoint) {
  SimulationOptions o = test::SampledOptions(1000.0, 5e-4);
  o.horizon = 0.2;
  o.hardware.delay_samples = 0.5;
  TrajectoryRecorder rec;
  ASSERT_TRUE(Simulate(test::Fig4Loop(), o, {&rec}).ok());
  const auto& rs = rec.records();
  ASSERT_EQ(rs.size(), 401u);  // the sample instants, the midpoints and the end
  EXPECT_EQ(rs[0].tau, Vec::Zero(2));
  for (size_t k = 0; k + 1 < rs.size(); k += 2) {
    if (k > 0) {
      EXPECT_EQ(rs[k].tau, rs[k - 2].tau_cmd) << k;
    }
    EXPECT_EQ(rs[k + 1].tau, rs[k].tau_cmd) << k;
  }
}

// The switch inside a substep (one substep per sample) against the switch at
// a substep's end (two): the same torque history, up to RK4's error; and the
// fraction matters, a whole sample more or less moves the state much more.
TEST(SimulatorSampledTest, AFractionalDelaySplitsTheSubstepItFallsIn) {
  const auto final_q = [](double delay, double dt) {
    SimulationOptions o = test::SampledOptions(1000.0, dt);
    o.horizon = 0.3;
    o.hardware.delay_samples = delay;
    TrajectoryRecorder rec;
    EXPECT_TRUE(Simulate(test::Fig4Loop(), o, {&rec}).ok());
    return Vec(rec.records().back().q);
  };
  const Vec split = final_q(0.5, 1e-3), at_end = final_q(0.5, 5e-4);
  const double agree = (split - at_end).norm();
  EXPECT_LT(agree, 1e-6);
  EXPECT_GT((final_q(0.0, 1e-3) - split).norm(), 100.0 * agree);
  EXPECT_GT((final_q(1.0, 1e-3) - split).norm(), 100.0 * agree);
}

// A delay in seconds is that many samples of the rate.
TEST(SimulatorSampledTest, ADelayInSecondsIsThatManySamples) {
  SimulationOptions a = test::SampledOptions(1000.0, 1e-3), b = a;
  a.horizon = b.horizon = 0.1;
  a.hardware.delay_samples = 2.0;
  b.hardware.delay_seconds = 2e-3;
  TrajectoryRecorder ra, rb;
  ASSERT_TRUE(Simulate(test::Fig4Loop(), a, {&ra}).ok());
  ASSERT_TRUE(Simulate(test::Fig4Loop(), b, {&rb}).ok());
  ASSERT_EQ(ra.records().size(), rb.records().size());
  for (size_t k = 0; k < ra.records().size(); ++k)
    EXPECT_EQ(ra.records()[k].tau, rb.records()[k].tau);
}

SimulationOptions NoisyOptions(std::uint64_t seed) {
  SimulationOptions o = test::SampledOptions(1000.0, 1e-3);
  o.noise_sigma_q = V2(1e-4, 1e-4);
  o.noise_sigma_qdot = V2(1e-3, 1e-3);
  o.noise_seed = seed;
  return o;
}

bool SameMetrics(const JointMetrics& a, const JointMetrics& b) {
  return a.settle_time_q == b.settle_time_q && a.settle_time_qdot == b.settle_time_qdot &&
         a.reach_time_s == b.reach_time_s && a.final_abs_q_error == b.final_abs_q_error &&
         a.final_abs_qdot_error == b.final_abs_qdot_error && a.final_abs_s == b.final_abs_s &&
         a.max_abs_q_error == b.max_abs_q_error && a.max_abs_qdot_error == b.max_abs_qdot_error &&
         a.peak_torque == b.peak_torque && a.rms_torque == b.rms_torque &&
         a.chattering_index == b.chattering_index &&
         a.torque_total_variation == b.torque_total_variation && a.tau_hf_rms == b.tau_hf_rms &&
         a.saturation_fraction == b.saturation_fraction;
}

TEST(SimulatorSampledTest, MeasurementNoiseIsReproducibleForASeed) {
  const ClosedLoop loop = test::Fig4Loop();
  TrajectoryRecorder ra(0.5), rb(0.5), rc(0.5), rd(0.5);
  const Outcome a = test::RunWithMetrics(loop, NoisyOptions(1), test::Fig4Thresholds(), {&ra});
  const Outcome b = test::RunWithMetrics(loop, NoisyOptions(1), test::Fig4Thresholds(), {&rb});
  const Outcome c = test::RunWithMetrics(loop, NoisyOptions(2), test::Fig4Thresholds(), {&rc});
  const Outcome d =
      test::RunWithMetrics(loop, test::SampledOptions(), test::Fig4Thresholds(), {&rd});
  for (const Outcome* o : {&a, &b, &c, &d}) ASSERT_TRUE(o->result.ok());
  ASSERT_EQ(ra.records().size(), rb.records().size());
  for (size_t k = 0; k < ra.records().size(); ++k) {
    EXPECT_EQ(ra.records()[k].q, rb.records()[k].q);
    EXPECT_EQ(ra.records()[k].tau, rb.records()[k].tau);
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(SameMetrics(a.metrics[i], b.metrics[i])) << "joint " << i + 1;
    EXPECT_NE(a.metrics[i].tau_hf_rms, c.metrics[i].tau_hf_rms) << "joint " << i + 1;
    EXPECT_NE(a.metrics[i].tau_hf_rms, d.metrics[i].tau_hf_rms) << "joint " << i + 1;
  }
  EXPECT_NE(ra.records().back().q, rc.records().back().q);
  EXPECT_NE(ra.records().back().q, rd.records().back().q);
  // The observations are of the true state: with noise the reported error is
  // still the true one, not the measured one.
  EXPECT_EQ(ra.records()[0].q, loop.q0);
}

TEST(SimulatorSampledTest, TorqueLimitSaturates) {
  ClosedLoop loop = test::Fig4Loop();
  loop.torque_limit = TorqueLimit(V2(300.0, 150.0));
  TrajectoryRecorder rec;
  const Outcome o =
      test::RunWithMetrics(loop, test::SampledOptions(), test::Fig4Thresholds(), {&rec});
  ASSERT_EQ(o.result.status, SimulationStatus::kOk) << o.result.message;
  bool commanded_beyond[2] = {false, false};
  for (const StepRecord& r : rec.records()) {
    for (int i = 0; i < 2; ++i) {
      ASSERT_LE(std::fabs(r.tau(i)), loop.torque_limit.limit()(i)) << "t = " << r.t;
      if (std::fabs(r.tau_cmd(i)) > loop.torque_limit.limit()(i)) commanded_beyond[i] = true;
    }
  }
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    EXPECT_TRUE(commanded_beyond[i]);
    EXPECT_GT(o.metrics[i].saturation_fraction, 0.0);
    EXPECT_LT(o.metrics[i].saturation_fraction, 1.0);
    EXPECT_DOUBLE_EQ(o.metrics[i].peak_torque, loop.torque_limit.limit()(i));
    std::printf("[sampled] torque limit %.0f N·m, joint %d: saturation_fraction %.4f\n",
                loop.torque_limit.limit()(i), i + 1, o.metrics[i].saturation_fraction);
  }
}

// -------------------------------------------------------- (f) thread safety

// One shared, immutable ClosedLoop simulated on two threads at once gives
// bit-identical results to a serial run (each run owns its observers).
TEST(SimulatorThreadTest, ConcurrentRunsOnASharedLoopMatchSerial) {
  const ClosedLoop loop = test::Fig4Loop();
  for (const SimulationOptions& o : {test::ContinuousOptions(1e-4), NoisyOptions(5)}) {
    SCOPED_TRACE(ToString(o.implementation));
    struct Slot {
      Outcome outcome;
      std::vector<StepRecord> records;
    };
    auto run = [&](Slot& slot) {
      TrajectoryRecorder rec(0.01);
      slot.outcome = test::RunWithMetrics(loop, o, test::Fig4Thresholds(), {&rec});
      slot.records = rec.records();
    };
    Slot serial, t1, t2;
    run(serial);
    std::thread a([&] { run(t1); }), b([&] { run(t2); });
    a.join();
    b.join();
    for (const Slot* s : {&t1, &t2}) {
      ASSERT_TRUE(s->outcome.result.ok());
      EXPECT_EQ(s->outcome.result.steps, serial.outcome.result.steps);
      EXPECT_EQ(s->outcome.result.t_end, serial.outcome.result.t_end);
      for (int i = 0; i < 2; ++i) {
        EXPECT_TRUE(SameMetrics(s->outcome.metrics[i], serial.outcome.metrics[i]));
      }
      ASSERT_EQ(s->records.size(), serial.records.size());
      for (size_t k = 0; k < serial.records.size(); ++k) {
        EXPECT_EQ(s->records[k].q, serial.records[k].q);
        EXPECT_EQ(s->records[k].tau, serial.records[k].tau);
      }
    }
  }
}

}  // namespace
}  // namespace tsm
