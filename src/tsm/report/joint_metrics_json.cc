#include "tsm/report/joint_metrics_json.h"

#include "tsm/spec/json_vec.h"

namespace tsm {
namespace {

std::optional<double> OptionalTime(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

}  // namespace

nlohmann::json ToJson(const JointMetrics& m) {
  return {
      {"settle_time_q", ToJson(m.settle_time_q)},
      {"settle_time_qdot", ToJson(m.settle_time_qdot)},
      {"reach_time_s", ToJson(m.reach_time_s)},
      {"final_abs_q_error", m.final_abs_q_error},
      {"final_abs_qdot_error", m.final_abs_qdot_error},
      {"final_abs_s", m.final_abs_s},
      {"max_abs_q_error", m.max_abs_q_error},
      {"max_abs_qdot_error", m.max_abs_qdot_error},
      {"peak_torque", m.peak_torque},
      {"rms_torque", m.rms_torque},
      {"chattering_index", m.chattering_index},
      {"torque_total_variation", m.torque_total_variation},
      {"tau_hf_rms", m.tau_hf_rms},
      {"saturation_fraction", m.saturation_fraction},
  };
}

JointMetrics JointMetricsFromJson(const nlohmann::json& j) {
  JointMetrics m;
  m.settle_time_q = OptionalTime(j.at("settle_time_q"));
  m.settle_time_qdot = OptionalTime(j.at("settle_time_qdot"));
  m.reach_time_s = OptionalTime(j.at("reach_time_s"));
  m.final_abs_q_error = j.at("final_abs_q_error").get<double>();
  m.final_abs_qdot_error = j.at("final_abs_qdot_error").get<double>();
  m.final_abs_s = j.at("final_abs_s").get<double>();
  m.max_abs_q_error = j.at("max_abs_q_error").get<double>();
  m.max_abs_qdot_error = j.at("max_abs_qdot_error").get<double>();
  m.peak_torque = j.at("peak_torque").get<double>();
  m.rms_torque = j.at("rms_torque").get<double>();
  m.chattering_index = j.at("chattering_index").get<double>();
  m.torque_total_variation = j.at("torque_total_variation").get<double>();
  m.tau_hf_rms = j.at("tau_hf_rms").get<double>();
  m.saturation_fraction = j.at("saturation_fraction").get<double>();
  return m;
}

}  // namespace tsm
