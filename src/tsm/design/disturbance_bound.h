#pragma once
// Lumped acceleration-level disturbance bound d̄ from torque-level bounds:
// |M0⁻¹(τ_d − F)|_i <= Σ_j |M0⁻¹(q)|_ij (D_j + ω_j) (eq. 28, docs/paper.md misprint 2),
// maximised over q = q_d(t) on a grid of the horizon.
#include "tsm/common/types.h"
#include "tsm/model/manipulator.h"
#include "tsm/reference/reference.h"

namespace tsm {

/// d̄ per joint [rad/s²] from D (|τ_d| bound) and ω (|F| bound) [N·m],
/// evaluated at `samples` + 1 evenly spaced instants of [0, horizon].
Vec AccelerationBoundFromTorque(const Manipulator& nominal, const Reference& reference,
                                double horizon, const Vec& D, const Vec& omega, int samples = 2000);

}  // namespace tsm
