#include "tsm/common/error.h"
#include "tsm/model/hong2002_two_link.h"
#include "tsm/model/planar_2r.h"
#include "tsm/spec/sections.h"

namespace tsm {
namespace {

// Reads `key` (default `fallback`) into `value` and echoes it.
void Field(const JsonNode& node, const char* key, double& value, nlohmann::json& echo) {
  value = node.NumberOr(key, value);
  echo[key] = value;
}

}  // namespace

std::shared_ptr<const Manipulator> ParseManipulator(const JsonNode& node, bool allow_torque_limit,
                                                    nlohmann::json& echo) {
  const std::string model = node.At("model").Choice({"hong2002_two_link", "planar_2r"});
  echo = nlohmann::json::object();
  echo["model"] = model;
  std::vector<std::string> keys = {"model"};
  if (allow_torque_limit) keys.push_back("torque_limit");
  if (model == "hong2002_two_link") {
    for (const char* k : {"m1", "m2", "g"}) keys.push_back(k);
    node.RequireKeys(keys);
    Hong2002Parameters p;
    Field(node, "m1", p.m1, echo);
    Field(node, "m2", p.m2, echo);
    Field(node, "g", p.g, echo);
    return AtNode(node, [&] { return std::make_shared<const Hong2002TwoLink>(p); });
  }
  for (const char* k : {"l1", "l2", "m1", "m2", "lc1", "lc2", "I1", "I2", "g"}) keys.push_back(k);
  node.RequireKeys(keys);
  Planar2RParameters p;
  Field(node, "l1", p.l1, echo);
  Field(node, "l2", p.l2, echo);
  Field(node, "m1", p.m1, echo);
  Field(node, "m2", p.m2, echo);
  Field(node, "lc1", p.lc1, echo);
  Field(node, "lc2", p.lc2, echo);
  Field(node, "I1", p.I1, echo);
  Field(node, "I2", p.I2, echo);
  Field(node, "g", p.g, echo);
  return AtNode(node, [&] { return std::make_shared<const Planar2R>(p); });
}

}  // namespace tsm
