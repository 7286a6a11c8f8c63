#include "tsm/spec/gains_spec.h"

#include "tsm/control/law_registry.h"
#include "tsm/control/sliding_surface.h"
#include "tsm/spec/design_spec.h"
#include "tsm/spec/json_node.h"
#include "tsm/spec/json_vec.h"

namespace tsm {

std::vector<std::string> GainNames(const std::string& law) {
  std::vector<std::string> names = FindLaw(law)->ParameterNames();
  names.push_back("beta");
  names.push_back("gamma");
  return names;
}

nlohmann::json GainsJson(const Gains& g) {
  nlohmann::json out = nlohmann::json::object();
  for (const std::string& name : GainNames(g.law)) out[name] = ToJson(g.Get(name));
  return out;
}

void ApplyGainsFile(const std::string& path, ProblemSpec& spec) {
  const nlohmann::json json = ReadJsonFile(path);
  const JsonNode root(json, path);
  // Files without "law" predate other tuned laws: they hold continuous_tsm.
  const std::string law = root.Has("law") ? root.At("law").Choice(LawNames()) : "continuous_tsm";
  const std::vector<std::string> names = GainNames(law);
  const JsonNode gains = root.At("gains");
  gains.RequireKeys(names);
  auto get = [&](const std::string& key) {
    const JsonNode node = gains.At(key);
    if (!node.value().is_array() || static_cast<int>(node.ArraySize()) != spec.dof) {
      node.Expected(std::to_string(spec.dof) + " values (the spec " + spec.file + " has " +
                    std::to_string(spec.dof) + " joints)");
    }
    return node.PerJoint(spec.dof);
  };
  Gains g{law, {}, Vec(), Vec()};
  for (const std::string& name : names) g.Set(name, get(name));  // descriptor order
  ProblemSpec s = WithGains(spec, g);
  AtNode(gains, [&] {
    FindLaw(law)->factory(g.law_gains);
    SlidingSurface(g.beta, g.gamma);
  });
  spec = s;
  nlohmann::json controller = GainsJson(g);
  controller["law"] = law;
  controller["gains_file"] = path;
  spec.resolved["controller"] = controller;
}

}  // namespace tsm
