#pragma once
// Everything one closed-loop simulation needs: the plant, its actuator
// limit, the reference, the controller (with its own nominal model), the
// disturbance, the initial state and optionally an external engine that
// integrates the plant. All parts are immutable and may be shared between
// concurrent simulations.
#include <memory>

#include "tsm/control/tsm_controller.h"
#include "tsm/model/manipulator.h"
#include "tsm/model/torque_limit.h"
#include "tsm/reference/reference.h"
#include "tsm/sim/disturbance.h"
#include "tsm/sim/plant_engine.h"

namespace tsm {

struct ClosedLoop {
  std::shared_ptr<const Manipulator> plant;
  TorqueLimit torque_limit = TorqueLimit::None(0);
  std::shared_ptr<const Reference> reference;
  std::shared_ptr<const TsmController> controller;
  Disturbance disturbance;
  Vec q0;     ///< initial joint positions [rad]
  Vec qdot0;  ///< initial joint velocities [rad/s]
  /// Integrates the plant in place of the simulator's own RK4 (null: the
  /// simulator integrates `plant`). `plant` still gives the joint count.
  std::shared_ptr<const PlantEngine> engine = nullptr;

  int dof() const { return plant->dof(); }
  /// Throws InvalidArgument when a part is missing or the joint counts differ.
  void Validate() const;
  /// Plant acceleration q̈ [rad/s²] at time t under the applied torque τ
  /// (after saturation), including the disturbance at its level.
  Vec PlantAcceleration(double t, const Vec& q, const Vec& qdot, const Vec& tau) const;
  /// The same written in place (Manipulator::ForwardDynamicsInto), with the
  /// disturbance value d = disturbance.Evaluate(t, dof()) supplied by the
  /// caller (a simulation evaluates it once per instant) and the run's own
  /// workspace of the plant (plant->CreateData()): a simulation's stage.
  void PlantAccelerationInto(ConstVecMap q, ConstVecMap qdot, const Vec& tau, const Vec& d,
                             ManipulatorData& plant_data, VecMap qddot) const {
    if (disturbance.level == DisturbanceLevel::kTorque) {
      plant->ForwardDynamicsInto(q, qdot, tau + d, plant_data, qddot);  // M q̈ + C q̇ + G = τ + τ_d
      return;
    }
    plant->ForwardDynamicsInto(q, qdot, tau, plant_data, qddot);  // q̈ = M⁻¹(τ − C q̇ − G) + d
    for (int i = 0; i < d.size(); ++i) qddot(i) += d(i);
  }
};

}  // namespace tsm
