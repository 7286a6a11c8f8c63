#pragma once
// What a simulation can resolve of the tracking error: below it a spec or an
// analytic bound cannot be checked by simulation (README, "Specs below what
// the simulation can resolve"). Per joint, the larger of
//  - the floating-point floor ε·S·√N: S the trajectory's scale (the largest
//    |q_d| over the horizon, |q(0)| and the initial error; likewise for q̇),
//    N = horizon/dt steps, each rounding at ε·S (a random walk);
//  - the integrator's floor: dopri5 holds each step's error to
//    abs_tol + rel_tol·S and resolves nothing finer (RK4 has no such floor).
#include <string>

#include "tsm/common/types.h"
#include "tsm/reference/reference.h"
#include "tsm/sim/simulation_options.h"

namespace tsm {

/// The resolution of q̃ or of q̃̇, per joint.
struct SignalResolution {
  Vec scale;           ///< S [rad] or [rad/s]
  Vec floating_point;  ///< ε·S·√N
  Vec integrator;      ///< abs_tol + rel_tol·S for dopri5, else 0
  double steps = 0.0;  ///< N

  double At(int j) const;
  Vec Values() const;  ///< At(j) for every joint
  /// "2.1e-13 rad (machine epsilon x the trajectory's scale 3.6 rad x sqrt(60000 steps))".
  std::string Explain(int j, const std::string& unit) const;
};

struct SimulationResolution {
  SignalResolution q, qdot;
};

/// The resolution of a run from (q0, qdot0) along `reference` under `options`.
SimulationResolution ResolutionOf(const Reference& reference, const Vec& q0, const Vec& qdot0,
                                  const SimulationOptions& options);

/// Per joint and part, the larger of the two (a study of several initial states).
SimulationResolution Coarser(const SimulationResolution& a, const SimulationResolution& b);

}  // namespace tsm
