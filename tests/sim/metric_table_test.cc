// The metric table (sim/metric_table.h): one row per metric in the order of
// Metric, names unique, every JointMetrics field a row, and the values it
// reads and writes the fields themselves.
#include "tsm/sim/metric_table.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace tsm {
namespace {

TEST(MetricTableTest, RowsFollowTheEnumAndNamesAreUnique) {
  std::set<std::string> names, objectives;
  for (size_t k = 0; k < MetricTable().size(); ++k) {
    const MetricInfo& i = MetricTable()[k];
    EXPECT_EQ(static_cast<size_t>(i.id), k) << i.name;
    EXPECT_TRUE(names.insert(std::string(i.name)).second) << i.name;
    if (!i.objective.empty()) {
      EXPECT_TRUE(objectives.insert(std::string(i.objective)).second) << i.objective;
    }
    EXPECT_FALSE(i.definition.empty()) << i.name;
    EXPECT_FALSE(i.label.empty()) << i.name;
  }
}

// A field added to JointMetrics without a row changes its size: this fails
// until the row (and the member it reads) is added.
TEST(MetricTableTest, EveryJointMetricsFieldIsARow) {
  size_t times = 0, numbers = 0;
  for (const MetricInfo& i : MetricTable()) {
    if (!IsStored(i)) continue;
    (IsTime(i) ? times : numbers) += 1;
  }
  EXPECT_EQ(sizeof(JointMetrics), times * sizeof(std::optional<double>) + numbers * sizeof(double));
}

TEST(MetricTableTest, ValuesAreTheFields) {
  JointMetrics m;
  m.settle_time_q = 0.7;
  m.peak_torque = 12.5;
  m.chattering_index = 3.0;
  EXPECT_EQ(ValueOf(Metric::kSettleTimeQ, m), 0.7);
  EXPECT_FALSE(ValueOf(Metric::kSettleTimeQdot, m).has_value());
  EXPECT_EQ(ValueOr(Metric::kSettleTimeQdot, m, 9.0), 9.0);
  EXPECT_EQ(ValueOf(Metric::kPeakTorque, m), 12.5);
  // settle_time is max(settle_q, settle_qdot): unheld while either is.
  EXPECT_FALSE(ValueOf(Metric::kSettleTime, m).has_value());
  EXPECT_EQ(ValueOr(Metric::kSettleTime, m, 6.0), 6.0);
  m.settle_time_qdot = 0.9;
  EXPECT_EQ(ValueOf(Metric::kSettleTime, m), 0.9);
  SetValue(Metric::kFinalAbsS, m, 0.25);
  EXPECT_EQ(m.final_abs_s, 0.25);
  SetValue(Metric::kReachTimeS, m, std::nullopt);
  EXPECT_FALSE(m.reach_time_s.has_value());
  EXPECT_THROW(ValueOf(Metric::kQErrorBound, m), std::logic_error);
  EXPECT_EQ(WorstOf(Metric::kPeakTorque, {m, JointMetrics{}}, 0.0), 12.5);
}

TEST(MetricTableTest, ObjectivesByName) {
  EXPECT_EQ(ObjectiveNamed("chattering"), Metric::kChatteringIndex);
  EXPECT_EQ(MetricNamed("chattering_index"), Metric::kChatteringIndex);
  EXPECT_FALSE(ObjectiveNamed("chattering_index").has_value());
  const std::vector<std::string> simulated = ObjectiveNames(true);
  EXPECT_EQ(simulated,
            (std::vector<std::string>{"peak_torque", "rms_torque", "settle_time", "chattering"}));
  EXPECT_EQ(ObjectiveNames(false).size(), simulated.size() + 2);  // q_error_bound, min_sample_rate
  EXPECT_EQ(PlainUnit("N·m/s"), "N m/s");
}

}  // namespace
}  // namespace tsm
