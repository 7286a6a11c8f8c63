#pragma once
// Inverse design: from accuracy specs |q̃| <= e_q, |q̃̇| <= e_v to limits on
// Δ, γ, k1, k2 and ρ, by inverting eqs. (34), (35), (41), (42).
#include <optional>

#include "tsm/design/robustness_bounds.h"

namespace tsm {

struct AccuracySpec {
  double q_error = 0.0;     ///< required |q̃| [rad]
  double qdot_error = 0.0;  ///< required |q̃̇| [rad/s]
};

struct InverseDesign {
  /// Largest Δ meeting |q̃| <= e_q through eq. (42): e_q / (β/(β − η3) + 1).
  /// This is the paper's "Δ <= 0.00044".
  double delta_required;
  /// Largest Δ meeting |q̃̇| <= e_v through eq. (41) at the joint's γ: (β − η3) e_v^γ.
  double delta_required_qdot;
  /// Largest γ in (1, 2) with ((β − η3)⁻¹ Δ_required)^(1/γ) <= e_v (eq. 41 at
  /// Δ = delta_required): the paper's "γ <= 1.48". Empty when no γ in (1, 2) can.
  /// Equal to 2 (open bound) when every γ in (1, 2) meets it.
  std::optional<double> gamma_max;
  /// Smallest γ in (1, 2) meeting the same condition: 1 (open bound) when it
  /// holds down to γ → 1, as for the paper's specs; above 1 when the specs
  /// are loose enough (Δ_required / (β − η3) > 1 with e_v > 1) that a small γ
  /// is what fails. Empty exactly when gamma_max is.
  std::optional<double> gamma_min;
  /// Smallest k1 with Δ1 <= min(delta_required, delta_required_qdot), eq. (34).
  double k1_min;
  /// Smallest k2 at the joint's ρ with Δ2 <= the same Δ, eq. (35).
  double k2_min;
  /// Largest ρ in (0, 1) at the joint's k2 with Δ2 <= the same Δ, eq. (35);
  /// empty when none; 1 (open bound) when every ρ does.
  std::optional<double> rho_max;
};

/// Throws DesignError unless e_q, e_v > 0 (and the design is valid).
InverseDesign ComputeInverseDesign(const JointDesign& j, const AccuracySpec& spec, int joint);

}  // namespace tsm
