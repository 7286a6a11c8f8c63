#include "tsm/sim/accuracy_specs.h"

namespace tsm {

namespace {

bool HeldBy(const std::optional<double>& settle_time, double deadline) {
  return settle_time && *settle_time <= deadline;
}

}  // namespace

bool AccuracySpecs::JointMeets(const JointMetrics& m, int joint) const {
  const bool accurate = settle_deadline ? HeldBy(m.settle_time_q, *settle_deadline) &&
                                              HeldBy(m.settle_time_qdot, *settle_deadline)
                                        : m.final_abs_q_error <= q_error(joint) &&
                                              m.final_abs_qdot_error <= qdot_error(joint);
  const bool torque_ok = !peak_torque_limit || m.peak_torque <= (*peak_torque_limit)(joint);
  const bool chatter_ok = !chattering_budget || m.chattering_index <= *chattering_budget;
  return accurate && torque_ok && chatter_ok;
}

}  // namespace tsm
