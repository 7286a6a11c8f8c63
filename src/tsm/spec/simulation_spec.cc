#include <algorithm>
#include <cmath>

#include "tsm/common/error.h"
#include "tsm/json/json_vec.h"
#include "tsm/spec/sections.h"

namespace tsm {
namespace {

void ParseIntegrator(const std::optional<JsonNode>& node, SimulationOptions& o,
                     nlohmann::json& echo) {
  const bool sampled = o.implementation == Implementation::kSampled;
  // Defaults that give converged metrics (README, "Convergence").
  o.dt = sampled ? std::min(1e-3, 1.0 / o.sample_rate_hz) : 1e-4;
  if (node) {
    node->RequireKeys({"method", "dt", "abs_tol", "rel_tol", "min_step"});
    if (const auto m = node->Find("method")) {
      o.method = m->Choice({"rk4", "dopri5"}) == "dopri5" ? IntegratorMethod::kDopri5
                                                          : IntegratorMethod::kRk4;
      if (sampled && o.method == IntegratorMethod::kDopri5) {
        m->Fail("the sampled implementation integrates between samples with \"rk4\" only");
      }
    }
    o.dt = node->NumberOr("dt", o.dt);
    o.abs_tol = node->NumberOr("abs_tol", o.abs_tol);
    o.rel_tol = node->NumberOr("rel_tol", o.rel_tol);
    o.min_step = node->NumberOr("min_step", o.min_step);
  }
  echo = {{"method", ToString(o.method)}, {"dt", o.dt}};
  if (o.method == IntegratorMethod::kDopri5) {
    echo["abs_tol"] = o.abs_tol;
    echo["rel_tol"] = o.rel_tol;
    echo["min_step"] = o.min_step;
  }
}

void ParseNoise(const std::optional<JsonNode>& node, int n, SimulationOptions& o,
                nlohmann::json& echo) {
  if (!node) return;
  if (o.implementation != Implementation::kSampled) {
    node->Fail(
        "measurement_noise needs \"implementation\": \"sampled\" (the continuous "
        "implementation has no measurements)");
  }
  node->RequireKeys({"q", "qdot", "seed"});
  o.noise_sigma_q = node->PerJointOr("q", n, 0.0);
  o.noise_sigma_qdot = node->PerJointOr("qdot", n, 0.0);
  o.noise_seed =
      static_cast<std::uint64_t>(node->Has("seed") ? node->At("seed").Integer(0, 1LL << 53) : 0);
  echo = {
      {"q", ToJson(o.noise_sigma_q)}, {"qdot", ToJson(o.noise_sigma_qdot)}, {"seed", o.noise_seed}};
}

// {"samples": n} or {"seconds": t}, whole or fractional.
void ParseDelay(const JsonNode& node, int n, ControllerHardwareOptions& h) {
  node.RequireKeys({"samples", "seconds"});
  if (node.Has("samples") == node.Has("seconds")) {
    node.Fail("give the delay as {\"samples\": n} or {\"seconds\": t}");
  }
  const bool samples = node.Has("samples");
  const JsonNode value = node.At(samples ? "samples" : "seconds");
  (samples ? h.delay_samples : h.delay_seconds) = value.Number();
  AtNode(value, [&] { h.Validate(n); });
}

void ParseVelocityEstimate(const JsonNode& node, ControllerHardwareOptions& h) {
  if (node.value().is_string()) {
    h.velocity_estimate = node.Choice({"measured", "backward_difference"}) == "measured"
                              ? VelocityEstimate::kMeasured
                              : VelocityEstimate::kBackwardDifference;
    return;
  }
  node.RequireKeys({"filter", "cutoff_hz", "lipschitz"});
  if (node.At("filter").Choice({"first_order", "levant"}) == "first_order") {
    h.velocity_estimate = VelocityEstimate::kFirstOrder;
    h.cutoff_hz = node.At("cutoff_hz").Number();
  } else {
    h.velocity_estimate = VelocityEstimate::kLevant;
    h.lipschitz = node.At("lipschitz").Number();
  }
}

}  // namespace

void ParseControllerHardware(const JsonNode& node, int n, SimulationOptions& o,
                             nlohmann::json& echo) {
  ControllerHardwareOptions& h = o.hardware;
  for (const char* key : {"delay", "quantization", "velocity_estimate", "torque_rate_limit"}) {
    if (node.Has(key) && o.implementation != Implementation::kSampled) {
      node.At(key).Fail(std::string(key) + " needs \"implementation\": \"sampled\"");
    }
  }
  if (o.implementation != Implementation::kSampled) return;
  if (const auto d = node.Find("delay")) ParseDelay(*d, n, h);
  if (const auto q = node.Find("quantization")) h.quantization = q->PerJoint(n);
  if (const auto v = node.Find("velocity_estimate")) ParseVelocityEstimate(*v, h);
  if (const auto r = node.Find("torque_rate_limit")) h.torque_rate_limit = r->PerJoint(n);
  const double period = 1.0 / o.sample_rate_hz;
  echo["delay"] = {{"samples", h.DelayIn(period)}, {"seconds", h.DelayIn(period) * period}};
  if (h.quantization.size() > 0) echo["quantization"] = ToJson(h.quantization);
  echo["velocity_estimate"] = ToString(h.velocity_estimate);
  if (h.velocity_estimate == VelocityEstimate::kFirstOrder) {
    echo["velocity_estimate"] = {{"filter", "first_order"}, {"cutoff_hz", h.cutoff_hz}};
  } else if (h.velocity_estimate == VelocityEstimate::kLevant) {
    echo["velocity_estimate"] = {{"filter", "levant"}, {"lipschitz", h.lipschitz}};
  }
  if (h.torque_rate_limit.size() > 0) echo["torque_rate_limit"] = ToJson(h.torque_rate_limit);
}

void ParseSimulation(const std::optional<JsonNode>& node, int n, ProblemSpec& spec,
                     nlohmann::json& echo) {
  SimulationOptions& o = spec.simulation;
  echo = nlohmann::json::object();
  std::optional<JsonNode> integrator, noise;
  if (node) {
    node->RequireKeys({"horizon", "implementation", "sample_rate_hz", "measurement_noise",
                       "integrator", "final_window", "hf_cutoff_hz", "record_interval",
                       "divergence_limit", "delay", "quantization", "velocity_estimate",
                       "torque_rate_limit"});
    o.horizon = node->NumberOr("horizon", o.horizon);
    if (const auto impl = node->Find("implementation")) {
      o.implementation = impl->Choice({"continuous", "sampled"}) == "sampled"
                             ? Implementation::kSampled
                             : Implementation::kContinuous;
    }
    if (o.implementation == Implementation::kSampled) {
      o.sample_rate_hz = node->At("sample_rate_hz").Number();
      AtNode(node->At("sample_rate_hz"),
             [&] { RequireOpenInterval("sample_rate_hz", o.sample_rate_hz, 0.0, 1e7); });
    } else if (const auto rate = node->Find("sample_rate_hz")) {
      rate->Fail("sample_rate_hz needs \"implementation\": \"sampled\"");
    }
    integrator = node->Find("integrator");
    noise = node->Find("measurement_noise");
    o.divergence_limit = node->NumberOr("divergence_limit", o.divergence_limit);
  }
  AtNode(node ? *node : JsonNode(echo, spec.file, "/simulation"),
         [&] { RequireOpenInterval("horizon", o.horizon, 0.0, 1e6); });
  echo["horizon"] = o.horizon;
  echo["implementation"] = ToString(o.implementation);
  if (o.implementation == Implementation::kSampled) echo["sample_rate_hz"] = o.sample_rate_hz;
  ParseIntegrator(integrator, o, echo["integrator"]);
  ParseNoise(noise, n, o, echo["measurement_noise"]);
  if (node) ParseControllerHardware(*node, n, o, echo);
  if (echo["measurement_noise"].is_null()) echo.erase("measurement_noise");
  spec.final_window = node ? node->NumberOr("final_window", 0.25 * o.horizon) : 0.25 * o.horizon;
  spec.hf_cutoff_hz = node ? node->NumberOr("hf_cutoff_hz", 50.0) : 50.0;
  spec.record_interval = node ? node->NumberOr("record_interval", 1e-3) : 1e-3;
  echo["final_window"] = spec.final_window;
  echo["hf_cutoff_hz"] = spec.hf_cutoff_hz;
  echo["record_interval"] = spec.record_interval;
  echo["divergence_limit"] = o.divergence_limit;
  const JsonNode where = node ? *node : JsonNode(echo, spec.file, "/simulation");
  AtNode(where, [&] {
    RequireOpenInterval("final_window", spec.final_window, 0.0, o.horizon + 1e-12);
    RequireGreater("hf_cutoff_hz", spec.hf_cutoff_hz, 0.0);
    RequireAtLeast("record_interval", spec.record_interval, 0.0);
    o.Validate();
    o.hardware.Validate(n);
  });
}

}  // namespace tsm
