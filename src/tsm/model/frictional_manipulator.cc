#include "tsm/model/frictional_manipulator.h"

#include <utility>

namespace tsm {

FrictionalManipulator::FrictionalManipulator(std::shared_ptr<const Manipulator> rigid,
                                             Friction friction)
    : rigid_(std::move(rigid)), friction_(std::move(friction)) {
  friction_.Validate(rigid_->dof());
}

std::unique_ptr<Manipulator> FrictionalManipulator::WithScaledLinks(const Vec& factors) const {
  return std::make_unique<FrictionalManipulator>(
      std::shared_ptr<const Manipulator>(rigid_->WithScaledLinks(factors)), friction_);
}

void FrictionalManipulator::DoForwardDynamics(const double* q, const double* qdot, const Vec& tau,
                                              ManipulatorData& data, double* qddot) const {
  const int n = static_cast<int>(tau.size());
  rigid_->ForwardDynamicsInto(ConstVecMap(q, n), ConstVecMap(qdot, n),
                              tau - friction_.Torque(ConstVecMap(qdot, n)), data, VecMap(qddot, n));
}

Vec FrictionalManipulator::DoInverseDynamics(const Vec& q, const Vec& qdot, const Vec& qddot,
                                             ManipulatorData& data) const {
  return rigid_->InverseDynamics(q, qdot, qddot, data) + friction_.Torque(qdot);
}

const Manipulator& RigidPart(const Manipulator& model) {
  const auto* f = dynamic_cast<const FrictionalManipulator*>(&model);
  return f ? f->rigid() : model;
}

Vec FrictionTorque(const Manipulator& model, const Vec& qdot) {
  const auto* f = dynamic_cast<const FrictionalManipulator*>(&model);
  return f ? f->friction().Torque(qdot) : Vec::Zero(qdot.size());
}

}  // namespace tsm
