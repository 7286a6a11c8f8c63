// summary.json and the printed summary of a robustness study
// (report/robust_summary_report.h), from a summary struct built by hand.
#include "tsm/report/robust_summary_report.h"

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

TEST(RobustSummaryReportTest, CertifiedCheckReadsAsOneLine) {
  RobustSummary s = test::HandMadeSummary();
  CertifiedCheck c;
  c.sample_rate_hz = 1000.0;
  c.reason = "a torque-rate limit is not covered";
  s.variants[0].certified_check = c;
  EXPECT_NE(FormatRobustSummary(s).find(
                "    certified bound (sampled law at 1000 Hz): none: a torque-rate limit"),
            std::string::npos)
      << FormatRobustSummary(s);
  c = {1000.0, true, "", {3.0}, {3.7e-4}, {0.02}, {true}, 828, 0, {}, {}, {}};
  c.q_error_over_bound = {{false, 0.1, 0.2, 0.5, 0.6, 0.6312345}};
  c.qdot_error_over_bound = c.q_error_over_bound;
  s.variants[0].certified_check = c;
  EXPECT_NE(FormatRobustSummary(s).find("certified bound (sampled law at 1000 Hz): 0 of 828 "
                                        "samples within d_bar violate it; worst final "
                                        "|q~|/bound 0.6312\n"),
            std::string::npos)
      << FormatRobustSummary(s);
  const nlohmann::json j = ToJson(s)["variants"][0]["certified_check"];
  EXPECT_EQ(j["within_bound"], 828);
  EXPECT_EQ(j["q_error_bound"], (nlohmann::json{3.7e-4}));
  EXPECT_DOUBLE_EQ(j["tightness"][0]["final_abs_q_error_over_bound"]["max"].get<double>(),
                   0.6312345);
  EXPECT_TRUE(ToJson(test::HandMadeSummary())["variants"][0]["certified_check"].is_null());
}

}  // namespace
}  // namespace tsm
