#include "tsm/report/analysis_report.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tsm/spec/design_spec.h"

namespace tsm {
namespace {

TEST(AnalysisTest, PaperFig4NumbersInJson) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4.json");
  const nlohmann::json out = ToJson(Analyze(spec));
  ASSERT_EQ(out["joints"].size(), 2u);
  for (const auto& j : out["joints"]) {
    EXPECT_NEAR(j["delta1"].get<double>(), 0.2, 1e-12);                     // eq. (34): 3/15
    EXPECT_NEAR(j["delta2"].get<double>(), 0.00032, 1e-15);                 // eq. (35): 0.2^5
    EXPECT_DOUBLE_EQ(j["delta"].get<double>(), j["delta2"].get<double>());  // eq. (33)
    EXPECT_NEAR(j["delta_required"].get<double>(), 0.001 / 2.25, 1e-15);    // eq. (42)
    // eq. (41): gamma_max = ln(delta_required / 0.4) / ln(0.01)
    EXPECT_NEAR(j["gamma_max"].get<double>(), std::log(0.001 / 2.25 / 0.4) / std::log(0.01), 1e-12);
    EXPECT_LE(j["delta_tight"].get<double>(), j["delta"].get<double>());
    EXPECT_TRUE(j["meets_q_error"].get<bool>());
  }
  EXPECT_TRUE(out["warnings"].empty());
}

TEST(AnalysisTest, TableNamesEveryJointAndEquation) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4.json");
  const std::string table = FormatAnalysisTable(spec, Analyze(spec));
  EXPECT_NE(table.find("joint 2"), std::string::npos);
  EXPECT_NE(table.find("eq. 35"), std::string::npos);
  EXPECT_NE(table.find("0.00032"), std::string::npos);
}

}  // namespace
}  // namespace tsm
