#pragma once
// Closed-loop simulation with Boost.Odeint, continuous or sampled.
//
// Sound on the non-Lipschitz (sig(s)^ρ, sig(q̃̇)^(2−γ)) and discontinuous
// (sign, sat) right-hand sides of the TSM laws: the fixed-step RK4 path
// always terminates; the adaptive path has a step floor below which it
// steps anyway (counted in forced_steps). A non-finite state or one beyond
// divergence_limit ends the run with a status that says so; nothing past
// that instant is observed.
//
// What a record's torque is: in the continuous fixed-step path under a law
// continuous in s, the mean of the RK4 step that starts at it (weights 1, 2,
// 2, 1), with q̈ = Δq̇/h. A step whose four stages do not resolve the law
// (tsm/sim/stage_resolution.h: where sig(s)^ρ is too stiff for the step,
// at a reaching instant or in a stiff sliding phase, they straddle the
// surface) is taken again as two halves, recursively, down to h/32, within
// a work budget of two extra RK4 steps per step of the run (README, "Which
// torque a continuous run records"). A switching law
// (sign), dopri5 and sampled runs record the law's torque at each step
// point, an engine the torque it holds.
//
// With a plant engine in the loop (ClosedLoop::engine), the fixed-step
// continuous and the sampled paths advance the plant with the engine
// instead, which holds the torque and the disturbance over each of its steps
// (tsm/sim/plant_engine.h); dopri5 with an engine is refused.
#include <cstdint>
#include <string>
#include <vector>

#include "tsm/sim/closed_loop.h"
#include "tsm/sim/observer.h"
#include "tsm/sim/simulation_options.h"

namespace tsm {

enum class SimulationStatus {
  kOk,         ///< reached the horizon
  kDiverged,   ///< |q| or |q̇| exceeded divergence_limit
  kNonFinite,  ///< a NaN or inf appeared in the state or the torque
  kStepLimit,  ///< max_steps integration steps were taken before the horizon
  kStopped,    ///< an observer said it was done (Observer::Done)
};

struct SimulationResult {
  SimulationStatus status = SimulationStatus::kOk;
  std::string message;            ///< empty when ok
  double t_end = 0.0;             ///< last observed instant [s]
  std::int64_t steps = 0;         ///< accepted integration steps
  std::int64_t forced_steps = 0;  ///< dopri5 steps taken at the floor min_step
  std::int64_t halved_steps = 0;  ///< continuous RK4 steps taken again in halves
  bool ok() const { return status == SimulationStatus::kOk; }
};

std::string ToString(SimulationStatus status);

/// The instants at which a run with `options` evaluates the reference, on a
/// grid of spacing `spacing`: for tabulating a reference shared by many such
/// runs (TabulatedReference). Continuous fixed-step RK4: each step's start,
/// midpoint and end (spacing h/2); sampled: the sample instants, the
/// observed substep ends and the horizon (spacing T/substeps). No instants
/// for the adaptive method, whose steps depend on the run.
struct TimeGrid {
  double spacing = 0.0;  ///< [s]
  std::vector<double> instants;
};
TimeGrid ReferenceInstants(const SimulationOptions& options);

/// Runs one simulation; every observer sees every observation. Throws
/// InvalidArgument for an invalid loop or options, never for a numerical
/// failure (that is a status).
SimulationResult Simulate(const ClosedLoop& loop, const SimulationOptions& options,
                          const std::vector<Observer*>& observers);

}  // namespace tsm
