#pragma once
// Parsers of the individual sections of a problem spec. Each reads one JSON
// object, rejects unknown keys, and writes the resolved section (defaults
// filled in) to `echo`.
#include <memory>

#include "tsm/json/json_node.h"
#include "tsm/model/manipulator.h"
#include "tsm/reference/reference.h"
#include "tsm/spec/problem_spec.h"

namespace tsm {

class UrdfManipulator;

/// "plant" / "nominal": a manipulator model and its parameters.
std::shared_ptr<const Manipulator> ParseManipulator(const JsonNode& node, bool allow_torque_limit,
                                                    nlohmann::json& echo);
/// The "model" of a spec that needs a URDF arm (identification, excitation):
/// the model as parsed (with its friction) and its rigid URDF part. `purpose`
/// names the spec kind in the error ("identification needs a URDF model").
struct UrdfModelSection {
  std::shared_ptr<const Manipulator> model;
  const UrdfManipulator* urdf = nullptr;
};
UrdfModelSection ParseUrdfModelSection(const JsonNode& node, const std::string& purpose,
                                       nlohmann::json& echo, std::vector<std::string>& warnings);
/// A serial chain from a URDF: base_link → tip_link, with optional per-joint
/// link scale factors and reflected actuator inertia (docs/urdf.md); the
/// "urdf" row of the model registry (spec/model_registry.h).
std::shared_ptr<const Manipulator> ParseUrdfPlant(const JsonNode& node, nlohmann::json& echo);
/// Appends what the model accepted but warns of (a URDF model's joints
/// without limits, links no rigid body has), unless already there.
void AddModelWarnings(const Manipulator& model, std::vector<std::string>& warnings);
/// "reference".
std::shared_ptr<const Reference> ParseReference(const JsonNode& node, int n, nlohmann::json& echo);
/// "disturbance" (absent: none).
DisturbanceSpec ParseDisturbance(const std::optional<JsonNode>& node, int n, nlohmann::json& echo);
/// "controller".
ControllerSpec ParseController(const JsonNode& node, int n, nlohmann::json& echo);
/// "simulation"; fills spec.simulation, final_window, hf_cutoff_hz, record_interval.
void ParseSimulation(const std::optional<JsonNode>& node, int n, ProblemSpec& spec,
                     nlohmann::json& echo);

/// The controller fields of a sampled implementation ("delay",
/// "quantization", "velocity_estimate", "torque_rate_limit") of `node` into
/// o.hardware; refused unless o is sampled.
void ParseControllerHardware(const JsonNode& node, int n, SimulationOptions& o,
                             nlohmann::json& echo);

/// The keys a "tuning" section may hold (resolved by spec/tuning_spec.h).
const std::vector<std::string>& TuningKeys();

}  // namespace tsm
