#include "tsm/study/study_config.h"

#include "tsm/spec/json_vec.h"

namespace tsm {
namespace {

std::optional<double> OptionalNumber(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

Vec VecOf(const nlohmann::json& j) {
  const std::vector<double> v = j.get<std::vector<double>>();
  return Eigen::Map<const Vec>(v.data(), static_cast<Eigen::Index>(v.size()));
}

nlohmann::json SpecsJson(const AccuracySpecs& s) {
  return {{"q_error", ToJson(s.q_error)},
          {"qdot_error", ToJson(s.qdot_error)},
          {"settle_deadline", ToJson(s.settle_deadline)},
          {"peak_torque_limit", s.peak_torque_limit ? ToJson(*s.peak_torque_limit) : nullptr},
          {"chattering_budget", ToJson(s.chattering_budget)}};
}

AccuracySpecs AccuracySpecsFromJson(const nlohmann::json& s) {
  AccuracySpecs specs;
  specs.q_error = VecOf(s.at("q_error"));
  specs.qdot_error = VecOf(s.at("qdot_error"));
  specs.settle_deadline = OptionalNumber(s.at("settle_deadline"));
  if (!s.at("peak_torque_limit").is_null()) {
    specs.peak_torque_limit = VecOf(s.at("peak_torque_limit"));
  }
  specs.chattering_budget = OptionalNumber(s.at("chattering_budget"));
  return specs;
}

nlohmann::json BoundsJson(const std::optional<VariantBounds>& b) {
  if (!b) return nullptr;
  return {{"d_bar", b->d_bar},
          {"delta", b->delta},
          {"q_error_bound", b->q_error_bound},
          {"qdot_error_bound", b->qdot_error_bound},
          {"settling_estimate", b->settling_estimate}};
}

std::optional<VariantBounds> BoundsFromJson(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  auto get = [&](const char* key) { return j.at(key).get<std::vector<double>>(); };
  return VariantBounds{get("d_bar"), get("delta"), get("q_error_bound"), get("qdot_error_bound"),
                       get("settling_estimate")};
}

}  // namespace

nlohmann::json ToJson(const StudyConfig& c) {
  nlohmann::json variants = nlohmann::json::array();
  for (const VariantConfig& v : c.variants) {
    variants.push_back({{"label", v.label},
                        {"controller", v.controller},
                        {"law", v.law},
                        {"implementation", v.implementation},
                        {"gains", v.gains},
                        {"s_band", ToJson(v.s_band)},
                        {"analytic", BoundsJson(v.analytic)}});
  }
  return {{"format", c.format},
          {"version", c.version},
          {"spec", c.spec},
          {"problem", c.problem},
          {"dof", c.dof},
          {"horizon", c.horizon},
          {"final_window", c.final_window},
          {"robustness", c.robustness},
          {"specs", SpecsJson(c.specs)},
          {"disturbance",
           {{"level", c.disturbance_level}, {"declared_bound", ToJson(c.declared_bound)}}},
          {"variants", variants}};
}

StudyConfig StudyConfigFromJson(const nlohmann::json& j) {
  StudyConfig c;
  c.format = j.at("format").get<std::string>();
  c.version = j.at("version").get<std::string>();
  c.spec = j.at("spec").get<std::string>();
  c.problem = j.at("problem");
  c.dof = j.at("dof").get<int>();
  c.horizon = j.at("horizon").get<double>();
  c.final_window = j.at("final_window").get<double>();
  c.robustness = j.at("robustness");
  c.samples = c.robustness.at("samples").get<std::uint64_t>();
  c.seed = c.robustness.at("seed").get<std::uint64_t>();
  c.trace_bins = c.robustness.at("trace_bins").get<int>();
  c.worst = c.robustness.at("worst").get<int>();
  c.specs = AccuracySpecsFromJson(j.at("specs"));
  c.disturbance_level = j.at("disturbance").at("level").get<std::string>();
  c.declared_bound = VecOf(j.at("disturbance").at("declared_bound"));
  for (const nlohmann::json& v : j.at("variants")) {
    c.variants.push_back({v.at("label").get<std::string>(), v.at("controller").get<std::string>(),
                          v.at("law").get<std::string>(), v.at("implementation").get<std::string>(),
                          v.at("gains"), VecOf(v.at("s_band")), BoundsFromJson(v.at("analytic"))});
  }
  return c;
}

}  // namespace tsm
