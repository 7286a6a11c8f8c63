#include "tsm/common/error.h"
#include "tsm/spec/json_vec.h"
#include "tsm/spec/sections.h"

namespace tsm {
namespace {

std::optional<Vec> OptionalPerJoint(const JsonNode& node, const char* key, int n,
                                    nlohmann::json& echo) {
  const auto field = node.Find(key);
  if (!field) return std::nullopt;
  Vec v = field->PerJoint(n);
  echo[key] = ToJson(v);
  return v;
}

}  // namespace

ControllerSpec ParseController(const JsonNode& node, int n, nlohmann::json& echo) {
  node.RequireKeys({"law", "k1", "k2", "rho", "k", "epsilon", "beta", "gamma"});
  ControllerSpec c;
  c.law = node.At("law").Choice({"discontinuous_tsm", "boundary_layer_tsm", "continuous_tsm"});
  echo = nlohmann::json{{"law", c.law}};
  c.beta = node.At("beta").PerJoint(n);
  c.gamma = node.At("gamma").PerJoint(n);
  echo["beta"] = ToJson(c.beta);
  echo["gamma"] = ToJson(c.gamma);
  c.k1 = OptionalPerJoint(node, "k1", n, echo);
  c.k2 = OptionalPerJoint(node, "k2", n, echo);
  c.rho = OptionalPerJoint(node, "rho", n, echo);
  c.k = OptionalPerJoint(node, "k", n, echo);
  c.epsilon = OptionalPerJoint(node, "epsilon", n, echo);
  return c;
}

}  // namespace tsm
