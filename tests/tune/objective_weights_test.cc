// Objective weights keyed by metric (tune/objective_weights.h).
#include "tsm/tune/objective_weights.h"

#include <gtest/gtest.h>

namespace tsm {
namespace {

TEST(ObjectiveWeightsTest, NameListsTermsInTableOrder) {
  ObjectiveWeights w;
  w.Set(Metric::kChatteringIndex, 1.0);
  w.Set(Metric::kRmsTorque, 0.5);
  EXPECT_EQ(w.Name(), "0.5*rms_torque + chattering");
  w.Set(Metric::kRmsTorque, 0.0);  // a zero weight removes the term
  EXPECT_EQ(w.Name(), "chattering");
  EXPECT_EQ(w.Of(Metric::kRmsTorque), 0.0);
}

TEST(ObjectiveWeightsTest, OnlySimulatedObjectivesWithNonNegativeWeights) {
  ObjectiveWeights w;
  EXPECT_THROW(w.Set(Metric::kQErrorBound, 1.0), std::invalid_argument);
  EXPECT_THROW(w.Set(Metric::kFinalAbsS, 1.0), std::invalid_argument);
  EXPECT_THROW(w.Set(Metric::kPeakTorque, -1.0), std::invalid_argument);
}

// Σ w·max over joints, each metric maximised on its own (closed form).
TEST(ObjectiveWeightsTest, WeightedObjectiveIsASumOfWorsts) {
  JointMetrics a, b;
  a.peak_torque = 10.0;
  b.peak_torque = 4.0;
  a.settle_time_q = a.settle_time_qdot = 0.5;
  b.settle_time_q = 0.2;  // settle_qdot unheld: the horizon
  ObjectiveWeights w;
  w.Set(Metric::kPeakTorque, 2.0);
  w.Set(Metric::kSettleTime, 1.0);
  EXPECT_DOUBLE_EQ(WeightedObjective(w, {a, b}, 6.0), 2.0 * 10.0 + 6.0);
  EXPECT_TRUE(ObjectiveParts(w, {a, b}, 6.0).empty());  // two terms: no parts
  const std::vector<double> parts =
      ObjectiveParts(ObjectiveWeights::Only(Metric::kPeakTorque), {a, b}, 6.0);
  EXPECT_EQ(parts, (std::vector<double>{10.0, 4.0}));
}

}  // namespace
}  // namespace tsm
