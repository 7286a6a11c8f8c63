#pragma once
// What the joints' error sets add to each joint's disturbance w̄
// (docs/sampled_certificate.md, "δ̄, the clipped torque and q̈_d"): the drift
// of the held torque while q and q̇ move away from the law's input, and the
// acceleration of the torque the actuator clips. Both grow with every
// joint's set, which is why the arm's sets are certified together.
#include <vector>

#include "tsm/design/inverse_dynamics_drift.h"
#include "tsm/design/sampled_certificate.h"

namespace tsm {

/// How far one joint's error goes on a set: from a sample in it on.
struct JointReach {
  double q_error = 0.0;       ///< sup |q̃| [rad]
  double qdot_error = 0.0;    ///< sup |q̃̇| [rad/s]
  double command = 0.0;       ///< sup |u| of the law [rad/s²]
  double w_bar = 0.0;         ///< the w̄ the set was computed with [rad/s²]
  double command_step = 0.0;  ///< sup |u_(k+1) − u_k| [rad/s²]
};

struct CouplingExtra {
  Vec drift, clipped;  ///< [rad/s²] per joint
  Vec Total() const { return drift + clipped; }
};

/// The drift and clipped torque while every joint j stays within reach[j],
/// its law's input within measurement[j] (an input `age` old acting until
/// the end of the sample); no clipping when `torque_limit` is empty. Over
/// the whole horizon, or over `window` only.
CouplingExtra ExtraOf(const InverseDynamicsDrift& drift, double period,
                      const std::vector<SampledMeasurement>& measurement,
                      const std::vector<JointReach>& reach, const Vec& torque_limit,
                      const std::optional<TimeWindow>& window = std::nullopt);

/// How far each joint's command τ(q^m, q̇^m, q̈_d + u) [N·m] moves from one
/// sample to the next while every joint j stays within reach[j] (what a
/// torque-rate limit must allow for the actuator to apply every command).
Vec CommandStepOf(const InverseDynamicsDrift& drift, double period,
                  const std::vector<SampledMeasurement>& measurement,
                  const std::vector<JointReach>& reach,
                  const std::optional<TimeWindow>& window = std::nullopt);

}  // namespace tsm
