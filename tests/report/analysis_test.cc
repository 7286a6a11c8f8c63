#include "tsm/report/analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tsm/model/hong2002_two_link.h"
#include "tsm/spec/spec_error.h"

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

TEST(AnalysisTest, TorqueLevelBoundUsesInverseInertia) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "name": "t", "plant": {"model": "hong2002_two_link"},
    "reference": {"type": "setpoint", "q": 0},
    "initial_state": {"q": 0.1},
    "disturbance": {"level": "torque", "bound": [32, 13.2], "model_error_bound": [0, 13.2]},
    "controller": {"law": "continuous_tsm", "k1": 16, "k2": 16, "rho": 0.2, "beta": 0.5, "gamma": 1.5},
    "specs": {"q_error": 0.001, "qdot_error": 0.01}})");
  const Analysis a = Analyze(ParseProblemSpec(j, "t.json"));
  // hong2002: M0 = diag(32, 13.2), so d̄_i = (D_i + ω_i) / M_ii (eq. 28).
  EXPECT_NEAR(a.joints[0].design.d_bar, 1.0, 1e-12);
  EXPECT_NEAR(a.joints[1].design.d_bar, 2.0, 1e-12);
}

TEST(AnalysisTest, WarnsWhenSignalsExceedDeclaredBound) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "name": "t", "plant": {"model": "hong2002_two_link"},
    "reference": {"type": "setpoint", "q": 0}, "initial_state": {"q": 0.1},
    "disturbance": {"bound": 1, "signals": [{"type": "constant", "value": 2}]},
    "controller": {"law": "continuous_tsm", "k1": 16, "k2": 16, "rho": 0.2, "beta": 0.5, "gamma": 1.5},
    "specs": {"q_error": 0.001, "qdot_error": 0.01}})");
  const Analysis a = Analyze(ParseProblemSpec(j, "t.json"));
  ASSERT_EQ(a.warnings.size(), 2u);
  EXPECT_NE(a.warnings[0].find("declared bound"), std::string::npos);
}

TEST(AnalysisTest, DiscontinuousLawWithoutContinuousGainsIsBadInput) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig1.json");
  try {
    Analyze(spec);
    FAIL() << "expected SpecError";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("k1, k2 and rho"), std::string::npos) << e.what();
    EXPECT_EQ(e.json_path(), "/controller");
  }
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
