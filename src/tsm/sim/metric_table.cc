#include "tsm/sim/metric_table.h"

#include <algorithm>
#include <stdexcept>

namespace tsm {
namespace {

using S = MetricSource;
constexpr unsigned kTune = kInTuningRecord, kRobust = kInRobustSummary, kConv = kInConvergence,
                   kRate = kInRateWorst, kEcdf = kInEcdf;

// One row per metric, in the order of Metric (checked by the test).
constexpr std::array<MetricInfo, kMetricCount> kTable{{
    {Metric::kSettleTimeQ, "settle_time_q", "", "settle time |q err|", "s", S::kJointTime, true,
     false, kTune | kRobust | kConv | kEcdf,
     "the first observation after which |q~| stays within the q_error band to the horizon"},
    {Metric::kSettleTimeQdot, "settle_time_qdot", "", "settle time |qdot err|", "s", S::kJointTime,
     true, false, kTune | kRobust | kConv,
     "the first observation after which |q~dot| stays within the qdot_error band"},
    {Metric::kReachTimeS, "reach_time_s", "", "reach time |s|", "s", S::kJointTime, true, false,
     kConv, "the settle time of s into the band Delta of eq. (33)"},
    {Metric::kPeakTorque, "peak_torque", "peak_torque", "peak |tau|", "N·m", S::kJoint, true, false,
     kTune | kRobust | kConv | kRate | kEcdf, "max |tau|, the worst scenario and joint"},
    {Metric::kRmsTorque, "rms_torque", "rms_torque", "RMS tau", "N·m", S::kJoint, true, false,
     kTune | kConv, "RMS tau, the worst scenario and joint"},
    {Metric::kSettleTime, "settle_time", "settle_time", "settle time", "s", S::kDerived, true,
     false, kRate,
     "max(settle_q, settle_qdot), the worst scenario and joint (the horizon when unheld)"},
    {Metric::kChatteringIndex, "chattering_index", "chattering", "chattering index", "N·m/s",
     S::kJoint, false, true, kTune | kRobust | kConv | kRate | kEcdf,
     "the chattering index, the worst scenario and joint"},
    {Metric::kFinalAbsQError, "final_abs_q_error", "", "final |q err|", "rad", S::kJoint, false,
     false, kTune | kRobust | kConv | kRate, "max |q~| over the final window"},
    {Metric::kFinalAbsQdotError, "final_abs_qdot_error", "", "final |qdot err|", "rad/s", S::kJoint,
     false, false, kTune | kRobust | kConv | kRate, "max |q~dot| over the final window"},
    {Metric::kFinalAbsS, "final_abs_s", "", "final |s|", "rad", S::kJoint, false, false,
     kRobust | kConv | kRate, "max |s| over the final window"},
    {Metric::kMaxAbsQError, "max_abs_q_error", "", "max |q err|", "rad", S::kJoint, true, false,
     kShownNowhereElse, "max |q~| over the run"},
    {Metric::kMaxAbsQdotError, "max_abs_qdot_error", "", "max |qdot err|", "rad/s", S::kJoint, true,
     false, kShownNowhereElse, "max |q~dot| over the run"},
    {Metric::kTorqueTotalVariation, "torque_total_variation", "", "total variation of tau", "N·m",
     S::kJoint, true, false, kShownNowhereElse, "sum |tau_k - tau_(k-1)| over the run"},
    {Metric::kTauHfRms, "tau_hf_rms", "", "RMS of high-passed tau", "N·m", S::kJoint, false, false,
     kConv, "RMS over the final window of tau through a first-order high-pass filter"},
    {Metric::kSaturationFraction, "saturation_fraction", "", "saturated fraction", "", S::kJoint,
     false, false, kShownNowhereElse, "fraction of the time with |tau_cmd| above the limit"},
    {Metric::kMaxLumpedDisturbance, "max_lumped_disturbance", "", "max lumped d", "rad/s^2",
     S::kRobustRun, true, false, kRobust, "max |d| of eq. (7) along the run (robustness samples)"},
    {Metric::kQErrorBound, "q_error_bound", "q_error_bound", "guaranteed |q err|", "rad",
     S::kCandidate, false, false, kShownNowhereElse,
     "the guaranteed |q~|, the worst joint: the certified bound of a sampled law, eq. (42) of "
     "a continuous one"},
    {Metric::kMinSampleRate, "min_sample_rate", "min_sample_rate", "lowest sample rate", "Hz",
     S::kCandidate, false, false, kShownNowhereElse,
     "the lowest sample rate meeting every spec (tsm-tune rates)"},
}};

// The member behind a stored metric: exactly one of the two is set.
struct Member {
  double JointMetrics::*value = nullptr;
  std::optional<double> JointMetrics::*time = nullptr;
};

Member MemberOf(Metric m) {
  switch (m) {
    case Metric::kSettleTimeQ:
      return {nullptr, &JointMetrics::settle_time_q};
    case Metric::kSettleTimeQdot:
      return {nullptr, &JointMetrics::settle_time_qdot};
    case Metric::kReachTimeS:
      return {nullptr, &JointMetrics::reach_time_s};
    case Metric::kFinalAbsQError:
      return {&JointMetrics::final_abs_q_error};
    case Metric::kFinalAbsQdotError:
      return {&JointMetrics::final_abs_qdot_error};
    case Metric::kFinalAbsS:
      return {&JointMetrics::final_abs_s};
    case Metric::kMaxAbsQError:
      return {&JointMetrics::max_abs_q_error};
    case Metric::kMaxAbsQdotError:
      return {&JointMetrics::max_abs_qdot_error};
    case Metric::kPeakTorque:
      return {&JointMetrics::peak_torque};
    case Metric::kRmsTorque:
      return {&JointMetrics::rms_torque};
    case Metric::kChatteringIndex:
      return {&JointMetrics::chattering_index};
    case Metric::kTorqueTotalVariation:
      return {&JointMetrics::torque_total_variation};
    case Metric::kTauHfRms:
      return {&JointMetrics::tau_hf_rms};
    case Metric::kSaturationFraction:
      return {&JointMetrics::saturation_fraction};
    default:
      return {};
  }
}

}  // namespace

const std::array<MetricInfo, kMetricCount>& MetricTable() { return kTable; }

const MetricInfo& Info(Metric m) { return kTable.at(static_cast<size_t>(m)); }

std::optional<Metric> MetricNamed(std::string_view name) {
  for (const MetricInfo& i : kTable) {
    if (i.name == name) return i.id;
  }
  return std::nullopt;
}

std::string ObjectiveName(Metric m) { return std::string(Info(m).objective); }

std::optional<Metric> ObjectiveNamed(std::string_view name) {
  for (const MetricInfo& i : kTable) {
    if (!i.objective.empty() && i.objective == name) return i.id;
  }
  return std::nullopt;
}

std::vector<std::string> ObjectiveNames(bool simulated_only) {
  std::vector<std::string> out;
  for (const MetricInfo& i : kTable) {
    if (i.objective.empty() || (simulated_only && i.source == S::kCandidate)) continue;
    out.emplace_back(i.objective);
  }
  return out;
}

std::vector<Metric> MetricsShown(unsigned shown) {
  std::vector<Metric> out;
  for (const MetricInfo& i : kTable) {
    if ((i.shown & shown) == shown) out.push_back(i.id);
  }
  return out;
}

bool IsStored(const MetricInfo& m) { return m.source == S::kJoint || m.source == S::kJointTime; }

bool IsTime(const MetricInfo& m) {
  return m.source == S::kJointTime || m.id == Metric::kSettleTime;
}

std::string PlainUnit(std::string_view unit) {
  std::string out;
  for (size_t i = 0; i < unit.size(); ++i) {
    if (unit.substr(i, 2) == "·") {
      out += ' ';
      ++i;
    } else {
      out += unit[i];
    }
  }
  return out;
}

std::optional<double> ValueOf(Metric m, const JointMetrics& joint) {
  if (m == Metric::kSettleTime) {
    if (!joint.settle_time_q || !joint.settle_time_qdot) return std::nullopt;
    return std::max(*joint.settle_time_q, *joint.settle_time_qdot);
  }
  const Member member = MemberOf(m);
  if (member.value) return joint.*member.value;
  if (member.time) return joint.*member.time;
  throw std::logic_error("metric " + std::string(Info(m).name) + " is not a per-joint metric");
}

double ValueOr(Metric m, const JointMetrics& joint, double unheld) {
  if (m == Metric::kSettleTime) {  // each time unheld counts as `unheld` before the max
    return std::max(joint.settle_time_q.value_or(unheld), joint.settle_time_qdot.value_or(unheld));
  }
  return ValueOf(m, joint).value_or(unheld);
}

void SetValue(Metric m, JointMetrics& joint, std::optional<double> value) {
  const Member member = MemberOf(m);
  if (member.time) {
    joint.*member.time = value;
  } else if (member.value && value) {
    joint.*member.value = *value;
  } else {
    throw std::logic_error("metric " + std::string(Info(m).name) + " cannot be set so");
  }
}

double WorstOf(Metric m, const std::vector<JointMetrics>& joints, double unheld) {
  double worst = 0.0;
  for (const JointMetrics& j : joints) worst = std::max(worst, ValueOr(m, j, unheld));
  return worst;
}

}  // namespace tsm
