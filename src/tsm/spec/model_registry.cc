#include "tsm/spec/model_registry.h"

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

std::shared_ptr<const Manipulator> ParseHong2002(const JsonNode& node, nlohmann::json& echo) {
  Hong2002Parameters p;
  Field(node, "m1", p.m1, echo);
  Field(node, "m2", p.m2, echo);
  Field(node, "g", p.g, echo);
  return AtNode(node, [&] { return std::make_shared<const Hong2002TwoLink>(p); });
}

std::shared_ptr<const Manipulator> ParsePlanar2R(const JsonNode& node, nlohmann::json& echo) {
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

}  // namespace

const std::vector<ModelEntry>& Models() {
  static const std::vector<ModelEntry> models = {
      {"hong2002_two_link", {"m1", "m2", "g"}, false, ParseHong2002},
      {"planar_2r", {"l1", "l2", "m1", "m2", "lc1", "lc2", "I1", "I2", "g"}, false, ParsePlanar2R},
      {"urdf",
       {"file", "base_link", "tip_link", "gravity", "link_scale", "joint_inertia", "locked_joints",
        "dynamics"},
       true,
       ParseUrdfPlant},
  };
  return models;
}

const ModelEntry* FindModel(const std::string& name) {
  for (const ModelEntry& m : Models()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::vector<std::string> ModelNames() {
  std::vector<std::string> names;
  for (const ModelEntry& m : Models()) names.push_back(m.name);
  return names;
}

}  // namespace tsm
