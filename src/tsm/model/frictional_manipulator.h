#pragma once
// A manipulator with joint friction (tsm/model/friction.h): any model's
// rigid-body dynamics plus τ_f(q̇), eq. (10) with the friction on the left:
//   M(q) q̈ + C(q, q̇) q̇ + G(q) + τ_f(q̇) = τ.
// As a plant, the friction is part of the simulated dynamics; as the
// nominal model, the controller's eq. (24) feeds F0(q̇) forward through
// InverseDynamics, and the analysis sees a friction mismatch in the model
// error of eq. (22). M, C q̇ and G are the rigid model's.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tsm/model/friction.h"
#include "tsm/model/manipulator.h"

namespace tsm {

class FrictionalManipulator final : public Manipulator {
 public:
  /// Throws InvalidArgument (Friction::Validate) for coefficients that do
  /// not fit `rigid`'s joints.
  FrictionalManipulator(std::shared_ptr<const Manipulator> rigid, Friction friction);

  int dof() const override { return rigid_->dof(); }
  std::string name() const override { return rigid_->name(); }
  std::vector<JointInfo> joints() const override { return rigid_->joints(); }
  std::unique_ptr<ManipulatorData> CreateData() const override { return rigid_->CreateData(); }
  std::optional<Mat> CoriolisMatrix(const Vec& q, const Vec& qdot) const override {
    return rigid_->CoriolisMatrix(q, qdot);
  }
  std::optional<double> PotentialEnergy(const Vec& q) const override {
    return rigid_->PotentialEnergy(q);
  }
  /// The rigid model's scaled links, with the same friction.
  std::unique_ptr<Manipulator> WithScaledLinks(const Vec& factors) const override;

  const Manipulator& rigid() const { return *rigid_; }
  const Friction& friction() const { return friction_; }

 protected:
  Mat DoM(const Vec& q, ManipulatorData& data) const override { return rigid_->M(q, data); }
  Vec DoG(const Vec& q, ManipulatorData& data) const override { return rigid_->G(q, data); }
  Vec DoCoriolisTorque(const Vec& q, const Vec& qdot, ManipulatorData& data) const override {
    return rigid_->CoriolisTorque(q, qdot, data);
  }
  /// The rigid model's forward dynamics under τ − τ_f(q̇).
  void DoForwardDynamics(const double* q, const double* qdot, const Vec& tau, ManipulatorData& data,
                         double* qddot) const override;
  /// The rigid model's τ + τ_f(q̇).
  Vec DoInverseDynamics(const Vec& q, const Vec& qdot, const Vec& qddot,
                        ManipulatorData& data) const override;

 private:
  std::shared_ptr<const Manipulator> rigid_;
  Friction friction_;
};

/// The model without its friction (itself when it has none).
const Manipulator& RigidPart(const Manipulator& model);
/// τ_f(q̇) of the model (zero when it has no friction) [N·m].
Vec FrictionTorque(const Manipulator& model, const Vec& qdot);

}  // namespace tsm
