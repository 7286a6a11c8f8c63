#include "tsm/study/spec_margin.h"

#include <algorithm>
#include <cmath>

namespace tsm {
namespace {

double Relative(double spec, double achieved) { return (spec - achieved) / spec; }

std::vector<SpecMargin> JointMargin(const ProblemSpec& spec, const JointMetrics& m,
                                    const ErrorMaxima& after, double horizon, int j) {
  std::vector<SpecMargin> out;
  const bool deadline = spec.settle_deadline.has_value();
  out.push_back(
      {"q_error", Relative(spec.q_error(j), deadline ? after.q()(j) : m.final_abs_q_error)});
  out.push_back({"qdot_error", Relative(spec.qdot_error(j),
                                        deadline ? after.qdot()(j) : m.final_abs_qdot_error)});
  if (deadline) {
    const double settle =
        std::max(m.settle_time_q.value_or(horizon), m.settle_time_qdot.value_or(horizon));
    out.push_back({"settle_deadline", Relative(*spec.settle_deadline, settle)});
  }
  if (spec.peak_torque_limit)
    out.push_back({"peak_torque", Relative((*spec.peak_torque_limit)(j), m.peak_torque)});
  if (spec.chattering_budget)
    out.push_back({"chattering", Relative(*spec.chattering_budget, m.chattering_index)});
  return out;
}

}  // namespace

std::vector<double> RunMargin::JointMargins() const {
  std::vector<double> out;
  for (const std::vector<SpecMargin>& joint : per_joint) {
    double least = HUGE_VAL;
    for (const SpecMargin& m : joint) least = std::min(least, m.value);
    out.push_back(least);
  }
  return out;
}

ErrorMaxima::ErrorMaxima(int dof, double from)
    : from_(from), q_(Vec::Zero(dof)), qdot_(Vec::Zero(dof)) {}

void ErrorMaxima::Observe(const StepRecord& r) {
  if (r.t < from_) return;
  q_ = q_.cwiseMax(r.e.cwiseAbs());
  qdot_ = qdot_.cwiseMax(r.edot.cwiseAbs());
}

RunMargin MarginOf(const ProblemSpec& spec, SimulationStatus status,
                   const std::vector<JointMetrics>& joints, const ErrorMaxima& after_deadline,
                   double horizon) {
  RunMargin r;
  if (status != SimulationStatus::kOk) {
    r.value = kFailedRunMargin;
    r.spec = "completed";
    r.per_joint.assign(spec.dof, {{"completed", kFailedRunMargin}});
    return r;
  }
  r.value = HUGE_VAL;
  for (int j = 0; j < spec.dof; ++j) {
    r.per_joint.push_back(JointMargin(spec, joints[j], after_deadline, horizon, j));
    for (const SpecMargin& m : r.per_joint.back()) {
      if (m.value >= r.value) continue;
      r.value = m.value;
      r.joint = j;
      r.spec = m.spec;
    }
  }
  return r;
}

}  // namespace tsm
