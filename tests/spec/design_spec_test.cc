// The analytic design of a problem spec (spec/design_spec.h): its inputs,
// and design errors reported at the JSON path of their field.
#include "tsm/spec/design_spec.h"

#include <gtest/gtest.h>

#include "tsm/json/spec_error.h"

namespace tsm {
namespace {

TEST(DesignSpecTest, TorqueLevelBoundUsesInverseInertia) {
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

TEST(DesignSpecTest, WarnsWhenSignalsExceedDeclaredBound) {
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

TEST(DesignSpecTest, DiscontinuousLawWithoutContinuousGainsIsBadInput) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig1.json");
  try {
    Analyze(spec);
    FAIL() << "expected SpecError";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("k1, k2 and rho"), std::string::npos) << e.what();
    EXPECT_EQ(e.json_path(), "/controller");
  }
}

TEST(DesignSpecTest, DesignErrorsAreReportedAtTheirJsonPath) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "name": "t", "plant": {"model": "hong2002_two_link"},
    "reference": {"type": "setpoint", "q": 0}, "initial_state": {"q": 0.1},
    "disturbance": {"bound": 1},
    "controller": {"law": "continuous_tsm", "k1": 16, "k2": 16, "rho": 0.2, "beta": 0.5, "gamma": 1.5},
    "specs": {"q_error": 0.001, "qdot_error": 0.01}})");
  ProblemSpec spec = ParseProblemSpec(j, "t.json");
  spec.eta2(1) = 17.0;  // past k2 = 16 (eq. 30), after the parser's own check
  try {
    Analyze(spec);
    FAIL() << "expected SpecError";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.json_path(), "/margins/eta2");
    EXPECT_NE(std::string(e.what()).find("eta2[1]: 17"), std::string::npos) << e.what();
  }
  spec = ParseProblemSpec(j, "t.json");
  spec.q_error(0) = 0.0;
  try {
    Analyze(spec);
    FAIL() << "expected SpecError";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.json_path(), "/specs/q_error");
  }
}

TEST(DesignSpecTest, SpecPathOfEveryField) {
  EXPECT_EQ(SpecPath(DesignField::kDBar), "/disturbance/bound");
  EXPECT_EQ(SpecPath(DesignField::kK1), "/controller/k1");
  EXPECT_EQ(SpecPath(DesignField::kGamma), "/controller/gamma");
  EXPECT_EQ(SpecPath(DesignField::kEta3), "/margins/eta3");
  EXPECT_EQ(SpecPath(DesignField::kQdotError), "/specs/qdot_error");
}

}  // namespace
}  // namespace tsm
