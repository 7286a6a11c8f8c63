// Tests for the "simulation" section of a problem spec: implementations,
// integrator, measurement noise and the range checks.
#include <gtest/gtest.h>

#include "spec_test_util.h"
#include "tsm/spec/problem_spec.h"

namespace tsm {
namespace {

using spec_test::Fig4;
using spec_test::RejectsAt;
using spec_test::V2;

nlohmann::json WithSimulation(const std::string& simulation) {
  nlohmann::json j = Fig4();
  j["simulation"] = nlohmann::json::parse(simulation);
  return j;
}

ProblemSpec Parse(const std::string& simulation) {
  return ParseProblemSpec(WithSimulation(simulation), "sim.json");
}

TEST(SimulationSpec, Sampled) {
  const ProblemSpec spec =
      Parse(R"({"horizon": 2, "implementation": "sampled", "sample_rate_hz": 500})");
  EXPECT_EQ(spec.simulation.implementation, Implementation::kSampled);
  EXPECT_DOUBLE_EQ(spec.simulation.sample_rate_hz, 500.0);
  EXPECT_DOUBLE_EQ(spec.simulation.dt, 1e-3);  // default sub-step: min(1 ms, sample period)
  EXPECT_EQ(spec.resolved["simulation"]["implementation"], "sampled");
  EXPECT_DOUBLE_EQ(spec.resolved["simulation"]["sample_rate_hz"].get<double>(), 500.0);
  const ProblemSpec fast =
      Parse(R"({"horizon": 2, "implementation": "sampled", "sample_rate_hz": 4000})");
  EXPECT_DOUBLE_EQ(fast.simulation.dt, 1.0 / 4000);
}

TEST(SimulationSpec, SampledNeedsARate) {
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"implementation": "sampled"})"),
                        "/simulation/sample_rate_hz",
                        {"missing required field \"sample_rate_hz\""}));
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"sample_rate_hz": 1000})"), "/simulation/sample_rate_hz",
                        {"needs \"implementation\": \"sampled\""}));
}

TEST(SimulationSpec, SampleRateMustBePositive) {
  for (const char* rate : {"0", "-5"}) {
    EXPECT_TRUE(RejectsAt(
        WithSimulation(std::string(R"({"implementation": "sampled", "sample_rate_hz": )") + rate +
                       "}"),
        "/simulation/sample_rate_hz", {"sample_rate_hz", "outside the allowed range"}))
        << rate;
  }
}

TEST(SimulationSpec, MeasurementNoise) {
  const ProblemSpec spec = Parse(R"({"implementation": "sampled", "sample_rate_hz": 1000,
      "measurement_noise": {"q": 1e-4, "qdot": [1e-3, 2e-3], "seed": 9}})");
  EXPECT_EQ(spec.simulation.noise_sigma_q, V2(1e-4, 1e-4));
  EXPECT_EQ(spec.simulation.noise_sigma_qdot, V2(1e-3, 2e-3));
  EXPECT_EQ(spec.simulation.noise_seed, 9u);
  EXPECT_EQ(spec.resolved["simulation"]["measurement_noise"]["seed"], 9);
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"implementation": "sampled", "sample_rate_hz": 1000,
      "measurement_noise": {"q": -1}})"),
                        "/simulation/measurement_noise/q", {"measurement_noise.q", ">= 0"}));
}

TEST(SimulationSpec, MeasurementNoiseIsRejectedForTheContinuousImplementation) {
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"measurement_noise": {"q": 1e-4}})"),
                        "/simulation/measurement_noise",
                        {"needs \"implementation\": \"sampled\"", "continuous"}));
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"implementation": "continuous",
                                           "measurement_noise": {"q": 1e-4}})"),
                        "/simulation/measurement_noise", {"\"sampled\""}));
}

TEST(SimulationSpec, ControllerHardware) {
  const ProblemSpec spec = Parse(R"({"implementation": "sampled", "sample_rate_hz": 500,
      "delay": {"seconds": 0.004}, "quantization": [1e-4, 2e-4],
      "velocity_estimate": {"filter": "first_order", "cutoff_hz": 40},
      "torque_rate_limit": 1e4})");
  const ControllerHardwareOptions& h = spec.simulation.hardware;
  EXPECT_EQ(h.delay_seconds, 0.004);
  EXPECT_DOUBLE_EQ(h.DelayIn(1.0 / 500.0), 2.0);  // 4 ms at 500 Hz
  EXPECT_EQ(h.quantization, V2(1e-4, 2e-4));
  EXPECT_EQ(h.velocity_estimate, VelocityEstimate::kFirstOrder);
  EXPECT_DOUBLE_EQ(h.cutoff_hz, 40.0);
  EXPECT_EQ(h.torque_rate_limit, V2(1e4, 1e4));
  const nlohmann::json& echo = spec.resolved["simulation"];
  EXPECT_EQ(echo["delay"]["samples"], 2);
  EXPECT_EQ(echo["velocity_estimate"]["filter"], "first_order");
  const ProblemSpec plain = Parse(R"({"implementation": "sampled", "sample_rate_hz": 500})");
  EXPECT_TRUE(plain.simulation.hardware.Ideal());
  EXPECT_EQ(plain.resolved["simulation"]["velocity_estimate"], "measured");
}

TEST(SimulationSpec, ControllerHardwareErrors) {
  const std::string sampled = R"({"implementation": "sampled", "sample_rate_hz": 1000, )";
  EXPECT_TRUE(RejectsAt(WithSimulation(sampled + R"("delay": {"seconds": -0.0015}})"),
                        "/simulation/delay/seconds", {"allowed range", "-0.0015"}));
  EXPECT_TRUE(RejectsAt(WithSimulation(sampled + R"("delay": {"samples": 1e7}})"),
                        "/simulation/delay/samples", {"allowed range", "10000000"}));
  EXPECT_TRUE(RejectsAt(WithSimulation(sampled + R"("delay": {"samples": 1, "seconds": 0.001}})"),
                        "/simulation/delay", {"{\"samples\": n} or {\"seconds\": t}"}));
  EXPECT_TRUE(RejectsAt(WithSimulation(sampled + R"("quantization": [1e-4, 0]})"),
                        "/simulation/quantization", {"simulation.quantization", "> 0"}));
  EXPECT_TRUE(RejectsAt(WithSimulation(sampled + R"("velocity_estimate": {"filter": "kalman"}})"),
                        "/simulation/velocity_estimate/filter", {"first_order", "levant"}));
  EXPECT_TRUE(RejectsAt(WithSimulation(sampled + R"("velocity_estimate": {"filter": "levant"}})"),
                        "/simulation/velocity_estimate/lipschitz", {"lipschitz"}));
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"torque_rate_limit": 100})"),
                        "/simulation/torque_rate_limit",
                        {"needs \"implementation\": \"sampled\""}));
}

TEST(SimulationSpec, Integrator) {
  const ProblemSpec spec = Parse(R"({"horizon": 1, "integrator": {"method": "dopri5",
      "dt": 0.01, "abs_tol": 1e-9, "rel_tol": 1e-8, "min_step": 1e-7}})");
  EXPECT_EQ(spec.simulation.method, IntegratorMethod::kDopri5);
  EXPECT_DOUBLE_EQ(spec.simulation.dt, 0.01);
  EXPECT_DOUBLE_EQ(spec.simulation.abs_tol, 1e-9);
  EXPECT_DOUBLE_EQ(spec.simulation.rel_tol, 1e-8);
  EXPECT_DOUBLE_EQ(spec.simulation.min_step, 1e-7);
  const nlohmann::json& echo = spec.resolved["simulation"]["integrator"];
  EXPECT_EQ(echo["method"], "dopri5");
  EXPECT_DOUBLE_EQ(echo["min_step"].get<double>(), 1e-7);
  // RK4 has no tolerances to echo.
  const ProblemSpec rk4 = Parse(R"({"integrator": {"method": "rk4", "dt": 2e-4}})");
  EXPECT_FALSE(rk4.resolved["simulation"]["integrator"].contains("abs_tol"));
  EXPECT_DOUBLE_EQ(rk4.simulation.dt, 2e-4);
}

TEST(SimulationSpec, IntegratorErrors) {
  for (const char* dt : {"0", "-1e-3"}) {
    EXPECT_TRUE(RejectsAt(WithSimulation(std::string(R"({"integrator": {"dt": )") + dt + "}}"),
                          "/simulation/integrator/dt",
                          {"integrator.dt", "outside the allowed range"}))
        << dt;
  }
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"horizon": 1, "integrator": {"dt": 2}})"),
                        "/simulation/integrator/dt", {"integrator.dt"}));
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"integrator": {"method": "euler"}})"),
                        "/simulation/integrator/method", {"expected one of \"rk4\" | \"dopri5\""}));
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"implementation": "sampled", "sample_rate_hz": 100,
                                           "integrator": {"method": "dopri5"}})"),
                        "/simulation/integrator/method", {"\"rk4\" only"}));
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"integrator": {"steps": 3}})"),
                        "/simulation/integrator/steps", {"unknown key \"steps\""}));
}

TEST(SimulationSpec, HorizonMustBePositive) {
  for (const char* horizon : {"0", "-1"}) {
    EXPECT_TRUE(RejectsAt(WithSimulation(std::string(R"({"horizon": )") + horizon + "}"),
                          "/simulation/horizon", {"horizon", "outside the allowed range (0, "}))
        << horizon;
  }
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"horizon": "6"})"), "/simulation/horizon",
                        {"expected a number", "the string \"6\""}));
}

TEST(SimulationSpec, OtherOptions) {
  const ProblemSpec spec = Parse(R"({"horizon": 2, "final_window": 0.5, "hf_cutoff_hz": 20,
      "record_interval": 0.01, "divergence_limit": 100})");
  EXPECT_DOUBLE_EQ(spec.final_window, 0.5);
  EXPECT_DOUBLE_EQ(spec.hf_cutoff_hz, 20);
  EXPECT_DOUBLE_EQ(spec.record_interval, 0.01);
  EXPECT_DOUBLE_EQ(spec.simulation.divergence_limit, 100);
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"horizon": 2, "final_window": 3})"),
                        "/simulation/final_window", {"final_window"}));
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"hf_cutoff_hz": 0})"), "/simulation/hf_cutoff_hz",
                        {"hf_cutoff_hz", "> 0"}));
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"record_interval": -1})"), "/simulation/record_interval",
                        {"record_interval", ">= 0"}));
  EXPECT_TRUE(RejectsAt(WithSimulation(R"({"implementation": "hybrid"})"),
                        "/simulation/implementation", {"\"continuous\" | \"sampled\""}));
}

}  // namespace
}  // namespace tsm
