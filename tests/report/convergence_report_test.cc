// The step-halving check as `simulate --check-convergence` prints it
// (report/convergence_report.h): unconverged metrics are named, JSON says so.
#include "tsm/report/convergence_report.h"

#include <gtest/gtest.h>

namespace tsm {
namespace {

ConvergenceCheck Check(bool chattering_converged) {
  ConvergenceCheck c{1e-4, 5e-5, {}};
  c.metrics.push_back({"settle_time_q", 0, 2.5745, 2.5746, 2e-4, true});
  c.metrics.push_back({"chattering_index", 0, 6.4e6, 1.28e7, 1.28e5, chattering_converged});
  return c;
}

TEST(ConvergenceReportTest, UnconvergedMetricsAreNamed) {
  const ConvergenceCheck c = Check(false);
  EXPECT_NE(FormatConvergence(c).find("NOT converged: chattering_index"), std::string::npos);
  EXPECT_FALSE(ToJson(c)["all_converged"].get<bool>());
  ASSERT_EQ(ToJson(c)["metrics"].size(), 2u);
  EXPECT_EQ(ToJson(c)["metrics"][1]["joint"], 1);  // 1-based, as printed
}

TEST(ConvergenceReportTest, AllConvergedIsOneLine) {
  const ConvergenceCheck c = Check(true);
  EXPECT_NE(FormatConvergence(c).find("every metric converged"), std::string::npos);
  EXPECT_TRUE(ToJson(c)["all_converged"].get<bool>());
}

}  // namespace
}  // namespace tsm
