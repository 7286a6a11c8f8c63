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

Vec FrictionalManipulator::DoForwardDynamics(const Vec& q, const Vec& qdot, const Vec& tau,
                                             ManipulatorData& data) const {
  return rigid_->ForwardDynamics(q, qdot, tau - friction_.Torque(qdot), data);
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
