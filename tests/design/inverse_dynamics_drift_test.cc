// The drift and clipped-torque bounds over a window of time against the same
// bounds over the whole horizon (design/inverse_dynamics_drift.h): a window
// takes the grid's instants it covers and their neighbours, so every window's
// bound is at most the whole horizon's, and windows that cover the horizon
// give it back. And the command's move between two samples against the
// inverse dynamics evaluated at both.
#include "tsm/design/inverse_dynamics_drift.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tsm/common/error.h"
#include "tsm/model/hong2002_two_link.h"
#include "tsm/reference/sinusoid_reference.h"

namespace tsm {
namespace {

constexpr double kHorizon = 6.0;  // [s]: 500 instants, 12 ms apart

struct Task {
  Hong2002TwoLink arm{Hong2002Parameters{}};
  // The paper's Fig. 4 reference (docs/paper.md).
  SinusoidReference reference{
      Vec::Zero(2),
      {{(Vec(2) << 0.6, 1.0).finished(), (Vec(2) << 1.5, 2.0).finished(), Vec::Zero(2)}}};
  InverseDynamicsDrift drift{arm, reference, kHorizon};
};

const Vec kReach = Vec::Constant(2, 0.01), kReachQdot = Vec::Constant(2, 0.1);
const Vec kCommand = Vec::Constant(2, 20.0), kLimit = Vec::Constant(2, 250.0);

TEST(InverseDynamicsDriftTest, AWindowsBoundsAreAtMostTheHorizonsAndWindowsCoveringItGiveThemBack) {
  const Task task;
  const Vec drift = task.drift.Bound(kReach, kReachQdot, kCommand);
  const Vec clipped = task.drift.ClippedBound(kReach, kReachQdot, kCommand, kLimit);
  ASSERT_GT(clipped.maxCoeff(), 0.0);  // the limit is below the task's largest torque
  Vec drift_union = Vec::Zero(2), clipped_union = Vec::Zero(2);
  for (double t0 = 0.0; t0 < kHorizon; t0 += 0.1) {
    const TimeWindow w{t0, t0 + 0.1};
    const Vec d = task.drift.Bound(kReach, kReachQdot, kCommand, w);
    const Vec c = task.drift.ClippedBound(kReach, kReachQdot, kCommand, kLimit, w);
    EXPECT_TRUE((d.array() <= drift.array()).all()) << t0;
    EXPECT_TRUE((c.array() <= clipped.array()).all()) << t0;
    drift_union = drift_union.cwiseMax(d);
    clipped_union = clipped_union.cwiseMax(c);
  }
  EXPECT_EQ(drift_union, drift);
  EXPECT_EQ(clipped_union, clipped);
}

// A window of one sample sees only the torque near its time: on this task the
// least clipped torque of such windows is a third below the horizon's.
TEST(InverseDynamicsDriftTest, AWindowOfOneSampleClipsLessThanTheHorizon) {
  const Task task;
  double least = HUGE_VAL;
  for (double t0 = 0.0; t0 < kHorizon; t0 += 0.05) {
    const Vec c =
        task.drift.ClippedBound(kReach, kReachQdot, kCommand, kLimit, TimeWindow{t0, t0 + 1e-3});
    least = std::min(least, c.sum());
  }
  EXPECT_LT(least, 0.8 * task.drift.ClippedBound(kReach, kReachQdot, kCommand, kLimit).sum());
}

// τ(q^m, q̇^m, q̈_d + u) at two samples T apart, with inputs within the
// bound's reach and moves (at the corners, where the first-order bound is
// reached) and u within its range and step: the command moves by at most
// CommandStep, and by more than half of it at the worst draw (seed 20261225).
TEST(InverseDynamicsDriftTest, TheCommandMovesBetweenTwoSamplesByAtMostItsStepBound) {
  const Task task;
  const auto data = task.arm.CreateData();
  const double period = 1e-3;
  const Vec dq = Vec::Constant(2, 1e-3), dqdot = Vec::Constant(2, 0.05);
  const Vec step = Vec::Constant(2, 5.0);
  std::mt19937_64 rng(20261225);
  auto corner = [&rng](const Vec& half) {
    Vec v(half.size());
    for (int i = 0; i < v.size(); ++i) v(i) = (rng() & 1 ? 1.0 : -1.0) * half(i);
    return v;
  };
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = kHorizon / 500 * static_cast<double>(rng() % 500);  // a grid instant
    const ReferenceSample r0 = task.reference.Evaluate(t), r1 = task.reference.Evaluate(t + period);
    const Vec q0 = r0.q + corner(kReach - dq), q1 = q0 + corner(dq);
    const Vec v0 = r0.qdot + corner(kReachQdot - dqdot), v1 = v0 + corner(dqdot);
    const Vec u0 = corner(kCommand - step), u1 = u0 + corner(step);
    const Vec change = (task.arm.InverseDynamics(q1, v1, r1.qddot + u1, *data) -
                        task.arm.InverseDynamics(q0, v0, r0.qddot + u0, *data))
                           .cwiseAbs();
    const Vec bound = task.drift.CommandStep(kReach, dq, dqdot, kCommand, step, period,
                                             TimeWindow{t, t + period});
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(change(i), bound(i)) << "t = " << t << ", joint " << i + 1;
      worst = std::max(worst, change(i) / bound(i));
    }
  }
  RecordProperty("worst_over_bound", FormatValue(worst));
  EXPECT_GT(worst, 0.5);
}

}  // namespace
}  // namespace tsm
