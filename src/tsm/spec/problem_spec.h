#pragma once
// A problem spec (problems/*.json) parsed, validated and resolved into
// library objects. Every field and default is documented in README.md.
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "tsm/control/law_descriptor.h"
#include "tsm/control/reaching_law.h"
#include "tsm/json/json_file.h"
#include "tsm/model/manipulator.h"
#include "tsm/model/torque_limit.h"
#include "tsm/reference/reference.h"
#include "tsm/sim/closed_loop.h"
#include "tsm/sim/disturbance.h"
#include "tsm/sim/plant_engine.h"
#include "tsm/sim/simulation_options.h"

namespace tsm {

/// The controller section: the law and every gain the spec gives. Laws other
/// than the spec's own may be selected (e.g. `simulate --law`) when their
/// gains are present.
struct ControllerSpec {
  std::string law;  ///< a registered law (control/law_registry.h)
  Vec beta, gamma;  ///< sliding surface, eq. (13)
  LawGains gains;   ///< every registered law's parameters the spec gives, by name
  /// The gain called `name`, or null when the spec does not give it.
  const Vec* Find(const std::string& name) const {
    const auto it = gains.find(name);
    return it == gains.end() ? nullptr : &it->second;
  }
};

struct DisturbanceSpec {
  Disturbance disturbance;  ///< the signals the plant sees
  Vec bound;                ///< declared bound at `level` (D or d̄) per joint
  Vec model_error_bound;    ///< ω, bound on |F| [N·m] (torque level only; zero otherwise)
  /// Torque level: half-width [rad] of the tube around q_d over which d̄
  /// maximises M0⁻¹ (default |q0 − q_d(0)| + q_error); empty otherwise.
  Vec region_radius;
};

struct ProblemSpec {
  std::string file;  ///< path it was read from (for messages)
  std::string name;
  int dof = 0;
  std::shared_ptr<const Manipulator> plant;
  std::shared_ptr<const Manipulator> nominal;  ///< M0, C0, G0 (eq. 21); defaults to the plant
  /// What integrates the plant: "tsm" (the simulator's own integrator) or
  /// "mujoco" (plant_engine; spec/engine_spec.h).
  std::string engine = "tsm";
  std::shared_ptr<const PlantEngine> plant_engine;
  TorqueLimit torque_limit = TorqueLimit::None(0);
  std::shared_ptr<const Reference> reference;
  Vec q0, qdot0;
  DisturbanceSpec disturbance;
  ControllerSpec controller;
  Vec eta1, eta2, eta3;     ///< margins, eqs. (29), (30), (40)
  Vec q_error, qdot_error;  ///< accuracy specs [rad], [rad/s]
  /// Band on |s| for the reach time; default Δ of eq. (33) (see SBand()).
  std::optional<Vec> s_band;
  std::optional<double> settle_deadline;    ///< tuner: both bands held from this time on [s]
  std::optional<Vec> peak_torque_limit;     ///< tuner: per joint [N·m]
  std::optional<double> chattering_budget;  ///< tuner: [N·m/s]
  std::optional<nlohmann::json> tuning;     ///< the raw "tuning" section (spec/tuning_spec.h)
  std::optional<nlohmann::json>
      robustness;  ///< the raw "robustness" section (spec/robustness_spec.h)
  SimulationOptions simulation;
  double final_window = 0.0;  ///< [s]
  double hf_cutoff_hz = 50.0;
  double record_interval = 0.001;  ///< CSV row spacing [s]
  nlohmann::json resolved;         ///< the spec with every default filled in
  /// What was accepted but deserves a look (a URDF joint without limits, a
  /// link no rigid body has), each naming the file; the CLI prints them.
  std::vector<std::string> warnings;
};

/// Reads and validates a spec file. Throws SpecError (bad input) naming the
/// file, the JSON path, what was expected and what was found.
ProblemSpec LoadProblemSpec(const std::string& path);
/// Same, from parsed JSON; `file` is used in messages.
ProblemSpec ParseProblemSpec(const nlohmann::json& json, const std::string& file);

/// The reaching law `law` built from the spec's gains; throws SpecError when
/// the gains for that law are missing or invalid.
std::shared_ptr<const ReachingLaw> MakeReachingLaw(const ProblemSpec& spec, const std::string& law);
/// The closed loop of the spec with the given law.
ClosedLoop MakeClosedLoop(const ProblemSpec& spec, const std::string& law);

}  // namespace tsm
