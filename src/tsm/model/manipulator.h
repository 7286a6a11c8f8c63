#pragma once
// Rigid n-joint manipulator, eq. (10): M(q) q̈ + C(q, q̇) q̇ + G(q) = τ.
//
// Implementations are immutable after construction, so one object can be
// shared read-only by many simulations on many threads; every call that
// needs scratch space takes the caller's ManipulatorData (CreateData()).
// The simulated plant and the controller's nominal model (M0, C0, G0,
// eq. 21) are separate objects; their difference is the model error F of
// eq. (22).
//
// Public calls are non-virtual and forward to protected Do* hooks, so a
// model overrides only what it computes faster than the generic formulas.
// The overloads without data create a workspace per call: for tests and
// one-off evaluations, not for loops.
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tsm/common/types.h"
#include "tsm/model/manipulator_data.h"

namespace tsm {

/// A joint's name and declared limits (infinite / zero where none is declared).
struct JointInfo {
  std::string name;
  double lower = -std::numeric_limits<double>::infinity();  ///< [rad]
  double upper = std::numeric_limits<double>::infinity();   ///< [rad]
  double effort = 0.0;  ///< declared effort limit [N·m]; 0 = none
};

class Manipulator {
 public:
  virtual ~Manipulator() = default;

  /// Number of joints n.
  virtual int dof() const = 0;
  /// Model name as used in problem specs (e.g. "planar_2r").
  virtual std::string name() const = 0;
  /// The joints, base to tip: "joint1" ... "jointn" without limits unless the
  /// model declares them.
  virtual std::vector<JointInfo> joints() const;
  /// A workspace for this model's dynamics calls (one per run or thread).
  virtual std::unique_ptr<ManipulatorData> CreateData() const;

  /// Inertia matrix M(q) [kg·m²], symmetric positive definite.
  Mat M(const Vec& q, ManipulatorData& data) const { return DoM(q, data); }
  /// Gravity torque G(q) [N·m].
  Vec G(const Vec& q, ManipulatorData& data) const { return DoG(q, data); }
  /// C(q, q̇) q̇ [N·m].
  Vec CoriolisTorque(const Vec& q, const Vec& qdot, ManipulatorData& data) const {
    return DoCoriolisTorque(q, qdot, data);
  }
  /// Forward dynamics q̈ = M⁻¹ (τ − C q̇ − G) [rad/s²].
  Vec ForwardDynamics(const Vec& q, const Vec& qdot, const Vec& tau, ManipulatorData& data) const {
    Vec qddot(q.size());
    DoForwardDynamics(q.data(), qdot.data(), tau, data, qddot.data());
    return qddot;
  }
  /// The same on joint values stored elsewhere, q̈ written in place (none of
  /// the inputs): the simulator's per-stage form, which reads its state and
  /// writes its derivative without a copy or a returned vector.
  void ForwardDynamicsInto(ConstVecMap q, ConstVecMap qdot, const Vec& tau, ManipulatorData& data,
                           VecMap qddot) const {
    DoForwardDynamics(q.data(), qdot.data(), tau, data, qddot.data());
  }
  /// Inverse dynamics τ = M q̈ + C q̇ + G [N·m]: the controller's eq. (24)
  /// term M0 v + C0 q̇ + G0 in one call (one recursion for a recursive model).
  Vec InverseDynamics(const Vec& q, const Vec& qdot, const Vec& qddot,
                      ManipulatorData& data) const {
    return DoInverseDynamics(q, qdot, qddot, data);
  }

  /// Optional capability: the Coriolis/centripetal matrix C(q, q̇)
  /// [kg·m²/s] with Ṁ − 2C skew-symmetric; nullopt when the model has none.
  virtual std::optional<Mat> CoriolisMatrix(const Vec& q, const Vec& qdot) const;
  /// Optional capability: the potential energy [J] whose gradient is G(q).
  virtual std::optional<double> PotentialEnergy(const Vec& q) const;

  /// A copy with every link mass and inertia multiplied by the given factor
  /// (one factor per link), for model-error studies.
  virtual std::unique_ptr<Manipulator> WithScaledLinks(const Vec& factors) const = 0;

  // One-off forms with a temporary workspace.
  Mat M(const Vec& q) const;
  Vec G(const Vec& q) const;
  Vec CoriolisTorque(const Vec& q, const Vec& qdot) const;
  Vec ForwardDynamics(const Vec& q, const Vec& qdot, const Vec& tau) const;
  Vec InverseDynamics(const Vec& q, const Vec& qdot, const Vec& qddot) const;
  /// Kinetic energy ½ q̇ᵀ M q̇ [J].
  double KineticEnergy(const Vec& q, const Vec& qdot) const;

 protected:
  virtual Mat DoM(const Vec& q, ManipulatorData& data) const = 0;
  virtual Vec DoG(const Vec& q, ManipulatorData& data) const = 0;
  virtual Vec DoCoriolisTorque(const Vec& q, const Vec& qdot, ManipulatorData& data) const = 0;
  /// Generic: M⁻¹ (τ − C q̇ − G) by Eigen's Cholesky in data. q, q̇ and q̈
  /// point to n = τ.size() values each, q̈ to none of the inputs: plain
  /// pointers pass in registers, where an Eigen::Map goes through memory.
  virtual void DoForwardDynamics(const double* q, const double* qdot, const Vec& tau,
                                 ManipulatorData& data, double* qddot) const;
  /// Generic: M q̈ + C q̇ + G.
  virtual Vec DoInverseDynamics(const Vec& q, const Vec& qdot, const Vec& qddot,
                                ManipulatorData& data) const;
};

}  // namespace tsm
