#pragma once
// A sampled-data estimate of the ultimate bound on |s| (not a guarantee).
//
// The continuous-time bounds of eqs. (33)–(35) do not hold for a law that is
// computed every T seconds from the state at t_k and held. Writing the held
// law as the continuous one plus an error e(t) = w(t_k) − w(t) + m(t), with
// w = (1/(βγ)) sig(q̃̇)^(2−γ) + k1 s + k2 sig(s)^ρ the feedback of eq. (24)
// and m the drift of the feedforward M0⁻¹(M0 q̈_d + C0 q̇ + G0) over the
// period, the closed loop obeys eq. (25) with d̄ replaced by d̄ + ē, ē ≥ |e|:
//   ṡ = βγ |q̃̇|^(γ−1) (d + e − k1 s − k2 sig(s)^ρ).
// So Δ(T) is eq. (33) at d̄ + ē. To bound e, assume the state is already in
// the set the estimate describes: |s| ≤ Δ, |q̃̇| ≤ V (eq. 41 at Δ). There
//   |q̃̈| ≤ A = V^(2−γ)/(βγ) + k1 Δ + k2 Δ^ρ + d̄ + ē,
//   |ṡ| ≤ S = βγ V^(γ−1) (d̄ + ē + k1 Δ + k2 Δ^ρ),
// and over one input age τ = (1 + delay) T, with |sig(a)^α − sig(b)^α| ≤
// 2^(1−α) |a − b|^α (0 < α < 1) and an encoder of resolution ε moving q̃
// (hence s) by up to ε/2,
//   ē = 2^(γ−1) (τ A)^(2−γ)/(βγ) + k1 σ + k2 2^(1−ρ) σ^ρ + τ ṁ,  σ = τ S + ε/2,
// with ṁ the feedforward's rate along q_d. Δ and ē are found together by
// fixed-point iteration from ē = 0 (an increasing sequence): when it does not
// settle, the rate is too low for any such estimate. It ignores the velocity
// estimate's error and assumes the state has entered the set; it is tested
// to bound the simulated final |s| of the paper's Fig. 4 task, and labelled
// an estimate wherever it is shown.
#include "tsm/design/robustness_bounds.h"
#include "tsm/model/manipulator.h"
#include "tsm/reference/reference.h"

namespace tsm {

struct SampledDataInput {
  double input_age = 0.0;         ///< τ = (1 + delay in samples) T [s]
  double feedforward_rate = 0.0;  ///< ṁ: sup |d/dt M0⁻¹ τ_ff| along q_d [rad/s³]
  double quantization = 0.0;      ///< ε: encoder resolution [rad]; 0 for none
};

struct SampledDataEstimate {
  bool converged = false;   ///< false: no fixed point (the rate is too low)
  double e_bar = 0.0;       ///< ē [rad/s²]
  double delta = 0.0;       ///< eq. (33) at d̄ + ē
  double qdot_bound = 0.0;  ///< eq. (41) at that Δ [rad/s]
  double q_bound = 0.0;     ///< eq. (42) at that Δ [rad]
  int iterations = 0;
};

/// The estimate for joint design `j` (validated: ValidateJointDesign).
SampledDataEstimate EstimateSampledData(const JointDesign& j, const SampledDataInput& in);

/// ṁ per joint: max over [0, horizon] of |d/dt M0(q_d)⁻¹ τ_ff|, τ_ff the
/// nominal inverse dynamics along q_d, by central differences on a 1 ms grid.
Vec FeedforwardRate(const Manipulator& nominal, const Reference& reference, double horizon);

}  // namespace tsm
