#pragma once
// Analytic robustness bounds of the paper's Section 4, per joint, for the
// continuous TSM law (45) under a lumped disturbance |M0⁻¹(τ_d − F)| <= d̄.
#include <optional>

namespace tsm {

/// Gains, margins and disturbance bound of one joint.
struct JointDesign {
  double d_bar = 0.0;  ///< bound on |M0⁻¹(τ_d − F)|_i [rad/s²]
  double k1 = 0.0, k2 = 0.0, rho = 0.0;
  double beta = 0.0, gamma = 0.0;
  double eta1 = 0.0, eta2 = 0.0, eta3 = 0.0;  ///< margins, eqs. (29), (30), (40)
};

struct RobustnessBounds {
  double delta1;            ///< Δ1 = d̄/(k1 − η1), eq. (34)
  double delta2;            ///< Δ2 = (d̄/(k2 − η2))^(1/ρ), eq. (35)
  double delta;             ///< Δ = min(Δ1, Δ2), eq. (33)
  double qdot_error_bound;  ///< ((β − η3)⁻¹ Δ)^(1/γ), eq. (41)
  double q_error_bound;     ///< (β/(β − η3) + 1) Δ, eq. (42)
  /// Ours (not in the paper): the root x of (k1 − η1) x + (k2 − η2) x^ρ = d̄.
  /// Derivation: by eq. (25), ṡ_i = −βγ|q̃̇_i|^(γ−1) (k1 s + k2 sig(s)^ρ − d_i).
  /// Wherever (k1 − η1)|s| + (k2 − η2)|s|^ρ > d̄, the bracket has the sign of s
  /// and exceeds η1|s| + η2|s|^ρ in magnitude, so |s| decreases at least as
  /// fast as the paper's reaching condition (17) with gains η: the set
  /// |s| <= x is reached in finite time and is invariant. Both terms are
  /// non-negative, so (k1 − η1)Δ1 >= d̄ and (k2 − η2)Δ2^ρ >= d̄ each imply
  /// f(Δ) >= 0, hence x <= Δ: never looser than eq. (33), much tighter when
  /// Δ1 and Δ2 are of the same order.
  double delta_tight;
  double qdot_error_bound_tight;  ///< eq. (41) with Δ = delta_tight
  double q_error_bound_tight;     ///< eq. (42) with Δ = delta_tight
};

/// Throws DesignError unless η1 < k1, η2 < k2, 0 < η3 < β, η1, η2 > 0,
/// d̄ >= 0 and the gains are in range (k1, k2 > 0, 0 < ρ < 1, β > 0, 1 < γ < 2).
void ValidateJointDesign(const JointDesign& j, int joint);

/// Δ1, Δ2, Δ and the q̃, q̃̇ bounds of eqs. (33)–(35), (41), (42).
/// Precondition: ValidateJointDesign(j, ...) passed (η < k, 0 < η3 < β).
RobustnessBounds ComputeRobustnessBounds(const JointDesign& j);

/// q̃̇ bound of eq. (41) for a given ultimate bound Δ on |s|.
double QdotErrorBound(double delta, double beta, double gamma, double eta3);
/// q̃ bound of eq. (42) for a given ultimate bound Δ on |s|.
double QErrorBound(double delta, double beta, double eta3);
/// The root x >= 0 of a x + b x^ρ = d̄ (a, b > 0), by bisection to machine precision.
double SolveTightBound(double a, double b, double rho, double d_bar);

}  // namespace tsm
