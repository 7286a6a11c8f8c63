#include "tsm/spec/gains_spec.h"

#include "tsm/control/law_registry.h"
#include "tsm/control/sliding_surface.h"
#include "tsm/json/json_node.h"
#include "tsm/json/json_vec.h"
#include "tsm/spec/design_spec.h"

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

GainsDocument LoadGainsDocument(const std::string& path) { return {ReadJsonFile(path), path}; }

StoredGains ReadGainsFile(const std::string& path, int dof, const std::string& dof_origin) {
  return ReadGains(LoadGainsDocument(path), dof, dof_origin);
}

StoredGains ReadGains(const GainsDocument& doc, int dof, const std::string& dof_origin) {
  const JsonNode root(doc.json, doc.source);
  StoredGains out;
  // Files without "law" predate other tuned laws: they hold continuous_tsm.
  const std::string law = root.Has("law") ? root.At("law").Choice(LawNames()) : "continuous_tsm";
  if (root.Has("spec")) out.spec = root.At("spec").String();
  if (root.Has("version")) out.version = root.At("version").String();
  const std::vector<std::string> names = GainNames(law);
  const JsonNode gains = root.At("gains");
  gains.RequireKeys(names);
  std::string origin = dof_origin;
  if (dof == 0) {  // the file's own joint count: its first gain's
    const JsonNode first = gains.At(names.front());
    if (!first.value().is_array() || first.ArraySize() == 0 ||
        first.ArraySize() > static_cast<size_t>(kMaxDof)) {
      first.Expected("a list of 1 to " + std::to_string(kMaxDof) + " values, one per joint");
    }
    dof = static_cast<int>(first.ArraySize());
    origin = "as many as " + names.front() + " has";
  }
  auto get = [&](const std::string& key) {
    const JsonNode node = gains.At(key);
    if (!node.value().is_array() || static_cast<int>(node.ArraySize()) != dof) {
      node.Expected(std::to_string(dof) + " values (" + origin + ")");
    }
    return node.PerJoint(dof);
  };
  out.gains = Gains{law, {}, Vec(), Vec()};
  Gains& g = out.gains;
  for (const std::string& name : names) g.Set(name, get(name));  // descriptor order
  AtNode(gains, [&] {
    FindLaw(law)->factory(g.law_gains);
    SlidingSurface(g.beta, g.gamma);
  });
  return out;
}

void ApplyGainsFile(const std::string& path, ProblemSpec& spec) {
  ApplyGains(LoadGainsDocument(path), spec);
}

void ApplyGains(const GainsDocument& doc, ProblemSpec& spec) {
  const std::string joints = std::to_string(spec.dof);
  const Gains g =
      ReadGains(doc, spec.dof, "the spec " + spec.file + " has " + joints + " joints").gains;
  spec = WithGains(spec, g);
  nlohmann::json controller = GainsJson(g);
  controller["law"] = g.law;
  controller["gains_file"] = doc.source;
  spec.resolved["controller"] = controller;
}

}  // namespace tsm
