#include <algorithm>
#include <filesystem>
#include <map>

#include "tsm/common/error.h"
#include "tsm/json/json_vec.h"
#include "tsm/model/frictional_manipulator.h"
#include "tsm/model/urdf_manipulator.h"
#include "tsm/spec/model_registry.h"
#include "tsm/spec/sections.h"

namespace tsm {
namespace {

// Every value > 0 (or >= 0 when `allow_zero`), one per joint.
Vec Positive(const JsonNode& node, int n, bool allow_zero) {
  const Vec v = node.PerJoint(n);
  for (int i = 0; i < n; ++i) {
    if (allow_zero ? !(v(i) >= 0.0) : !(v(i) > 0.0)) {
      node.Expected(allow_zero ? "values >= 0" : "values > 0");
    }
  }
  return v;
}

// `key` of `node` by Positive, or n zeros when absent.
Vec Positive(const JsonNode& node, int n, bool allow_zero, const char* key) {
  const auto v = node.Find(key);
  return v ? Positive(*v, n, allow_zero) : Vec::Zero(n);
}

// "file" is relative to the folder of the spec that names it.
std::string ResolveFile(const JsonNode& node) {
  const std::filesystem::path file = node.String();
  if (file.empty()) node.Expected("a URDF file name");
  if (file.is_absolute()) return file.string();
  return (std::filesystem::path(node.file()).parent_path() / file).lexically_normal().string();
}

// "locked_joints": {"name": position, ...} for moving joints off the chain.
std::map<std::string, double> LockedPositions(const JsonNode& node) {
  std::map<std::string, double> positions;
  if (!node.value().is_object()) node.Expected("an object {\"joint name\": position in rad}");
  for (const auto& item : node.value().items())
    positions[item.key()] = node.At(item.key()).Number();
  return positions;
}

}  // namespace

std::shared_ptr<const Manipulator> ParseUrdfPlant(const JsonNode& node, nlohmann::json& echo) {
  UrdfOptions options;
  options.base_link = node.At("base_link").String();
  options.tip_link = node.At("tip_link").String();
  options.gravity = Vec::Zero(3);
  options.gravity(2) = -9.81;
  if (const auto g = node.Find("gravity")) {
    const std::vector<double> v = g->Numbers();
    if (v.size() != 3) g->Expected("3 numbers [x, y, z] in m/s²");
    options.gravity = Eigen::Map<const Vec>(v.data(), 3);
  }
  if (const auto l = node.Find("locked_joints")) options.locked_positions = LockedPositions(*l);
  if (const auto d = node.Find("dynamics")) {
    if (d->Choice({"tsm", "kdl"}) == "kdl") options.dynamics = UrdfDynamics::kKdl;
  }
  const auto j = node.Find("joint_inertia");
  if (j && j->value().is_string()) {
    if (j->Choice({"from_transmissions"}) == "from_transmissions") {
      options.joint_inertia_from_file = true;
    }
  }
  const std::string path = ResolveFile(node.At("file"));
  std::shared_ptr<UrdfManipulator> model = AtNode(node, [&] {
    return std::shared_ptr<UrdfManipulator>(UrdfManipulator::FromFile(path, options));
  });
  const int n = model->dof();
  if (j && !j->value().is_string()) {
    options.joint_inertia = Positive(*j, n, /*allow_zero=*/true);
    model = AtNode(node, [&] {
      return std::shared_ptr<UrdfManipulator>(
          UrdfManipulator::FromString(model->xml(), path, options));
    });
  }
  echo["file"] = node.At("file").String();
  echo["base_link"] = options.base_link;
  echo["tip_link"] = options.tip_link;
  echo["gravity"] = ToJson(options.gravity);
  echo["joint_inertia"] = ToJson(model->joint_inertia());
  // Echoed only when not the default, so that the identity of studies made
  // before the own algorithms is unchanged.
  if (options.dynamics == UrdfDynamics::kKdl) echo["dynamics"] = "kdl";
  if (!model->urdf_chain().locked.empty()) {
    nlohmann::json locked = nlohmann::json::object();
    for (const LockedJoint& l : model->urdf_chain().locked) locked[l.name] = l.position;
    echo["locked_joints"] = locked;
  }
  const Vec scale =
      node.Has("link_scale") ? Positive(node.At("link_scale"), n, false) : Vec::Ones(n);
  echo["link_scale"] = ToJson(scale);
  if (const auto m = node.Find("mujoco")) echo["mujoco"] = m->value();  // read by SelectEngine
  if (scale == Vec::Ones(n)) return model;
  return AtNode(node,
                [&] { return std::shared_ptr<const Manipulator>(model->WithScaledLinks(scale)); });
}

void AddModelWarnings(const Manipulator& model, std::vector<std::string>& warnings) {
  const auto* urdf = dynamic_cast<const UrdfManipulator*>(&RigidPart(model));
  if (!urdf) return;
  std::vector<std::string> found;
  const UrdfChain& c = urdf->urdf_chain();
  for (const std::string& j : c.unlimited) {
    found.push_back(urdf->source() + ": joint '" + j +
                    "' is revolute without <limit>: taken as unlimited");
  }
  for (const std::string& w : c.warnings) found.push_back(urdf->source() + ": " + w);
  for (const std::string& w : found) {
    if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
  }
}

namespace {

// "friction": {"viscous", "coulomb", "offset", "coulomb_velocity"}, each per
// joint (default 0), around the rigid model; echoed only when given, so
// that the resolved spec of a model without it is what it was before.
std::shared_ptr<const Manipulator> WithFriction(const JsonNode& node,
                                                std::shared_ptr<const Manipulator> rigid,
                                                nlohmann::json& echo) {
  const auto f = node.Find("friction");
  if (!f) return rigid;
  f->RequireKeys({"viscous", "coulomb", "offset", "coulomb_velocity"});
  const int n = rigid->dof();
  Friction friction;
  friction.viscous = Positive(*f, n, /*allow_zero=*/true, "viscous");
  friction.coulomb = Positive(*f, n, /*allow_zero=*/true, "coulomb");
  friction.offset = f->PerJointOr("offset", n, 0.0);
  friction.coulomb_velocity = Positive(*f, n, /*allow_zero=*/true, "coulomb_velocity");
  echo["friction"] = {{"viscous", ToJson(friction.viscous)},
                      {"coulomb", ToJson(friction.coulomb)},
                      {"offset", ToJson(friction.offset)},
                      {"coulomb_velocity", ToJson(friction.coulomb_velocity)}};
  return AtNode(node, [&] {
    return std::shared_ptr<const Manipulator>(
        std::make_shared<const FrictionalManipulator>(std::move(rigid), friction));
  });
}

std::shared_ptr<const Manipulator> ParseRigid(const JsonNode& node, bool allow_torque_limit,
                                              nlohmann::json& echo) {
  const ModelEntry& model = *FindModel(node.At("model").Choice(ModelNames()));
  echo = nlohmann::json::object();
  echo["model"] = model.name;
  std::vector<std::string> keys = {"model", "friction"};
  if (allow_torque_limit) keys.insert(keys.end(), {"torque_limit", "engine"});
  if (allow_torque_limit && model.mujoco) keys.push_back("mujoco");
  keys.insert(keys.end(), model.keys.begin(), model.keys.end());
  node.RequireKeys(keys);
  return model.parse(node, echo);
}

}  // namespace

std::shared_ptr<const Manipulator> ParseManipulator(const JsonNode& node, bool allow_torque_limit,
                                                    nlohmann::json& echo) {
  return WithFriction(node, ParseRigid(node, allow_torque_limit, echo), echo);
}

UrdfModelSection ParseUrdfModelSection(const JsonNode& node, const std::string& purpose,
                                       nlohmann::json& echo, std::vector<std::string>& warnings) {
  if (node.At("model").String() != "urdf") {
    node.At("model").Fail(purpose + " needs a URDF model (\"model\": \"urdf\")");
  }
  UrdfModelSection out;
  out.model = ParseManipulator(node, /*allow_torque_limit=*/false, echo);
  out.urdf = dynamic_cast<const UrdfManipulator*>(&RigidPart(*out.model));
  AddModelWarnings(*out.model, warnings);
  return out;
}

}  // namespace tsm
