#include "tsm/study/study_config.h"

#include "tsm/json/json_node.h"
#include "tsm/json/json_vec.h"
#include "tsm/spec/robustness_spec.h"

namespace tsm {
namespace {

std::optional<double> OptionalNumber(const JsonNode& j) {
  if (j.value().is_null()) return std::nullopt;
  return j.Number();
}

nlohmann::json SpecsJson(const AccuracySpecs& s) {
  return {{"q_error", ToJson(s.q_error)},
          {"qdot_error", ToJson(s.qdot_error)},
          {"settle_deadline", ToJson(s.settle_deadline)},
          {"peak_torque_limit", s.peak_torque_limit ? ToJson(*s.peak_torque_limit) : nullptr},
          {"chattering_budget", ToJson(s.chattering_budget)}};
}

AccuracySpecs AccuracySpecsFromJson(const JsonNode& s, int n) {
  AccuracySpecs specs;
  specs.q_error = s.At("q_error").PerJoint(n);
  specs.qdot_error = s.At("qdot_error").PerJoint(n);
  specs.settle_deadline = OptionalNumber(s.At("settle_deadline"));
  if (!s.At("peak_torque_limit").value().is_null()) {
    specs.peak_torque_limit = s.At("peak_torque_limit").PerJoint(n);
  }
  specs.chattering_budget = OptionalNumber(s.At("chattering_budget"));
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

/// The member `key` of `j`: a list of n numbers.
std::vector<double> JointNumbers(const JsonNode& j, const char* key, int n) {
  const JsonNode node = j.At(key);
  const std::vector<double> v = node.Numbers();
  if (v.size() != static_cast<size_t>(n)) node.Expected(std::to_string(n) + " numbers");
  return v;
}

std::optional<VariantBounds> BoundsFromJson(const JsonNode& j, int n) {
  if (j.value().is_null()) return std::nullopt;
  auto get = [&](const char* key) { return JointNumbers(j, key, n); };
  return VariantBounds{get("d_bar"), get("delta"), get("q_error_bound"), get("qdot_error_bound"),
                       get("settling_estimate")};
}

nlohmann::json CertificateJson(const std::optional<VariantCertificate>& c) {
  if (!c) return nullptr;
  return {{"sample_rate_hz", c->sample_rate_hz},
          {"reason", c->reason},
          {"d_bar", c->d_bar},
          {"q_error", c->q_error},
          {"qdot_error", c->qdot_error}};
}

std::optional<VariantCertificate> CertificateFromJson(const JsonNode& j, int n) {
  if (j.value().is_null()) return std::nullopt;
  VariantCertificate c{j.At("sample_rate_hz").Number(), j.At("reason").String(), {}, {}, {}};
  if (!c.certified()) return c;  // no bounds: the summary reads none
  c.d_bar = JointNumbers(j, "d_bar", n);
  c.q_error = JointNumbers(j, "q_error", n);
  c.qdot_error = JointNumbers(j, "qdot_error", n);
  return c;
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
                        {"analytic", BoundsJson(v.analytic)},
                        {"certificate", CertificateJson(v.certificate)}});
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

StudyConfig StudyConfigFromJson(const nlohmann::json& json, const std::string& file,
                                const std::string& path) {
  const JsonNode j(json, file, path);
  StudyConfig c;
  c.format = j.At("format").String();
  c.version = j.At("version").String();
  c.spec = j.At("spec").String();
  c.problem = j.At("problem").value();
  c.dof = static_cast<int>(j.At("dof").Integer(1, kMaxDof));
  const int n = c.dof;
  c.horizon = j.At("horizon").Number();
  if (!(c.horizon > 0.0)) j.At("horizon").Expected("a horizon > 0 s");
  c.final_window = j.At("final_window").Number();
  if (!(c.final_window > 0.0 && c.final_window <= c.horizon)) {
    j.At("final_window").Expected("a window in (0, horizon] s");
  }
  const JsonNode robustness = j.At("robustness");
  c.robustness = robustness.value();
  c.samples = static_cast<std::uint64_t>(robustness.At("samples").Integer(1, kMaxSamples));
  c.seed = static_cast<std::uint64_t>(robustness.At("seed").Integer(0, kMaxSeed));
  c.trace_bins = static_cast<int>(robustness.At("trace_bins").Integer(1, 10000));
  c.worst = static_cast<int>(robustness.At("worst").Integer(0, 10000));
  c.specs = AccuracySpecsFromJson(j.At("specs"), n);
  c.disturbance_level = j.At("disturbance").At("level").String();
  c.declared_bound = j.At("disturbance").At("declared_bound").PerJoint(n);
  const JsonNode variants = j.At("variants");
  for (size_t i = 0; i < variants.ArraySize(); ++i) {
    const JsonNode v = variants.Element(i);
    c.variants.push_back({v.At("label").String(), v.At("controller").String(), v.At("law").String(),
                          v.At("implementation").String(), v.At("gains").value(),
                          v.At("s_band").PerJoint(n), BoundsFromJson(v.At("analytic"), n),
                          CertificateFromJson(v.At("certificate"), n)});
  }
  return c;
}

}  // namespace tsm
