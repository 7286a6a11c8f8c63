#include <algorithm>

#include "tsm/common/error.h"
#include "tsm/control/law_registry.h"
#include "tsm/json/json_vec.h"
#include "tsm/spec/sections.h"

namespace tsm {
namespace {

// "law", the surface's beta and gamma, and every registered law's parameters
// (a spec may carry several laws' gains, e.g. for `simulate --law`).
std::vector<std::string> ControllerKeys() {
  std::vector<std::string> keys = {"law", "beta", "gamma"};
  for (const std::string& name : LawParameterNames()) keys.push_back(name);
  return keys;
}

void RejectUnknownKeys(const JsonNode& node, const LawDescriptor& law) {
  const std::vector<std::string> keys = ControllerKeys();
  for (auto it = node.value().begin(); it != node.value().end(); ++it) {
    if (std::find(keys.begin(), keys.end(), it.key()) != keys.end()) continue;
    std::string list;
    for (const std::string& key : keys) list += (list.empty() ? "" : ", ") + key;
    node.At(it.key()).Fail("unknown key \"" + it.key() + "\" (law " + law.name + " takes " +
                           law.ParameterList() + " with beta, gamma; allowed here: " + list + ")");
  }
}

}  // namespace

ControllerSpec ParseController(const JsonNode& node, int n, nlohmann::json& echo) {
  if (!node.value().is_object()) node.Expected("an object");
  ControllerSpec c;
  c.law = node.At("law").Choice(LawNames());
  RejectUnknownKeys(node, *FindLaw(c.law));
  echo = nlohmann::json{{"law", c.law}};
  c.beta = node.At("beta").PerJoint(n);
  c.gamma = node.At("gamma").PerJoint(n);
  echo["beta"] = ToJson(c.beta);
  echo["gamma"] = ToJson(c.gamma);
  for (const std::string& name : LawParameterNames()) {
    const auto field = node.Find(name);
    if (!field) continue;
    const Vec v = field->PerJoint(n);
    AtNode(*field, [&] { FindLawParameter(name)->CheckAll(v); });  // the declared range
    c.gains[name] = v;
    echo[name] = ToJson(v);
  }
  return c;
}

}  // namespace tsm
