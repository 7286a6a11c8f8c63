// Tests for the "disturbance" section of a problem spec: each signal type,
// levels, declared bounds and the torque-level model-error bound.
#include <gtest/gtest.h>

#include <cmath>

#include "spec_test_util.h"
#include "tsm/spec/problem_spec.h"

namespace tsm {
namespace {

using spec_test::Fig4;
using spec_test::RejectsAt;
using spec_test::V2;
using spec_test::Values;

nlohmann::json WithDisturbance(const std::string& disturbance) {
  nlohmann::json j = Fig4();
  j["disturbance"] = nlohmann::json::parse(disturbance);
  return j;
}

ProblemSpec Parse(const std::string& disturbance) {
  return ParseProblemSpec(WithDisturbance(disturbance), "dist.json");
}

TEST(DisturbanceSpec, SinusoidSignal) {
  const ProblemSpec spec = Parse(R"({"signals": [{"type": "sinusoid", "amplitude": [3, 2],
                                                   "omega": [1, 4], "phase": [0, 0.5]}]})");
  const Disturbance& d = spec.disturbance.disturbance;
  ASSERT_EQ(d.signals.size(), 1u);
  EXPECT_EQ(d.level, DisturbanceLevel::kAcceleration);
  const Vec v = d.Evaluate(0.3, 2);
  EXPECT_NEAR(v(0), 3 * std::sin(0.3), 1e-15);
  EXPECT_NEAR(v(1), 2 * std::sin(4 * 0.3 + 0.5), 1e-15);
  // No "bound": the signals' own bound.
  EXPECT_EQ(spec.disturbance.bound, V2(3, 2));
  EXPECT_EQ(Values(spec.resolved["disturbance"]["bound"]), (std::vector<double>{3, 2}));
  EXPECT_EQ(spec.resolved["disturbance"]["level"], "acceleration");
  EXPECT_EQ(spec.resolved["disturbance"]["signals"][0]["type"], "sinusoid");
}

TEST(DisturbanceSpec, SinusoidPhaseDefaultsToZero) {
  const ProblemSpec spec =
      Parse(R"({"signals": [{"type": "sinusoid", "amplitude": 1, "omega": 2}]})");
  EXPECT_EQ(Values(spec.resolved["disturbance"]["signals"][0]["phase"]),
            (std::vector<double>{0, 0}));
}

TEST(DisturbanceSpec, ConstantSignal) {
  const ProblemSpec spec = Parse(R"({"signals": [{"type": "constant", "value": [1.5, -2]}]})");
  for (double t : {0.0, 1.0, 5.0}) {
    EXPECT_EQ(spec.disturbance.disturbance.Evaluate(t, 2), V2(1.5, -2));
  }
  EXPECT_EQ(spec.disturbance.bound, V2(1.5, 2));
}

TEST(DisturbanceSpec, StepSignal) {
  const ProblemSpec spec =
      Parse(R"({"signals": [{"type": "step", "value": [0, 4], "time": 2.0}]})");
  const Disturbance& d = spec.disturbance.disturbance;
  EXPECT_EQ(d.Evaluate(1.9, 2), V2(0, 0));
  EXPECT_EQ(d.Evaluate(2.0, 2), V2(0, 4));
  EXPECT_EQ(d.Evaluate(3.0, 2), V2(0, 4));
  EXPECT_DOUBLE_EQ(spec.resolved["disturbance"]["signals"][0]["time"].get<double>(), 2.0);
  EXPECT_TRUE(
      RejectsAt(WithDisturbance(R"({"signals": [{"type": "step", "value": 1, "time": -1}]})"),
                "/disturbance/signals/0/time", {"time", ">= 0"}));
  EXPECT_TRUE(RejectsAt(WithDisturbance(R"({"signals": [{"type": "step", "value": 1}]})"),
                        "/disturbance/signals/0/time", {"missing required field \"time\""}));
}

TEST(DisturbanceSpec, NoiseSignal) {
  const char* text = R"({"signals": [{"type": "noise", "amplitude": [0.5, 1.0],
                                       "band_hz": [1, 20], "components": 8, "seed": 7}]})";
  const ProblemSpec a = Parse(text);
  const ProblemSpec b = Parse(text);
  const Disturbance& d = a.disturbance.disturbance;
  double peak0 = 0.0, peak1 = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = 0.001 * k;
    const Vec v = d.Evaluate(t, 2);
    EXPECT_EQ(v, b.disturbance.disturbance.Evaluate(t, 2));  // seeded: reproducible
    peak0 = std::max(peak0, std::abs(v(0)));
    peak1 = std::max(peak1, std::abs(v(1)));
  }
  EXPECT_GT(peak1, 0.0);
  EXPECT_LE(peak0, 0.5 + 1e-12);
  EXPECT_LE(peak1, 1.0 + 1e-12);
  EXPECT_EQ(a.disturbance.bound, V2(0.5, 1.0));
  const nlohmann::json& echo = a.resolved["disturbance"]["signals"][0];
  EXPECT_EQ(echo["components"], 8);
  EXPECT_EQ(echo["seed"], 7);
  EXPECT_EQ(Values(echo["band_hz"]), (std::vector<double>{1, 20}));
}

TEST(DisturbanceSpec, NoiseDefaultsAndErrors) {
  const ProblemSpec spec =
      Parse(R"({"signals": [{"type": "noise", "amplitude": 1, "band_hz": [0, 10]}]})");
  const nlohmann::json& echo = spec.resolved["disturbance"]["signals"][0];
  EXPECT_EQ(echo["components"], 16);
  EXPECT_EQ(echo["seed"], 0);
  EXPECT_TRUE(RejectsAt(
      WithDisturbance(R"({"signals": [{"type": "noise", "amplitude": 1, "band_hz": [10]}]})"),
      "/disturbance/signals/0/band_hz", {"[f_low, f_high]"}));
  EXPECT_TRUE(RejectsAt(
      WithDisturbance(R"({"signals": [{"type": "noise", "amplitude": 1, "band_hz": [10, 5]}]})"),
      "/disturbance/signals/0/band_hz", {"band_hz[1]"}));
  EXPECT_TRUE(RejectsAt(WithDisturbance(R"({"signals": [{"type": "noise", "amplitude": 1,
                                                         "band_hz": [1, 5], "components": 2.5}]})"),
                        "/disturbance/signals/0/components", {"an integer in [1, 4096]"}));
}

TEST(DisturbanceSpec, SignalsAddUp) {
  const ProblemSpec spec = Parse(R"({"bound": 10, "signals": [
      {"type": "constant", "value": 1},
      {"type": "sinusoid", "amplitude": 2, "omega": 1},
      {"type": "step", "value": [3, 0], "time": 0.5}]})");
  const Vec v = spec.disturbance.disturbance.Evaluate(1.0, 2);
  EXPECT_NEAR(v(0), 1 + 2 * std::sin(1.0) + 3, 1e-15);
  EXPECT_NEAR(v(1), 1 + 2 * std::sin(1.0), 1e-15);
  EXPECT_EQ(spec.disturbance.disturbance.SignalBound(2), V2(6, 3));
  EXPECT_EQ(spec.disturbance.bound, V2(10, 10));  // declared bound kept as given
}

TEST(DisturbanceSpec, TorqueLevelWithModelErrorBound) {
  const ProblemSpec spec =
      Parse(R"({"level": "torque", "bound": [5, 2], "model_error_bound": [1, 0.5],
      "signals": [{"type": "sinusoid", "amplitude": [5, 2], "omega": 1}]})");
  EXPECT_EQ(spec.disturbance.disturbance.level, DisturbanceLevel::kTorque);
  EXPECT_EQ(spec.disturbance.bound, V2(5, 2));
  EXPECT_EQ(spec.disturbance.model_error_bound, V2(1, 0.5));
  EXPECT_EQ(spec.resolved["disturbance"]["level"], "torque");
  EXPECT_EQ(Values(spec.resolved["disturbance"]["model_error_bound"]),
            (std::vector<double>{1, 0.5}));
}

TEST(DisturbanceSpec, TorqueLevelDefaultsModelErrorBoundToZero) {
  const ProblemSpec spec = Parse(R"({"level": "torque", "bound": 1})");
  EXPECT_EQ(spec.disturbance.model_error_bound, V2(0, 0));
  EXPECT_EQ(Values(spec.resolved["disturbance"]["model_error_bound"]), (std::vector<double>{0, 0}));
}

TEST(DisturbanceSpec, ModelErrorBoundIsForTheTorqueLevelOnly) {
  EXPECT_TRUE(RejectsAt(WithDisturbance(R"({"level": "acceleration", "model_error_bound": 1})"),
                        "/disturbance/model_error_bound", {"applies to level \"torque\" only"}));
  EXPECT_TRUE(RejectsAt(WithDisturbance(R"({"model_error_bound": 1})"),
                        "/disturbance/model_error_bound", {"level \"torque\""}));
  EXPECT_TRUE(RejectsAt(WithDisturbance(R"({"level": "torque", "model_error_bound": [1, -1]})"),
                        "/disturbance/model_error_bound", {"expected values >= 0"}));
}

TEST(DisturbanceSpec, Errors) {
  EXPECT_TRUE(RejectsAt(WithDisturbance(R"({"bound": -1})"), "/disturbance/bound",
                        {"expected bounds >= 0"}));
  EXPECT_TRUE(RejectsAt(WithDisturbance(R"({"level": "jerk"})"), "/disturbance/level",
                        {"expected one of \"acceleration\" | \"torque\""}));
  EXPECT_TRUE(RejectsAt(WithDisturbance(R"({"signals": [{"type": "chirp"}]})"),
                        "/disturbance/signals/0/type", {"expected one of", "\"noise\""}));
  EXPECT_TRUE(RejectsAt(WithDisturbance(R"({"signals": [{"value": 1}]})"),
                        "/disturbance/signals/0/type", {"missing required field \"type\""}));
  EXPECT_TRUE(RejectsAt(WithDisturbance(R"({"signals": [3]})"), "/disturbance/signals/0",
                        {"expected an object", "found 3"}));
  EXPECT_TRUE(
      RejectsAt(WithDisturbance(R"({"signals": [{"type": "constant", "value": 1, "time": 2}]})"),
                "/disturbance/signals/0/time", {"unknown key \"time\""}));
}

}  // namespace
}  // namespace tsm
