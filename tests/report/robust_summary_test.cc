// summary.json and the printed summary of a robustness study
// (report/robust_summary.h), from a summary struct built by hand.
#include "tsm/report/robust_summary.h"

#include <gtest/gtest.h>

#include "support/robust_summary_fixture.h"

namespace tsm {
namespace {

TEST(RobustSummaryReportTest, PrintedSummaryReadsTheStruct) {
  const std::string text = FormatRobustSummary(test::HandMadeSummary());
  EXPECT_NE(text.find("robustness of t: 3 samples, seed 7"), std::string::npos) << text;
  EXPECT_NE(text.find("meets the specs in 66.67 %"), std::string::npos) << text;
  EXPECT_NE(text.find("p95 settle |q err| 2.877 s"), std::string::npos) << text;  // 4 digits
  EXPECT_NE(text.find("checked on 2 samples within d_bar: 1 sample(s)"), std::string::npos) << text;
}

TEST(RobustSummaryReportTest, JsonWritesInfinityAsNull) {
  const nlohmann::json j = ToJson(test::HandMadeSummary());
  EXPECT_EQ(j["samples"], 3);
  EXPECT_EQ(j["seed"], 7);
  EXPECT_FALSE(j.contains("shard"));
  const nlohmann::json& v = j["variants"][0];
  EXPECT_EQ(v["statuses"]["diverged"], 1);
  EXPECT_EQ(v["success"]["overall"]["successes"], 2);
  EXPECT_TRUE(v["percentiles"]["peak_torque"][0]["max"].is_null());
  EXPECT_DOUBLE_EQ(v["percentiles"]["peak_torque"][0]["p95"].get<double>(), 2.876764501497308);
  EXPECT_EQ(v["analytic_check"]["violation_count"], 1);
  EXPECT_THROW(PercentilesOf(test::HandMadeSummary().variants[0], "final_abs_s"), std::logic_error);
}

}  // namespace
}  // namespace tsm
