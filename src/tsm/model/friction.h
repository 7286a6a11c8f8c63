#pragma once
// Joint friction, per joint i (README, "Friction"):
//   τ_f,i(q̇) = viscous_i q̇_i + coulomb_i sgn_v(q̇_i) + offset_i,
// sgn_v(x) = tanh(x / v) with v = coulomb_velocity_i > 0 (a smoothed sign),
// sign(x) for v = 0 (sign(0) = 0). It opposes motion in M q̈ + C q̇ + G +
// τ_f(q̇) = τ; offset is a constant torque (e.g. a sensor offset) of either sign.
#include "tsm/common/types.h"

namespace tsm {

struct Friction {
  Vec viscous;           ///< [N·m·s/rad], >= 0
  Vec coulomb;           ///< [N·m], >= 0
  Vec offset;            ///< [N·m]
  Vec coulomb_velocity;  ///< [rad/s], >= 0; 0 = the exact sign

  /// Every coefficient 0 for n joints.
  static Friction None(int n);
  /// τ_f(q̇) [N·m].
  Vec Torque(const Vec& qdot) const;
  /// Throws InvalidArgument naming the coefficient (e.g. "friction.coulomb[2]")
  /// unless each has n finite entries in its range.
  void Validate(int n) const;
};

}  // namespace tsm
