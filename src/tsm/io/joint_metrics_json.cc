#include "tsm/io/joint_metrics_json.h"

#include <limits>

#include "tsm/spec/json_vec.h"

namespace tsm {
namespace {

std::optional<double> OptionalTime(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

/// JSON has no inf or NaN (nlohmann writes null): null reads back as +inf.
double Number(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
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
  m.final_abs_q_error = Number(j.at("final_abs_q_error"));
  m.final_abs_qdot_error = Number(j.at("final_abs_qdot_error"));
  m.final_abs_s = Number(j.at("final_abs_s"));
  m.max_abs_q_error = Number(j.at("max_abs_q_error"));
  m.max_abs_qdot_error = Number(j.at("max_abs_qdot_error"));
  m.peak_torque = Number(j.at("peak_torque"));
  m.rms_torque = Number(j.at("rms_torque"));
  m.chattering_index = Number(j.at("chattering_index"));
  m.torque_total_variation = Number(j.at("torque_total_variation"));
  m.tau_hf_rms = Number(j.at("tau_hf_rms"));
  m.saturation_fraction = Number(j.at("saturation_fraction"));
  return m;
}

}  // namespace tsm
