// The drift and clipped-torque bounds over a window of time against the same
// bounds over the whole horizon (design/inverse_dynamics_drift.h): a window
// takes the grid's instants it covers and their neighbours, so every window's
// bound is at most the whole horizon's, and windows that cover the horizon
// give it back.
#include "tsm/design/inverse_dynamics_drift.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

}  // namespace
}  // namespace tsm
