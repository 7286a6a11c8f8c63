#include "tsm/spec/engine_spec.h"

#include "tsm/common/error.h"
#include "tsm/json/json_node.h"
#include "tsm/json/spec_error.h"
#include "tsm/model/frictional_manipulator.h"
#include "tsm/model/urdf_manipulator.h"
#include "tsm/sim/mujoco_engine.h"

namespace tsm {
namespace {

// plant.mujoco: the MuJoCo compile options (docs/mujoco.md).
MujocoOptions ParseMujocoOptions(const ProblemSpec& spec) {
  MujocoOptions o;
  o.timestep = spec.simulation.dt;  // the step runs take: no per-run copy of the model
  const nlohmann::json& plant = spec.resolved.at("plant");
  if (!plant.contains("mujoco")) return o;
  const JsonNode node(plant.at("mujoco"), spec.file, "/plant/mujoco");
  node.RequireKeys({"inertials", "balance_inertia", "bound_mass", "bound_inertia"});
  if (const auto inertials = node.Find("inertials")) {
    o.inertials = inertials->Choice({"model", "urdf"}) == "model" ? MujocoInertials::kModel
                                                                  : MujocoInertials::kCompiled;
  }
  if (const auto b = node.Find("balance_inertia")) o.balance_inertia = b->Bool();
  o.bound_mass = node.NumberOr("bound_mass", o.bound_mass);
  o.bound_inertia = node.NumberOr("bound_inertia", o.bound_inertia);
  AtNode(node, [&] { o.Validate(); });
  return o;
}

}  // namespace

const std::vector<std::string>& EngineNames() {
  static const std::vector<std::string> names = {"tsm", "mujoco"};
  return names;
}

void SelectEngine(ProblemSpec& spec, const std::string& name) {
  if (name != "tsm" && name != "mujoco") {
    throw SpecError(spec.file, "/plant/engine",
                    "unknown engine \"" + name + "\" (expected tsm | mujoco)");
  }
  spec.engine = name;
  spec.plant_engine = nullptr;
  // plant.mujoco is checked whatever the engine: a typo there must not wait
  // for the first run on MuJoCo to be found.
  const MujocoOptions options = ParseMujocoOptions(spec);
  // Echoed only when not the default, so that the resolved spec (and the
  // identity of a robustness study) of every spec before engines is kept.
  if (name == "tsm") {
    spec.resolved["plant"].erase("engine");
    return;
  }
  spec.resolved["plant"]["engine"] = name;
  const auto* urdf = dynamic_cast<const UrdfManipulator*>(&RigidPart(*spec.plant));
  if (!urdf) {
    throw SpecError(spec.file, "/plant/engine",
                    "engine \"mujoco\" needs a \"urdf\" plant model (MuJoCo compiles the URDF); "
                    "the plant is \"" +
                        spec.plant->name() + "\"");
  }
  try {
    spec.plant_engine = std::make_shared<const MujocoEngine>(*urdf, options);
  } catch (const InvalidArgument& e) {
    throw SpecError(spec.file, "/plant/engine", e.what());
  }
}

}  // namespace tsm
