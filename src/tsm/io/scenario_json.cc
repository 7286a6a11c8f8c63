#include "tsm/io/scenario_json.h"

#include "tsm/json/json_file.h"
#include "tsm/json/json_node.h"
#include "tsm/json/json_vec.h"

namespace tsm {
namespace {

void ReadSteps(const JsonNode& node, int dof, Realisation& s) {
  if (static_cast<int>(node.ArraySize()) != dof)
    node.Expected(std::to_string(dof) + " staircases, one per joint");
  for (int i = 0; i < dof; ++i) {
    const JsonNode joint = node.Element(i);
    joint.RequireKeys({"times", "values"});
    s.step_times.push_back(joint.At("times").Numbers());
    s.step_values.push_back(joint.At("values").Numbers());
  }
}

void ReadDisturbance(const JsonNode& node, int dof, Realisation& s) {
  node.RequireKeys({"steps", "sine"});
  if (const auto steps = node.Find("steps")) ReadSteps(*steps, dof, s);
  if (const auto sine = node.Find("sine")) {
    sine->RequireKeys({"amplitude", "omega", "phase"});
    s.sine_amplitude = sine->At("amplitude").PerJoint(dof);
    s.sine_omega = sine->At("omega").PerJoint(dof);
    s.sine_phase = sine->At("phase").PerJoint(dof);
  }
}

Realisation ReadScenario(const JsonNode& node, int dof) {
  node.RequireKeys({"link_factors", "q0_offset", "qdot0_offset", "noise", "disturbance"});
  Realisation s;
  s.link_factors = node.At("link_factors").PerJoint(dof);
  s.q0_offset = node.At("q0_offset").PerJoint(dof);
  s.qdot0_offset = node.At("qdot0_offset").PerJoint(dof);
  if (const auto noise = node.Find("noise")) {
    noise->RequireKeys({"sigma_q", "sigma_qdot", "seed"});
    s.noise_sigma_q = noise->At("sigma_q").PerJoint(dof);
    s.noise_sigma_qdot = noise->At("sigma_qdot").PerJoint(dof);
    s.noise_seed = static_cast<std::uint64_t>(
        noise->At("seed").Integer(0, static_cast<long long>(kMaxScenarioSeed)));
  }
  if (const auto d = node.Find("disturbance")) ReadDisturbance(*d, dof, s);
  AtNode(node, [&] { s.Validate(dof); });
  return s;
}

}  // namespace

nlohmann::json ToJson(const Realisation& s) {
  nlohmann::json j{{"link_factors", ToJson(s.link_factors)},
                   {"q0_offset", ToJson(s.q0_offset)},
                   {"qdot0_offset", ToJson(s.qdot0_offset)}};
  if (s.noise_sigma_q.size() || s.noise_sigma_qdot.size()) {
    const int n = s.dof();
    j["noise"] = {
        {"sigma_q", ToJson(s.noise_sigma_q.size() ? s.noise_sigma_q : Vec(Vec::Zero(n)))},
        {"sigma_qdot", ToJson(s.noise_sigma_qdot.size() ? s.noise_sigma_qdot : Vec(Vec::Zero(n)))},
        {"seed", s.noise_seed}};
  }
  nlohmann::json d = nlohmann::json::object();
  if (!s.step_times.empty()) {
    nlohmann::json steps = nlohmann::json::array();
    for (size_t i = 0; i < s.step_times.size(); ++i)
      steps.push_back({{"times", s.step_times[i]}, {"values", s.step_values[i]}});
    d["steps"] = steps;
  }
  if (s.sine_amplitude.size()) {
    d["sine"] = {{"amplitude", ToJson(s.sine_amplitude)},
                 {"omega", ToJson(s.sine_omega)},
                 {"phase", ToJson(s.sine_phase)}};
  }
  j["disturbance"] = d;
  return j;
}

Realisation ReadScenarioFile(const std::string& path, int dof) {
  return ScenarioFromJson(ReadJsonFile(path), path, dof);
}

Realisation ScenarioFromJson(const nlohmann::json& doc, const std::string& source, int dof) {
  const JsonNode root(doc, source);
  if (!doc.is_object() || !doc.contains("scenario"))
    root.Expected("a scenario document (an object with a \"scenario\" key, as falsify writes)");
  return ReadScenario(root.At("scenario"), dof);
}

}  // namespace tsm
