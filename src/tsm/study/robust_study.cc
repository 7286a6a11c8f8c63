#include "tsm/study/robust_study.h"

#include "tsm/reference/tabulated_reference.h"
#include "tsm/sim/simulator.h"
#include "tsm/spec/design_spec.h"
#include "tsm/spec/json_vec.h"
#include "tsm/spec/spec_error.h"
#include "tsm/study/spec_simulation.h"

namespace tsm {
namespace {

/// The settling estimate of eqs. (10) + (8) (reach, then slide) per joint,
/// the largest over the corners of the initial-state box.
std::vector<double> SettlingEstimate(const ProblemSpec& spec, const SamplingConfig& sampling) {
  std::vector<double> worst(spec.dof, 0.0);
  for (double a : {-1.0, 1.0}) {
    for (double b : {-1.0, 1.0}) {
      ProblemSpec corner = spec;
      corner.q0 = spec.q0 + a * sampling.q0_offset;
      corner.qdot0 = spec.qdot0 + b * sampling.qdot0_offset;
      const Analysis an = Analyze(corner);
      for (int j = 0; j < spec.dof; ++j) {
        worst[j] =
            std::max(worst[j], an.joints[j].reach_time_bound + an.joints[j].sliding_time_bound);
      }
    }
  }
  return worst;
}

/// Eqs. (33), (41), (42) per joint for the continuous law, with the
/// settling estimate; null for other laws or when the margins do not admit
/// the bounds.
nlohmann::json AnalyticBounds(const ProblemSpec& spec, const std::string& law,
                              const SamplingConfig& sampling) {
  if (law != "continuous_tsm") return nullptr;
  try {
    const Analysis a = Analyze(spec);
    nlohmann::json d_bar, delta, q_bound, qdot_bound;
    for (const JointAnalysis& j : a.joints) {
      d_bar.push_back(j.design.d_bar);
      delta.push_back(j.bounds.delta);
      q_bound.push_back(j.bounds.q_error_bound);
      qdot_bound.push_back(j.bounds.qdot_error_bound);
    }
    return {{"d_bar", d_bar},
            {"delta", delta},
            {"q_error_bound", q_bound},
            {"qdot_error_bound", qdot_bound},
            {"settling_estimate", SettlingEstimate(spec, sampling)}};
  } catch (const SpecError&) {
    return nullptr;
  }
}

Variant MakeVariant(const ProblemSpec& spec, const std::string& controller, const std::string& law,
                    const ImplementationChoice& impl) {
  Variant v;
  v.controller = law == spec.controller.law ? controller : controller + " " + law;
  v.implementation = impl.label;
  v.loop = MakeClosedLoop(spec, law);
  v.options = impl.options;
  // Every sample of a fixed-step variant asks q_d at the same instants:
  // compute them once (bit for bit the reference's own values).
  const TimeGrid grid = ReferenceInstants(v.options);
  if (!grid.instants.empty()) {
    v.loop.reference =
        std::make_shared<const TabulatedReference>(v.loop.reference, grid.instants, grid.spacing);
  }
  v.thresholds = SpecThresholds(spec);
  return v;
}

nlohmann::json SpecsJson(const ProblemSpec& spec) {
  nlohmann::json j = {{"q_error", ToJson(spec.q_error)}, {"qdot_error", ToJson(spec.qdot_error)}};
  j["settle_deadline"] = ToJson(spec.settle_deadline);
  j["peak_torque_limit"] = spec.peak_torque_limit ? ToJson(*spec.peak_torque_limit) : nullptr;
  j["chattering_budget"] = ToJson(spec.chattering_budget);
  return j;
}

/// The resolved spec without the path of a gains file it was given: the
/// same gains from another path are the same study.
nlohmann::json WithoutGainsPath(nlohmann::json resolved) {
  if (resolved.contains("controller")) resolved["controller"].erase("gains_file");
  return resolved;
}

nlohmann::json GainsJson(const ProblemSpec& spec) {
  return WithoutGainsPath(spec.resolved).at("controller");
}

std::optional<double> OptionalNumber(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

Vec VecOf(const nlohmann::json& j) {
  const std::vector<double> v = j.get<std::vector<double>>();
  return Eigen::Map<const Vec>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

RobustStudy MakeRobustStudy(const std::vector<ControllerChoice>& controllers,
                            const RobustnessSetup& setup) {
  const ProblemSpec& spec = controllers.front().spec;
  RobustStudy study;
  study.setup = setup;
  study.declared_bound = spec.disturbance.bound;
  nlohmann::json variants = nlohmann::json::array();
  auto add = [&](const ControllerChoice& c, const std::string& law) {
    for (const ImplementationChoice& impl : setup.implementations) {
      study.variants.push_back(MakeVariant(c.spec, c.label, law, impl));
      const Variant& v = study.variants.back();
      variants.push_back({{"label", v.label()},
                          {"controller", v.controller},
                          {"law", law},
                          {"implementation", v.implementation},
                          {"gains", GainsJson(c.spec)},
                          {"s_band", ToJson(v.thresholds.s_band)},
                          {"analytic", AnalyticBounds(c.spec, law, setup.sampling)}});
    }
  };
  add(controllers.front(), spec.controller.law);
  for (const std::string& law : setup.laws) add(controllers.front(), law);
  for (size_t i = 1; i < controllers.size(); ++i)
    add(controllers[i], controllers[i].spec.controller.law);
  study.config = {{"format", "tsm-robust/1"},
                  {"version", TSM_VERSION},
                  {"spec", spec.name},
                  {"problem", WithoutGainsPath(spec.resolved)},
                  {"dof", spec.dof},
                  {"horizon", spec.simulation.horizon},
                  {"final_window", spec.final_window},
                  {"robustness", setup.resolved},
                  {"specs", SpecsJson(spec)},
                  {"disturbance",
                   {{"level", ToString(spec.disturbance.disturbance.level)},
                    {"declared_bound", ToJson(spec.disturbance.bound)}}},
                  {"variants", variants}};
  return study;
}

AccuracySpecs StudySpecs(const nlohmann::json& config) {
  const nlohmann::json& s = config.at("specs");
  AccuracySpecs specs;
  specs.q_error = VecOf(s.at("q_error"));
  specs.qdot_error = VecOf(s.at("qdot_error"));
  specs.settle_deadline = OptionalNumber(s.at("settle_deadline"));
  if (!s.at("peak_torque_limit").is_null())
    specs.peak_torque_limit = VecOf(s.at("peak_torque_limit"));
  specs.chattering_budget = OptionalNumber(s.at("chattering_budget"));
  return specs;
}

}  // namespace tsm
