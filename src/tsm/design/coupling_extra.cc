#include "tsm/design/coupling_extra.h"

namespace tsm {

namespace {

// How far the law's input and the state go on the joints' sets.
struct Moves {
  Vec dq, dqdot;            // |input − state| at any instant of a sample
  Vec reach_q, reach_qdot;  // |input − reference|
  Vec step_q, step_qdot;    // |input_(k+1) − input_k|
  Vec command, command_step;
};

Moves MovesOf(const InverseDynamicsDrift& drift, double period,
              const std::vector<SampledMeasurement>& measurement,
              const std::vector<JointReach>& reach) {
  const int n = static_cast<int>(reach.size());
  Moves o{Vec(n), Vec(n), Vec(n), Vec(n), Vec(n), Vec(n), Vec(n), Vec(n)};
  for (int i = 0; i < n; ++i) {
    const JointReach& c = reach[i];
    const SampledMeasurement& m = measurement[i];
    const double span = m.age + period;
    // on the set: |q̃̇| <= its bound (plus a sample's change), |ë| <= sup|u| + w̄
    const double accel = c.command + c.w_bar;
    const double edot = c.qdot_error + period * accel;
    const double qdot = drift.reference_velocity()(i) + edot;
    const double qddot = drift.reference_acceleration()(i) + accel;
    const double qdot_input_error = m.edot_error + m.velocity_lag * (accel + m.qddot_ref);
    o.dq(i) = m.e_error + span * qdot;
    o.dqdot(i) = qdot_input_error + span * qddot;
    o.reach_q(i) = c.q_error + o.dq(i);
    o.reach_qdot(i) = c.qdot_error + o.dqdot(i);
    // two inputs a sample apart: the state's move and both inputs' errors
    o.step_q(i) = 2.0 * m.e_error + period * qdot;
    o.step_qdot(i) = 2.0 * qdot_input_error + period * qddot;
    o.command(i) = c.command;
    o.command_step(i) = c.command_step;
  }
  return o;
}

}  // namespace

CouplingExtra ExtraOf(const InverseDynamicsDrift& drift, double period,
                      const std::vector<SampledMeasurement>& measurement,
                      const std::vector<JointReach>& reach, const Vec& torque_limit,
                      const std::optional<TimeWindow>& window) {
  const Moves o = MovesOf(drift, period, measurement, reach);
  CouplingExtra out{drift.Bound(o.dq, o.dqdot, o.command, window), Vec::Zero(o.dq.size())};
  if (torque_limit.size())
    out.clipped = drift.ClippedBound(o.reach_q, o.reach_qdot, o.command, torque_limit, window);
  return out;
}

Vec CommandStepOf(const InverseDynamicsDrift& drift, double period,
                  const std::vector<SampledMeasurement>& measurement,
                  const std::vector<JointReach>& reach, const std::optional<TimeWindow>& window) {
  const Moves o = MovesOf(drift, period, measurement, reach);
  return drift.CommandStep(o.reach_q, o.step_q, o.step_qdot, o.command, o.command_step, period,
                           window);
}

}  // namespace tsm
