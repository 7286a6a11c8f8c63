// Tests for the "reference" section of a problem spec: each reference type,
// its defaults in `resolved`, and its errors.
#include <gtest/gtest.h>

#include <cmath>

#include "spec_test_util.h"
#include "tsm/reference/quintic_reference.h"
#include "tsm/reference/setpoint_reference.h"
#include "tsm/reference/sinusoid_reference.h"
#include "tsm/spec/problem_spec.h"

namespace tsm {
namespace {

using spec_test::Fig4;
using spec_test::RejectsAt;
using spec_test::Values;

ProblemSpec WithReference(const nlohmann::json& reference) {
  nlohmann::json j = Fig4();
  j["reference"] = reference;
  return ParseProblemSpec(j, "ref.json");
}

nlohmann::json WithReferenceJson(const nlohmann::json& reference) {
  nlohmann::json j = Fig4();
  j["reference"] = reference;
  return j;
}

TEST(ReferenceSpec, Sinusoid) {
  const ProblemSpec spec = WithReference(nlohmann::json::parse(
      R"({"type": "sinusoid", "amplitude": [0.6, 1.0], "omega": [1.5, 2.0],
          "phase": [0.1, 0.2], "offset": [0.3, -0.4]})"));
  ASSERT_NE(dynamic_cast<const SinusoidReference*>(spec.reference.get()), nullptr);
  for (double t : {0.0, 0.37, 2.5}) {
    const ReferenceSample r = spec.reference->Evaluate(t);
    EXPECT_NEAR(r.q(0), 0.3 + 0.6 * std::sin(1.5 * t + 0.1), 1e-14);
    EXPECT_NEAR(r.q(1), -0.4 + std::sin(2.0 * t + 0.2), 1e-14);
    EXPECT_NEAR(r.qdot(0), 0.6 * 1.5 * std::cos(1.5 * t + 0.1), 1e-14);
    EXPECT_NEAR(r.qddot(1), -2.0 * 2.0 * std::sin(2.0 * t + 0.2), 1e-13);
  }
}

TEST(ReferenceSpec, SinusoidDefaultsPhaseAndOffsetToZero) {
  const ProblemSpec spec = WithReference(
      nlohmann::json::parse(R"({"type": "sinusoid", "amplitude": 0.5, "omega": [1, 3]})"));
  const nlohmann::json& r = spec.resolved["reference"];
  EXPECT_EQ(r["type"], "sinusoid");
  EXPECT_EQ(Values(r["amplitude"]), (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(Values(r["omega"]), (std::vector<double>{1, 3}));
  EXPECT_EQ(Values(r["phase"]), (std::vector<double>{0, 0}));
  EXPECT_EQ(Values(r["offset"]), (std::vector<double>{0, 0}));
  EXPECT_NEAR(spec.reference->Evaluate(0.2).q(1), 0.5 * std::sin(0.6), 1e-15);
}

TEST(ReferenceSpec, SumOfSinusoids) {
  const ProblemSpec spec = WithReference(nlohmann::json::parse(
      R"({"type": "sinusoids", "offset": 0.1,
          "terms": [{"amplitude": 0.6, "omega": 1.5},
                    {"amplitude": [0.2, 0.3], "omega": [4, 5], "phase": [0.5, 0]}]})"));
  ASSERT_NE(dynamic_cast<const SinusoidReference*>(spec.reference.get()), nullptr);
  const double t = 0.8;
  const ReferenceSample r = spec.reference->Evaluate(t);
  EXPECT_NEAR(r.q(0), 0.1 + 0.6 * std::sin(1.5 * t) + 0.2 * std::sin(4 * t + 0.5), 1e-14);
  EXPECT_NEAR(r.q(1), 0.1 + 0.6 * std::sin(1.5 * t) + 0.3 * std::sin(5 * t), 1e-14);
  const nlohmann::json& echo = spec.resolved["reference"];
  ASSERT_EQ(echo["terms"].size(), 2u);
  EXPECT_EQ(Values(echo["terms"][0]["phase"]), (std::vector<double>{0, 0}));
  EXPECT_EQ(Values(echo["offset"]), (std::vector<double>{0.1, 0.1}));
}

TEST(ReferenceSpec, SumOfSinusoidsErrors) {
  EXPECT_TRUE(RejectsAt(WithReferenceJson(nlohmann::json::parse(
                            R"({"type": "sinusoids", "terms": {"amplitude": 1}})")),
                        "/reference/terms", {"expected an array", "an object"}));
  EXPECT_TRUE(
      RejectsAt(WithReferenceJson(nlohmann::json::parse(
                    R"({"type": "sinusoids", "terms": [{"amplitude": 1, "omega": 1, "w": 2}]})")),
                "/reference/terms/0/w", {"unknown key \"w\""}));
  EXPECT_TRUE(RejectsAt(WithReferenceJson(nlohmann::json::parse(
                            R"({"type": "sinusoids", "terms": [{"amplitude": 1}]})")),
                        "/reference/terms/0/omega", {"missing required field \"omega\""}));
  // Bounded (README): the spec's checks evaluate q_d on a grid of the horizon.
  nlohmann::json many = {{"type", "sinusoids"}, {"terms", nlohmann::json::array()}};
  for (int k = 0; k < 65; ++k) many["terms"].push_back({{"amplitude", 0.01}, {"omega", 1.0}});
  EXPECT_TRUE(RejectsAt(WithReferenceJson(many), "/reference/terms", {"at most 64 terms"}));
  many["terms"].erase(64);
  EXPECT_NO_THROW(WithReference(many));
}

TEST(ReferenceSpec, Setpoint) {
  const ProblemSpec spec =
      WithReference(nlohmann::json::parse(R"({"type": "setpoint", "q": [1.0, -0.5]})"));
  ASSERT_NE(dynamic_cast<const SetpointReference*>(spec.reference.get()), nullptr);
  const ReferenceSample r = spec.reference->Evaluate(3.0);
  EXPECT_DOUBLE_EQ(r.q(0), 1.0);
  EXPECT_DOUBLE_EQ(r.q(1), -0.5);
  EXPECT_EQ(r.qdot.norm(), 0.0);
  EXPECT_EQ(r.qddot.norm(), 0.0);
  EXPECT_EQ(Values(spec.resolved["reference"]["q"]), (std::vector<double>{1.0, -0.5}));
}

TEST(ReferenceSpec, Quintic) {
  const ProblemSpec spec = WithReference(nlohmann::json::parse(
      R"({"type": "quintic", "q_start": [0, 1], "q_end": [1, -1], "t_start": 0.5, "duration": 2})"));
  ASSERT_NE(dynamic_cast<const QuinticReference*>(spec.reference.get()), nullptr);
  const ReferenceSample before = spec.reference->Evaluate(0.2);
  EXPECT_DOUBLE_EQ(before.q(0), 0.0);
  EXPECT_DOUBLE_EQ(before.q(1), 1.0);
  const ReferenceSample mid = spec.reference->Evaluate(1.5);  // u = 1/2: halfway
  EXPECT_NEAR(mid.q(0), 0.5, 1e-14);
  EXPECT_NEAR(mid.q(1), 0.0, 1e-14);
  const ReferenceSample after = spec.reference->Evaluate(9.0);
  EXPECT_DOUBLE_EQ(after.q(0), 1.0);
  EXPECT_DOUBLE_EQ(after.q(1), -1.0);
  EXPECT_DOUBLE_EQ(spec.resolved["reference"]["t_start"].get<double>(), 0.5);
}

TEST(ReferenceSpec, QuinticDefaultsAndErrors) {
  const ProblemSpec spec = WithReference(
      nlohmann::json::parse(R"({"type": "quintic", "q_start": 0, "q_end": 1, "duration": 1})"));
  EXPECT_DOUBLE_EQ(spec.resolved["reference"]["t_start"].get<double>(), 0.0);
  EXPECT_EQ(Values(spec.resolved["reference"]["q_end"]), (std::vector<double>{1, 1}));
  EXPECT_TRUE(RejectsAt(WithReferenceJson(nlohmann::json::parse(
                            R"({"type": "quintic", "q_start": 0, "q_end": 1, "duration": 0})")),
                        "/reference/duration", {"duration", "> 0"}));
  EXPECT_TRUE(RejectsAt(
      WithReferenceJson(nlohmann::json::parse(R"({"type": "quintic", "q_start": 0, "q_end": 1})")),
      "/reference/duration", {"missing required field \"duration\""}));
}

TEST(ReferenceSpec, UnknownTypeAndKeys) {
  EXPECT_TRUE(RejectsAt(WithReferenceJson(nlohmann::json::parse(R"({"type": "ramp"})")),
                        "/reference/type",
                        {"expected one of", "\"sinusoid\"", "\"quintic\"", "the string \"ramp\""}));
  // Keys of another type are unknown here.
  EXPECT_TRUE(RejectsAt(
      WithReferenceJson(nlohmann::json::parse(R"({"type": "setpoint", "q": 0, "omega": 1})")),
      "/reference/omega", {"unknown key \"omega\"", "allowed here: type, q"}));
  EXPECT_TRUE(RejectsAt(WithReferenceJson(nlohmann::json::parse(
                            R"({"type": "sinusoid", "amplitude": 1, "omega": [1, -2]})")),
                        "/reference/omega", {"omega[1]", ">= 0"}));
}

}  // namespace
}  // namespace tsm
