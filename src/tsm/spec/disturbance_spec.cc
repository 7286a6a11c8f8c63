#include "tsm/common/error.h"
#include "tsm/json/json_vec.h"
#include "tsm/spec/sections.h"

namespace tsm {
namespace {

std::shared_ptr<const DisturbanceSignal> ParseSignal(const JsonNode& node, int n,
                                                     nlohmann::json& echo) {
  const std::string type = node.At("type").Choice({"sinusoid", "constant", "step", "noise"});
  echo = nlohmann::json{{"type", type}};
  if (type == "sinusoid") {
    node.RequireKeys({"type", "amplitude", "omega", "phase"});
    const Vec a = node.At("amplitude").PerJoint(n), w = node.At("omega").PerJoint(n);
    const Vec phase = node.PerJointOr("phase", n, 0.0);
    echo["amplitude"] = ToJson(a);
    echo["omega"] = ToJson(w);
    echo["phase"] = ToJson(phase);
    return std::make_shared<const SinusoidDisturbance>(a, w, phase);
  }
  if (type == "constant") {
    node.RequireKeys({"type", "value"});
    const Vec v = node.At("value").PerJoint(n);
    echo["value"] = ToJson(v);
    return std::make_shared<const ConstantDisturbance>(v);
  }
  if (type == "step") {
    node.RequireKeys({"type", "value", "time"});
    const Vec v = node.At("value").PerJoint(n);
    const double time = node.At("time").Number();
    echo["value"] = ToJson(v);
    echo["time"] = time;
    return AtNode(node, [&] { return std::make_shared<const StepDisturbance>(v, time); });
  }
  node.RequireKeys({"type", "amplitude", "band_hz", "components", "seed"});
  const Vec a = node.At("amplitude").PerJoint(n);
  const JsonNode band = node.At("band_hz");
  const std::vector<double> f = band.Numbers();
  if (f.size() != 2) band.Expected("[f_low, f_high] in Hz");
  const int components =
      static_cast<int>(node.Has("components") ? node.At("components").Integer(1, 4096) : 16);
  const auto seed = node.Has("seed") ? node.At("seed").Integer(0, (1LL << 53)) : 0;
  echo["amplitude"] = ToJson(a);
  echo["band_hz"] = f;
  echo["components"] = components;
  echo["seed"] = seed;
  return AtNode(node, [&] {
    return std::make_shared<const BandLimitedNoise>(a, f[0], f[1], components,
                                                    static_cast<std::uint64_t>(seed));
  });
}

}  // namespace

DisturbanceSpec ParseDisturbance(const std::optional<JsonNode>& node, int n, nlohmann::json& echo) {
  DisturbanceSpec d;
  d.model_error_bound = Vec::Zero(n);
  echo = nlohmann::json::object();
  if (!node) {
    d.bound = Vec::Zero(n);
    echo = {{"level", "acceleration"},
            {"bound", ToJson(d.bound)},
            {"signals", nlohmann::json::array()}};
    return d;
  }
  node->RequireKeys({"level", "bound", "model_error_bound", "region_radius", "signals"});
  const std::string level =
      node->Has("level") ? node->At("level").Choice({"acceleration", "torque"}) : "acceleration";
  d.disturbance.level =
      level == "torque" ? DisturbanceLevel::kTorque : DisturbanceLevel::kAcceleration;
  echo["level"] = level;
  echo["signals"] = nlohmann::json::array();
  if (const auto signals = node->Find("signals")) {
    for (size_t k = 0; k < signals->ArraySize(); ++k) {
      nlohmann::json e;
      d.disturbance.signals.push_back(ParseSignal(signals->Element(k), n, e));
      echo["signals"].push_back(e);
    }
  }
  if (const auto w = node->Find("model_error_bound")) {
    if (level != "torque")
      w->Fail(
          "model_error_bound (ω, N·m) applies to level \"torque\" only; "
          "at level \"acceleration\" include F in \"bound\"");
    d.model_error_bound = w->PerJoint(n);
    for (int i = 0; i < n; ++i) {
      if (d.model_error_bound(i) < 0.0) w->Expected("values >= 0");
    }
  }
  if (const auto r = node->Find("region_radius")) {
    if (level != "torque") r->Fail("region_radius (rad) applies to level \"torque\" only");
    d.region_radius = r->PerJoint(n);
    for (int i = 0; i < n; ++i) {
      if (!(d.region_radius(i) >= 0.0)) r->Expected("values >= 0 rad");
    }
  }
  d.bound = node->Has("bound") ? node->At("bound").PerJoint(n) : d.disturbance.SignalBound(n);
  for (int i = 0; i < n; ++i) {
    if (d.bound(i) < 0.0) node->At("bound").Expected("bounds >= 0");
  }
  echo["bound"] = ToJson(d.bound);
  // Only where it is allowed, so that the resolved spec is itself a valid spec.
  if (level == "torque") echo["model_error_bound"] = ToJson(d.model_error_bound);
  return d;
}

}  // namespace tsm
