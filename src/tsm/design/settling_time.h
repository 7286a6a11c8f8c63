#pragma once
// Settling-time bounds of Theorem 1, eq. (8), and of eq. (10).

namespace tsm {

/// TSM ẋ = −β sig(x)^γ, 0 < γ < 1: T = |x0|^(1−γ) / (β (1 − γ)), eq. (8) first form.
double TsmSettlingTime(double x0, double beta, double gamma);

/// Fast TSM ẋ = −α x − β sig(x)^γ: T = ln((α|x0|^(1−γ) + β)/β) / (α (1 − γ)),
/// eq. (8) second form and eq. (10) with V = |x|.
double FastTsmSettlingTime(double x0, double alpha, double beta, double gamma);

/// Reaching time of s from s0 to 0 under the reaching law (17),
/// ṡ = −k1 s − k2 sig(s)^ρ: eq. (10) with α = k1, β = k2, γ = ρ. The closed
/// loop (19) multiplies this law by βγ|q̃̇|^(γ−1), so this is the paper's
/// idealised figure, not a strict bound on the closed loop.
double ReachingTime(double s0, double k1, double k2, double rho);

/// Time to slide from q̃ = e0 to 0 along s = 0, where q̃̇ = −sig(q̃/β)^(1/γ):
/// eq. (8) with coefficient β^(−1/γ) and power 1/γ, i.e.
/// T = γ/(γ − 1) β^(1/γ) |e0|^(1 − 1/γ).
double SlidingTime(double e0, double beta, double gamma);

}  // namespace tsm
