#include "tsm/design/coupling_extra.h"

namespace tsm {

CouplingExtra ExtraOf(const InverseDynamicsDrift& drift, double period,
                      const std::vector<SampledMeasurement>& measurement,
                      const std::vector<JointReach>& reach, const Vec& torque_limit,
                      const std::optional<TimeWindow>& window) {
  const int n = static_cast<int>(reach.size());
  Vec dq(n), dqdot(n), command(n), reach_q(n), reach_qdot(n);
  for (int i = 0; i < n; ++i) {
    const JointReach& c = reach[i];
    const SampledMeasurement& m = measurement[i];
    const double span = m.age + period;
    // on the set: |q̃̇| <= its bound (plus a sample's change), |ë| <= sup|u| + w̄
    const double accel = c.command + c.w_bar;
    const double edot = c.qdot_error + period * accel;
    dq(i) = m.e_error + span * (drift.reference_velocity()(i) + edot);
    dqdot(i) = m.edot_error + m.velocity_lag * (accel + m.qddot_ref) +
               span * (drift.reference_acceleration()(i) + accel);
    command(i) = c.command;
    reach_q(i) = c.q_error + dq(i);
    reach_qdot(i) = c.qdot_error + dqdot(i);
  }
  CouplingExtra out{drift.Bound(dq, dqdot, command, window), Vec::Zero(n)};
  if (torque_limit.size())
    out.clipped = drift.ClippedBound(reach_q, reach_qdot, command, torque_limit, window);
  return out;
}

}  // namespace tsm
