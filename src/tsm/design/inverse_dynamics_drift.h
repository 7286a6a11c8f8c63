#pragma once
// What changes inside one sample of the held inverse-dynamics law
// (docs/sampled_certificate.md, "Inputs of the map"): the torque
// M0(q^m) v + C0(q^m, q̇^m) q̇^m + G0(q^m) was computed at the law's input
// but acts while the state moves, so the joint sees, besides v and the
// lumped disturbance of eq. (28),
//   δ = M0(q)⁻¹ [τ(q^m, q̇^m, v) − τ(q, q̇, v)],   τ = M0 v + C0 q̇ + G0,
// and the reference's acceleration q̈_d moves away from the value the law
// used; where the actuator clips the command, the clipped part acts as one
// more disturbance. All are bounded here from τ, M0 and their first
// derivatives along q_d(t), sampled on a grid of the horizon as d̄ is
// (design/lumped_disturbance.h).
#include <optional>
#include <utility>
#include <vector>

#include "tsm/common/types.h"
#include "tsm/model/manipulator.h"
#include "tsm/reference/reference.h"

namespace tsm {

/// A span of time [t0, t1] [s]: the bounds below are then taken over the
/// grid's instants in it and its two neighbours, instead of the whole horizon.
struct TimeWindow {
  double t0 = 0.0, t1 = 0.0;
};

class InverseDynamicsDrift {
 public:
  /// Tables at `instants` + 1 evenly spaced instants of [0, horizon].
  InverseDynamicsDrift(const Manipulator& nominal, const Reference& reference, double horizon,
                       int instants = 500);

  /// δ̄ per joint [rad/s²] when |q^m − q| <= dq, |q̇^m − q̇| <= dqdot and the
  /// law's command departs from q̈_d by at most `command` (per joint):
  ///   max_t Σ_j |M0⁻¹|_ij (Σ_l (|∂τ_j/∂q_l| + Σ_m |∂M0_jm/∂q_l| command_m) dq_l
  ///                        + Σ_l |∂τ_j/∂q̇_l| dqdot_l).
  Vec Bound(const Vec& dq, const Vec& dqdot, const Vec& command,
            const std::optional<TimeWindow>& window = std::nullopt) const;

  /// The acceleration [rad/s²] per joint of the torque the actuator clips
  /// off a command beyond `limit` [N·m], when the law's input lies within
  /// `reach_q`, `reach_qdot` of q_d, q̇_d and its command departs from q̈_d by
  /// at most `command`: max_t Σ_j |M0⁻¹|_ij max(0, τ̄_j − limit_j) with
  ///   τ̄ = |τ(q_d, q̇_d, q̈_d)| + |M0| command + (|∂τ/∂q| + |∂M0/∂q| command) reach_q
  ///       + |∂τ/∂q̇| reach_qdot.
  Vec ClippedBound(const Vec& reach_q, const Vec& reach_qdot, const Vec& command, const Vec& limit,
                   const std::optional<TimeWindow>& window = std::nullopt) const;

  /// The largest command [N·m] per joint when the law's input lies within
  /// `reach_q`, `reach_qdot` of q_d, q̇_d and its command departs from q̈_d by
  /// at most `command`: max_t τ̄ with τ̄ as for ClippedBound.
  Vec LargestCommand(const Vec& reach_q, const Vec& reach_qdot, const Vec& command,
                     const std::optional<TimeWindow>& window = std::nullopt) const;

  /// How far the command τ(q^m, q̇^m, q̈_d + u) [N·m] per joint moves from one
  /// sample to the next, when the law's input lies within `reach_q` of q_d
  /// and moves by at most `dq`, `dqdot` between the samples, |u| <= `command`
  /// and u moves by at most `command_step` (q̈_d by `period` times its jerk):
  ///   max_t (|M0| + Σ_l |∂M0/∂q_l| reach_q_l)(command_step + T sup|q⃛_d|)
  ///         + |∂τ/∂q| dq + Σ_l |∂M0/∂q_l| command dq_l + |∂τ/∂q̇| dqdot.
  Vec CommandStep(const Vec& reach_q, const Vec& dq, const Vec& dqdot, const Vec& command,
                  const Vec& command_step, double period,
                  const std::optional<TimeWindow>& window = std::nullopt) const;

  /// max_t |M0⁻¹| torque [rad/s²]: the acceleration of a torque error.
  Vec Acceleration(const Vec& torque, const std::optional<TimeWindow>& window = std::nullopt) const;

  /// sup |q̈_d(t') − q̈_d(t)| / |t' − t| on a 1 ms grid [rad/s³].
  const Vec& reference_jerk() const { return jerk_; }
  /// sup |q̇_d| [rad/s] and sup |q̈_d| [rad/s²] on the same grid.
  const Vec& reference_velocity() const { return qdot_max_; }
  const Vec& reference_acceleration() const { return qddot_max_; }

 private:
  struct Instant {
    Vec tau;      ///< |τ(q_d, q̇_d, q̈_d)|
    Mat m;        ///< |M0|
    Mat minv;     ///< |M0⁻¹|
    Mat dtau_dq;  ///< |∂τ/∂q| at v = q̈_d
    Mat dtau_dv;  ///< |∂τ/∂q̇|
    /// |∂M0_jm/∂q_l| at row j, column l·n + m (wider than a Mat holds).
    Eigen::MatrixXd dm_dq;
  };
  // |∂τ/∂q| dq + Σ_l |∂M0/∂q_l| command dq_l + |∂τ/∂q̇| dqdot at one instant [N·m].
  Vec TorqueChange(const Instant& in, const Vec& dq, const Vec& dqdot, const Vec& command) const;
  // Σ_l |∂M0/∂q_l| v dq_l at one instant [N·m].
  Vec MassChange(const Instant& in, const Vec& v, const Vec& dq) const;
  // τ̄ of ClippedBound at one instant [N·m].
  Vec MostAt(const Instant& in, const Vec& reach_q, const Vec& reach_qdot,
             const Vec& command) const;

  // The instants [first, last) that `window` covers (all without one).
  std::pair<size_t, size_t> Span(const std::optional<TimeWindow>& window) const;
  // max over those instants of at(instant), per joint.
  template <class F>
  Vec MaxOver(const std::optional<TimeWindow>& window, F at) const;

  int n_;
  double spacing_;  ///< between instants [s]
  std::vector<Instant> instants_;
  Vec jerk_, qdot_max_, qddot_max_;
};

}  // namespace tsm
