#pragma once
// An external engine that integrates the plant in place of the simulator's
// own Odeint RK4 (e.g. MuJoCo, tsm/sim/mujoco_engine.h), while the
// controller keeps its own nominal model. The engine is immutable and shared
// by concurrent runs; each run owns a stepper (its workspace and state).
//
// A step holds its load, the generalised force, fixed at the step's start:
// a continuous law driving an engine is evaluated once per step (a
// zero-order hold at the step rate), where the simulator's own RK4
// evaluates it at each stage. What changes within a step regardless of the
// controller (the disturbance) is a StageForce, which the engine evaluates
// at every stage of its integrator, as the own RK4 does: both engines then
// integrate the same equations.
#include <functional>
#include <memory>
#include <string>

#include "tsm/common/types.h"
#include "tsm/model/manipulator.h"

namespace tsm {

/// A generalised force at (t [s], q [rad], q̇ [rad/s]): adds a torque-level
/// part to `torque` [N·m] and an acceleration-level part to `acceleration`
/// [rad/s²] (applied as M(q)·acceleration). Both come in zeroed.
using StageForce = std::function<void(double t, const Vec& q, const Vec& qdot, Vec& torque,
                                      Vec& acceleration)>;

/// One run's plant state and workspace in an engine.
class PlantStepper {
 public:
  virtual ~PlantStepper() = default;
  /// Puts the plant at (q [rad], q̇ [rad/s]).
  virtual void SetState(const Vec& q, const Vec& qdot) = 0;
  /// The force evaluated at every stage from now on (none by default); set
  /// once per run, before the first Load.
  virtual void SetStageForce(StageForce force) = 0;
  /// Loads the plant, for the next Step from time t [s], with the
  /// generalised force `force` [N·m] held over the step; returns q̈ [rad/s²]
  /// at (t, the current state) under it and the stage force.
  virtual const Vec& Load(double t, const Vec& force) = 0;
  /// Advances the state by h [s] from the time of the last Load (which must
  /// have been made at the current state), the stage force evaluated at each
  /// stage.
  virtual void Step(double h) = 0;
  virtual const Vec& q() const = 0;
  virtual const Vec& qdot() const = 0;
};

class PlantEngine {
 public:
  virtual ~PlantEngine() = default;
  /// Number of joints n (the loop's).
  virtual int dof() const = 0;
  /// Engine name for messages (e.g. "mujoco").
  virtual std::string name() const = 0;
  /// A stepper for one run whose steps are mostly of length `step` [s]; it
  /// must not outlive the engine.
  virtual std::unique_ptr<PlantStepper> CreateStepper(double step) const = 0;
  /// The same engine, with its options, for another plant (e.g. a
  /// robustness sample's plant with scaled links). Throws InvalidArgument
  /// when the engine cannot take that model.
  virtual std::shared_ptr<const PlantEngine> ForPlant(const Manipulator& plant) const = 0;
};

}  // namespace tsm
