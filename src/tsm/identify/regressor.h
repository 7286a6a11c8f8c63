#pragma once
// The inverse-dynamics regressor of a serial revolute chain: τ = Y(q, q̇, q̈) φ,
// linear in φ = (π_1, …, π_n, [J_1 … J_n], [friction]), where π_i are body i's
// ten standard inertial parameters (tsm/identify/inertial_parameters.h), J_i
// the reflected rotor inertia of joint i (τ_i gains J_i q̈_i) and the
// friction columns those of tsm/model/friction.h (viscous q̇_i, Coulomb
// sgn_v(q̇_i), offset 1).
//
// Built like the recursive Newton–Euler algorithm (Featherstone, RBDA,
// Table 5.1): the outward pass gives each body's velocity (ω, v) and
// acceleration (ω̇, v̇ − a_g) in its own frame; body i's wrench about its
// origin is linear in π_i,
//   f = m (v̇ + ω × v) + (ω̇× + ω×ω×) h,
//   n = Ī ω̇ + ω × Ī ω − (v̇ + ω × v)× h,
// (Atkeson et al. 1986, eq. (8)); the inward pass carries each of the ten
// columns of body i to joints i, i − 1, …, 1 with the force transforms of
// the chain and projects them on the joint axes. docs/identification.md
// has the derivation.
#include <Eigen/Core>
#include <string>

#include "tsm/common/types.h"
#include "tsm/model/rigid_body_chain.h"

namespace tsm {

/// The friction columns of the regressor.
enum class FrictionColumns { kNone, kViscousCoulomb, kViscousCoulombOffset };

/// Which columns φ has, in order: 10 per body, then n rotor inertias (if any),
/// then per joint viscous and Coulomb (and offset) coefficients.
struct RegressorLayout {
  int n = 0;                                          ///< joints (= bodies)
  bool rotor_inertia = false;                         ///< J_i columns
  FrictionColumns friction = FrictionColumns::kNone;  ///< friction columns
  Vec coulomb_velocity;  ///< tanh smoothing of sign(q̇) per joint [rad/s]; empty or 0 = sign

  int FrictionPerJoint() const;
  int Columns() const;
  int RotorColumn(int joint) const;                ///< −1 without rotor columns
  int FrictionColumn(int joint, int which) const;  ///< which: 0 viscous, 1 Coulomb, 2 offset
  /// "body 3 mcx", "joint 2 rotor_inertia", "joint 1 viscous", …
  std::string ColumnName(int column) const;
  /// The unit of column's parameter.
  std::string ColumnUnit(int column) const;
};

/// Fills `rows` (n × layout.Columns()) with Y(q, q̇, q̈). The chain's inertial
/// parameters and rotor inertias are not read (only its kinematics and gravity).
void InverseDynamicsRegressor(const RigidBodyChain& chain, const RegressorLayout& layout,
                              const Vec& q, const Vec& qdot, const Vec& qddot,
                              Eigen::Ref<Eigen::MatrixXd> rows);

/// φ of a chain (its π_i and rotor inertias) with the given friction, laid out as `layout`.
Eigen::VectorXd ParametersOf(const RigidBodyChain& chain, const RegressorLayout& layout,
                             const Vec& viscous, const Vec& coulomb, const Vec& offset);

}  // namespace tsm
