#pragma once
// Whether one RK4 step resolves the law it integrates. Its four stages
// evaluate the law at t, twice at t + h/2 and at t + h; along a resolved
// trajectory the applied torque is smooth over the step, so the stages'
// second difference τ1 − τ2 − τ3 + τ4 and the two midpoint stages'
// disagreement are O(h²). Where the law is too stiff for the step
// (sig(s)^ρ near s = 0) the stages straddle the surface and differ by the
// reaching term itself (README, "Which torque a continuous run records").
#include <array>
#include <cmath>

#include "tsm/common/types.h"

namespace tsm {

/// A step resolves the law to this fraction of the torque scale: 0.1 %,
/// well inside the tuner's 2 % band on a peak or RMS torque.
inline constexpr double kStageResolution = 1e-3;

/// True when the stage torques `tau` (stages 1 to 4 of one RK4 step) agree
/// with a smooth torque to kStageResolution · `scale` on every joint.
inline bool StagesResolve(const std::array<Vec, 4>& tau, double scale) {
  const double tol = kStageResolution * scale;
  for (int i = 0; i < tau[0].size(); ++i) {
    const double curvature = std::fabs(tau[0](i) - tau[1](i) - tau[2](i) + tau[3](i));
    const double split = std::fabs(tau[1](i) - tau[2](i));
    if (!(curvature <= tol && split <= tol)) return false;  // NaN: unresolved
  }
  return true;
}

}  // namespace tsm
