#include "tsm/study/spec_analysis.h"

#include <gtest/gtest.h>

namespace tsm {
namespace {

TEST(SpecAnalysisTest, ThePapersBoundsAreVerifiableBySimulation) {
  const SpecAnalysis a = AnalyzeSpec(LoadProblemSpec("problems/yu2005_fig4.json"));
  EXPECT_TRUE(a.unverifiable.empty());
  EXPECT_GT(a.analysis.joints[0].bounds.delta, 1e6 * a.resolution.q.At(0));
  EXPECT_FALSE(a.certificate.has_value());  // continuous implementation
}

TEST(SpecAnalysisTest, BoundsBelowTheResolutionAreMarkedNotVerifiable) {
  // A d̄ of 1e-24 on joint 1 puts its bounds below ε × 3 rad × √N (eqs. 33, 41, 42).
  nlohmann::json j = ReadJsonFile("problems/yu2005_fig4.json");
  j["disturbance"]["bound"] = {1e-24, 3.0};
  j["disturbance"]["signals"][0]["amplitude"] = {1e-24, 3.0};
  const SpecAnalysis a = AnalyzeSpec(ParseProblemSpec(j, "tiny_disturbance.json"));
  ASSERT_EQ(a.unverifiable.size(), 3u);  // Δ, the |q~dot| and |q~| bounds of joint 1 only
  for (const std::string& line : a.unverifiable) {
    EXPECT_EQ(line.rfind("joint 1: ", 0), 0u) << line;
    EXPECT_NE(line.find("not verifiable by simulation"), std::string::npos) << line;
  }
  EXPECT_NE(a.unverifiable[0].find("Delta (eq. 33)"), std::string::npos);
}

TEST(SpecAnalysisTest, ASampledSpecGetsTheCertifiedBound) {
  const SpecAnalysis a = AnalyzeSpec(LoadProblemSpec("problems/yu2005_fig4_1khz.json"));
  ASSERT_TRUE(a.certificate.has_value());
  ASSERT_TRUE(a.certificate->certified()) << a.certificate->reason;
  EXPECT_EQ(a.certificate->joints.size(), 2u);
  EXPECT_FALSE(a.certificate->entry.has_value());  // asked for only (analyze's default)
}

}  // namespace
}  // namespace tsm
