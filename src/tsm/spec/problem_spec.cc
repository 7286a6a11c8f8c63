#include "tsm/spec/problem_spec.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tsm/common/error.h"
#include "tsm/control/law_registry.h"
#include "tsm/json/json_vec.h"
#include "tsm/spec/engine_spec.h"
#include "tsm/spec/sections.h"

namespace tsm {
namespace {

// Instants of the joint-limit check of q_d at most (CheckJointLimits).
constexpr double kLimitCheckInstants = 20000;
constexpr double kInertiaCheckInstants = 1000;

// Every value > 0 (or >= 0 when `allow_zero`).
Vec PositivePerJoint(const JsonNode& node, int n, bool allow_zero = false) {
  const Vec v = node.PerJoint(n);
  for (int i = 0; i < n; ++i) {
    if (allow_zero ? v(i) < 0.0 : v(i) <= 0.0) {
      node.Expected(allow_zero ? "values >= 0" : "values > 0");
    }
  }
  return v;
}

void ParseMargins(const std::optional<JsonNode>& node, ProblemSpec& spec, nlohmann::json& echo) {
  const int n = spec.dof;
  spec.eta1 = Vec::Constant(n, 1.0);  // defaults: the paper's Fig. 4 margins
  spec.eta2 = Vec::Constant(n, 1.0);
  spec.eta3 = Vec::Constant(n, 0.1);
  if (node) {
    node->RequireKeys({"eta1", "eta2", "eta3"});
    if (node->Has("eta1")) spec.eta1 = PositivePerJoint(node->At("eta1"), n);
    if (node->Has("eta2")) spec.eta2 = PositivePerJoint(node->At("eta2"), n);
    if (node->Has("eta3")) spec.eta3 = PositivePerJoint(node->At("eta3"), n);
  }
  // eta < gain, eqs. (29), (30), (40); checked here so that every command rejects them.
  auto below = [&](const char* eta_name, const Vec& eta, const char* gain_name, const Vec* gain,
                   const char* eq) {
    if (!gain) return;
    const bool given = node && node->Has(eta_name);
    for (int i = 0; i < n; ++i) {
      if (eta(i) < (*gain)(i)) continue;
      throw SpecError(spec.file, std::string("/margins/") + eta_name,
                      std::string("expected ") + eta_name + " < " + gain_name + " (" + eq +
                          "), found " + eta_name + "[" + std::to_string(i) +
                          "] = " + FormatValue(eta(i)) + (given ? "" : " (the default)") + " >= " +
                          gain_name + "[" + std::to_string(i) + "] = " + FormatValue((*gain)(i)));
    }
  };
  below("eta1", spec.eta1, "k1", spec.controller.Find("k1"), "eq. 29");
  below("eta2", spec.eta2, "k2", spec.controller.Find("k2"), "eq. 30");
  below("eta3", spec.eta3, "beta", &spec.controller.beta, "0 < eta3 < beta, eq. 40");
  echo = {{"eta1", ToJson(spec.eta1)}, {"eta2", ToJson(spec.eta2)}, {"eta3", ToJson(spec.eta3)}};
}

void ParseSpecs(const JsonNode& node, ProblemSpec& spec, nlohmann::json& echo) {
  node.RequireKeys({"q_error", "qdot_error", "s_band", "settle_deadline", "peak_torque_limit",
                    "chattering_budget"});
  spec.q_error = PositivePerJoint(node.At("q_error"), spec.dof);
  spec.qdot_error = PositivePerJoint(node.At("qdot_error"), spec.dof);
  echo = {{"q_error", ToJson(spec.q_error)}, {"qdot_error", ToJson(spec.qdot_error)}};
  if (const auto deadline = node.Find("settle_deadline")) {
    spec.settle_deadline = deadline->Number();
    if (!(*spec.settle_deadline > 0.0)) deadline->Expected("a deadline > 0 s");
    echo["settle_deadline"] = *spec.settle_deadline;
  }
  if (const auto limit = node.Find("peak_torque_limit")) {
    spec.peak_torque_limit = PositivePerJoint(*limit, spec.dof);
    echo["peak_torque_limit"] = ToJson(*spec.peak_torque_limit);
  }
  if (const auto budget = node.Find("chattering_budget")) {
    spec.chattering_budget = budget->Number();
    if (!(*spec.chattering_budget > 0.0)) budget->Expected("a budget > 0 N·m/s");
    echo["chattering_budget"] = *spec.chattering_budget;
  }
  if (const auto band = node.Find("s_band")) {
    spec.s_band = PositivePerJoint(*band, spec.dof);
    echo["s_band"] = ToJson(*spec.s_band);
  }
}

void ParseInitialState(const JsonNode& node, ProblemSpec& spec, nlohmann::json& echo) {
  node.RequireKeys({"q", "qdot"});
  spec.q0 = node.At("q").PerJoint(spec.dof);
  spec.qdot0 = node.PerJointOr("qdot", spec.dof, 0.0);
  echo = {{"q", ToJson(spec.q0)}, {"qdot", ToJson(spec.qdot0)}};
}

void ParseTorqueLimit(const JsonNode& plant, ProblemSpec& spec, nlohmann::json& echo) {
  if (const auto limit = plant.Find("torque_limit")) {
    spec.torque_limit = TorqueLimit(PositivePerJoint(*limit, spec.dof));
    echo["torque_limit"] = ToJson(spec.torque_limit.limit());
  } else {
    spec.torque_limit = TorqueLimit::None(spec.dof);
  }
}

// The tube d̄ is maximised over (torque level): by default the initial
// error plus the accuracy spec on each joint.
void ResolveRegionRadius(ProblemSpec& spec, nlohmann::json& echo) {
  DisturbanceSpec& d = spec.disturbance;
  if (d.disturbance.level != DisturbanceLevel::kTorque) return;
  if (d.region_radius.size() == 0) {
    d.region_radius = (spec.q0 - spec.reference->Evaluate(0.0).q).cwiseAbs() + spec.q_error;
  }
  echo["region_radius"] = ToJson(d.region_radius);
}

// The joint positions the reference asks for stay within the plant's
// declared joint limits, at the initial state and on a 1 ms grid of the
// horizon (plus its end), coarser for horizons over 20 s so that loading
// stays quick (a horizon of 1e6 s would take 1e9 reference evaluations).
void CheckJointLimits(const JsonNode& root, const ProblemSpec& spec) {
  const std::vector<JointInfo> joints = spec.plant->joints();
  auto check = [&](const Vec& q, const std::string& where, const std::string& path) {
    for (int i = 0; i < spec.dof; ++i) {
      const JointInfo& j = joints[static_cast<size_t>(i)];
      if (q(i) >= j.lower && q(i) <= j.upper) continue;
      const bool below = q(i) < j.lower;
      throw SpecError(spec.file, path,
                      where + " of joint '" + j.name + "' (joint " + std::to_string(i + 1) +
                          ") is " + FormatValue(q(i)) + " rad, " + (below ? "below" : "above") +
                          " its " + (below ? "lower" : "upper") + " limit " +
                          FormatValue(below ? j.lower : j.upper) + " rad (" +
                          root.At("plant").At("model").String() + " model)");
    }
  };
  check(spec.q0, "the initial position", "/initial_state/q");
  const double horizon = spec.simulation.horizon;
  const double spacing = std::max(1e-3, horizon / kLimitCheckInstants);
  const int steps = static_cast<int>(std::ceil(horizon / spacing));
  for (int k = 0; k <= steps; ++k) {
    const double t = std::min(horizon, k * spacing);
    check(spec.reference->Evaluate(t).q, "q_d(t = " + FormatValue(t) + " s)", "/reference");
  }
}

// M(q) must be invertible for the plant and the nominal model, at q0 and
// along q_d (at kInertiaCheckInstants instants: M is smooth in q): eq. (24)
// solves with M0 and the plant's forward dynamics with M. Names the instant
// and the joint that carries the null direction.
void CheckInertia(const Manipulator& model, const std::string& which, const ProblemSpec& spec) {
  const std::unique_ptr<ManipulatorData> data = model.CreateData();
  auto check = [&](const Vec& q, const std::string& where) {
    const Mat m = model.M(q, *data);
    const Eigen::SelfAdjointEigenSolver<Mat> eig(m);
    const double largest = eig.eigenvalues().cwiseAbs().maxCoeff();
    if (m.allFinite() && eig.eigenvalues()(0) > 1e-12 * largest && largest > 0.0) return;
    int joint = 0;
    if (m.allFinite()) eig.eigenvectors().col(0).cwiseAbs().maxCoeff(&joint);
    throw SpecError(spec.file, "/" + which,
                    "M(q) of the " + which + " model is singular " + where +
                        " (smallest "
                        "eigenvalue " +
                        FormatValue(m.allFinite() ? eig.eigenvalues()(0) : NAN) +
                        " kg·m², largest " + FormatValue(largest) + "): joint '" +
                        model.joints()[static_cast<size_t>(joint)].name +
                        "' moves no mass; give its link a mass or inertia, or a joint_inertia");
  };
  check(spec.q0, "at the initial state q0");
  const double horizon = spec.simulation.horizon;
  const double spacing = std::max(1e-3, horizon / kInertiaCheckInstants);
  const int steps = static_cast<int>(std::ceil(horizon / spacing));
  for (int k = 0; k <= steps; ++k) {
    const double t = std::min(horizon, k * spacing);
    check(spec.reference->Evaluate(t).q, "at q_d(t = " + FormatValue(t) + " s)");
  }
}

}  // namespace

ProblemSpec LoadProblemSpec(const std::string& path) {
  return ParseProblemSpec(ReadJsonFile(path), path);
}

ProblemSpec ParseProblemSpec(const nlohmann::json& json, const std::string& file) {
  const JsonNode root(json, file);
  root.RequireKeys({"name", "description", "plant", "nominal", "reference", "initial_state",
                    "tuning", "robustness", "disturbance", "controller", "margins", "specs",
                    "simulation"});
  ProblemSpec spec;
  spec.file = file;
  nlohmann::json& echo = spec.resolved;
  spec.name = root.At("name").String();
  echo["name"] = spec.name;
  if (const auto d = root.Find("description")) echo["description"] = d->String();

  const JsonNode plant = root.At("plant");
  spec.plant = ParseManipulator(plant, /*allow_torque_limit=*/true, echo["plant"]);
  spec.dof = spec.plant->dof();
  ParseTorqueLimit(plant, spec, echo["plant"]);
  if (const auto nominal = root.Find("nominal")) {
    spec.nominal = ParseManipulator(*nominal, /*allow_torque_limit=*/false, echo["nominal"]);
    if (spec.nominal->dof() != spec.dof) nominal->Fail("nominal model has a different joint count");
    nlohmann::json plant_model = echo["plant"];
    for (const char* k : {"torque_limit", "mujoco"}) plant_model.erase(k);
    if (echo["nominal"] == plant_model) spec.nominal = spec.plant;  // the same model: no error F
  } else {
    spec.nominal = spec.plant;
    echo["nominal"] = echo["plant"];
    for (const char* k : {"torque_limit", "mujoco"}) echo["nominal"].erase(k);
  }
  AddModelWarnings(*spec.plant, spec.warnings);
  AddModelWarnings(*spec.nominal, spec.warnings);
  spec.reference = ParseReference(root.At("reference"), spec.dof, echo["reference"]);
  ParseInitialState(root.At("initial_state"), spec, echo["initial_state"]);
  spec.disturbance = ParseDisturbance(root.Find("disturbance"), spec.dof, echo["disturbance"]);
  spec.controller = ParseController(root.At("controller"), spec.dof, echo["controller"]);
  // Check the surface and the spec's own law now (at load time, and before the
  // margins that are compared with their gains).
  AtNode(root.At("controller"),
         [&] { return SlidingSurface(spec.controller.beta, spec.controller.gamma); });
  MakeReachingLaw(spec, spec.controller.law);
  ParseMargins(root.Find("margins"), spec, echo["margins"]);
  ParseSpecs(root.At("specs"), spec, echo["specs"]);
  ResolveRegionRadius(spec, echo["disturbance"]);
  if (const auto tuning = root.Find("tuning")) {
    tuning->RequireKeys(TuningKeys());
    spec.tuning = tuning->value();  // resolved by MakeTuningSetup (spec/tuning_spec.h)
  }
  if (const auto robustness = root.Find("robustness")) {
    robustness->RequireKeys({"samples", "seed", "link_scale_percent", "disturbance",
                             "initial_state", "measurement_noise", "implementations", "engines",
                             "laws", "trace_bins", "worst"});
    spec.robustness =
        robustness->value();  // resolved by MakeRobustnessSetup (spec/robustness_spec.h)
  }
  ParseSimulation(root.Find("simulation"), spec.dof, spec, echo["simulation"]);
  SelectEngine(spec, plant.Has("engine") ? plant.At("engine").Choice(EngineNames()) : "tsm");
  CheckJointLimits(root, spec);
  CheckInertia(*spec.plant, "plant", spec);
  if (spec.nominal != spec.plant) CheckInertia(*spec.nominal, "nominal", spec);
  return spec;
}

std::shared_ptr<const ReachingLaw> MakeReachingLaw(const ProblemSpec& spec,
                                                   const std::string& law) {
  const ControllerSpec& c = spec.controller;
  const nlohmann::json& raw = spec.resolved["controller"];
  const JsonNode node(raw, spec.file, "/controller");
  const LawDescriptor* descriptor = FindLaw(law);
  if (!descriptor) {
    std::string names;
    for (const std::string& name : LawNames()) names += (names.empty() ? "" : " | ") + name;
    node.Fail("unknown law \"" + law + "\" (expected " + names + ")");
  }
  for (const LawParameter& p : descriptor->parameters) {
    if (!c.Find(p.name)) node.Fail("law \"" + law + "\" needs \"" + p.name + "\" (missing)");
  }
  return AtNode(node, [&] { return descriptor->factory(c.gains); });
}

ClosedLoop MakeClosedLoop(const ProblemSpec& spec, const std::string& law) {
  ClosedLoop loop;
  loop.plant = spec.plant;
  loop.torque_limit = spec.torque_limit;
  loop.reference = spec.reference;
  loop.controller = std::make_shared<const TsmController>(
      spec.nominal, SlidingSurface(spec.controller.beta, spec.controller.gamma),
      MakeReachingLaw(spec, law));
  loop.disturbance = spec.disturbance.disturbance;
  loop.engine = spec.plant_engine;
  loop.q0 = spec.q0;
  loop.qdot0 = spec.qdot0;
  return loop;
}

}  // namespace tsm
