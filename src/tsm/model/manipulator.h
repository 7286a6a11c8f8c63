#pragma once
// Rigid n-joint manipulator, eq. (10): M(q) q̈ + C(q, q̇) q̇ + G(q) = τ.
//
// Implementations are immutable after construction, so one object can be
// shared read-only by many simulations on many threads. The simulated plant
// and the controller's nominal model (M0, C0, G0, eq. 21) are separate
// objects; their difference is the model error F of eq. (22).
#include <memory>
#include <string>

#include "tsm/common/spd_solver.h"
#include "tsm/common/types.h"

namespace tsm {

class Manipulator {
 public:
  virtual ~Manipulator() = default;

  /// Number of joints n.
  virtual int dof() const = 0;
  /// Model name as used in problem specs (e.g. "planar_2r").
  virtual std::string name() const = 0;

  /// Inertia matrix M(q) [kg·m²], symmetric positive definite.
  virtual Mat M(const Vec& q) const = 0;
  /// Coriolis/centripetal matrix C(q, q̇) [kg·m²/s], with Ṁ − 2C skew-symmetric.
  virtual Mat C(const Vec& q, const Vec& qdot) const = 0;
  /// Gravity torque G(q) [N·m].
  virtual Vec G(const Vec& q) const = 0;
  /// Potential energy [J] whose gradient is G(q) (for energy checks).
  virtual double PotentialEnergy(const Vec& q) const = 0;

  /// C(q, q̇) q̇ [N·m]. Override when cheaper than forming C.
  virtual Vec CoriolisTorque(const Vec& q, const Vec& qdot) const { return C(q, qdot) * qdot; }

  /// A copy with every link mass and inertia multiplied by the given factor
  /// (one factor per link), for model-error studies.
  virtual std::unique_ptr<Manipulator> WithScaledLinks(const Vec& factors) const = 0;

  /// Forward dynamics q̈ = M⁻¹ (τ − C q̇ − G).
  Vec ForwardDynamics(const Vec& q, const Vec& qdot, const Vec& tau) const;
  /// The same, bit for bit, solving with `solver` (which reuses the factor of
  /// M when M(q) repeats, as for a plant whose inertia does not depend on q).
  /// The simulation's hot path: override with a closed form that performs
  /// the very same operations when forming M, C q̇ and G costs more.
  virtual Vec ForwardDynamics(const Vec& q, const Vec& qdot, const Vec& tau,
                              SpdSolver& solver) const;
  /// Kinetic energy ½ q̇ᵀ M q̇ [J].
  double KineticEnergy(const Vec& q, const Vec& qdot) const;
};

}  // namespace tsm
