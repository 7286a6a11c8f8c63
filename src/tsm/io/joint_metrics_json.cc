#include "tsm/io/joint_metrics_json.h"

#include <cmath>
#include <limits>

#include "tsm/spec/json_vec.h"

namespace tsm {
namespace {

std::optional<double> OptionalTime(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

constexpr double kInf = std::numeric_limits<double>::infinity();

/// JSON has no inf or NaN (nlohmann writes null): null reads back as +inf.
double Number(const nlohmann::json& j) { return j.is_null() ? kInf : j.get<double>(); }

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

JointMetrics AsStored(const JointMetrics& m) {
  auto number = [](double x) { return std::isfinite(x) ? x : kInf; };
  auto time = [](const std::optional<double>& t) {
    return t && std::isfinite(*t) ? t : std::optional<double>();
  };
  JointMetrics s = m;
  s.settle_time_q = time(m.settle_time_q);
  s.settle_time_qdot = time(m.settle_time_qdot);
  s.reach_time_s = time(m.reach_time_s);
  s.final_abs_q_error = number(m.final_abs_q_error);
  s.final_abs_qdot_error = number(m.final_abs_qdot_error);
  s.final_abs_s = number(m.final_abs_s);
  s.max_abs_q_error = number(m.max_abs_q_error);
  s.max_abs_qdot_error = number(m.max_abs_qdot_error);
  s.peak_torque = number(m.peak_torque);
  s.rms_torque = number(m.rms_torque);
  s.chattering_index = number(m.chattering_index);
  s.torque_total_variation = number(m.torque_total_variation);
  s.tau_hf_rms = number(m.tau_hf_rms);
  s.saturation_fraction = number(m.saturation_fraction);
  return s;
}

}  // namespace tsm
