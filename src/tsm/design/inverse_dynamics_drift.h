#pragma once
// What changes inside one sample of the held inverse-dynamics law
// (docs/sampled_certificate.md, "Inputs of the map"): the torque
// M0(q^m) v + C0(q^m, q̇^m) q̇^m + G0(q^m) was computed at the law's input
// but acts while the state moves, so the joint sees, besides v and the
// lumped disturbance of eq. (28),
//   δ = M0(q)⁻¹ [τ(q^m, q̇^m, v) − τ(q, q̇, v)],   τ = M0 v + C0 q̇ + G0,
// and the reference's acceleration q̈_d moves away from the value the law
// used. Both are bounded here from first derivatives of τ and M0 along
// q_d(t), sampled on a grid of the horizon as d̄ is (design/lumped_disturbance.h).
#include <vector>

#include "tsm/common/types.h"
#include "tsm/model/manipulator.h"
#include "tsm/reference/reference.h"

namespace tsm {

class InverseDynamicsDrift {
 public:
  /// Tables at `instants` + 1 evenly spaced instants of [0, horizon].
  InverseDynamicsDrift(const Manipulator& nominal, const Reference& reference, double horizon,
                       int instants = 500);

  /// δ̄ per joint [rad/s²] when |q^m − q| <= dq, |q̇^m − q̇| <= dqdot and the
  /// law's command departs from q̈_d by at most `command` (per joint):
  ///   max_t Σ_j |M0⁻¹|_ij (Σ_l (|∂τ_j/∂q_l| + Σ_m |∂M0_jm/∂q_l| command_m) dq_l
  ///                        + Σ_l |∂τ_j/∂q̇_l| dqdot_l).
  Vec Bound(const Vec& dq, const Vec& dqdot, const Vec& command) const;

  /// sup |q̈_d(t') − q̈_d(t)| / |t' − t| on a 1 ms grid [rad/s³].
  const Vec& reference_jerk() const { return jerk_; }
  /// sup |q̇_d| [rad/s] and sup |q̈_d| [rad/s²] on the same grid.
  const Vec& reference_velocity() const { return qdot_max_; }
  const Vec& reference_acceleration() const { return qddot_max_; }

 private:
  struct Instant {
    Mat minv;      ///< |M0⁻¹|
    Mat dtau_dq;   ///< |∂τ/∂q| at v = q̈_d
    Mat dtau_dv;   ///< |∂τ/∂q̇|
    /// |∂M0_jm/∂q_l| at row j, column l·n + m (wider than a Mat holds).
    Eigen::MatrixXd dm_dq;
  };
  int n_;
  std::vector<Instant> instants_;
  Vec jerk_, qdot_max_, qddot_max_;
};

}  // namespace tsm
