#pragma once
// A serial arm described in URDF, with its dynamics from orocos-kdl:
// M(q) (ChainDynParam::JntToMass), C(q, q̇) q̇ (JntToCoriolis), G(q)
// (JntToGravity) and τ = M q̈ + C q̇ + G by recursive Newton–Euler
// (ChainIdSolver_RNE). The KDL solvers keep internal scratch state, so each
// run owns its own in UrdfData; the model itself is immutable.
#include <kdl/chain.hpp>
#include <memory>
#include <string>

#include "tsm/model/manipulator.h"

namespace tsm {

struct UrdfOptions {
  std::string base_link;  ///< root of the chain
  std::string tip_link;   ///< end of the chain
  Vec gravity;            ///< [m/s²] in the base frame, 3 entries (default (0, 0, −9.81))
};

class UrdfManipulator final : public Manipulator {
 public:
  /// Parses `xml` (`source` names it in errors, e.g. the file path). Throws
  /// InvalidArgument when the XML is not a URDF kdl_parser accepts, a link is
  /// missing, or the chain has no joint or more than kMaxDof.
  static std::unique_ptr<UrdfManipulator> FromString(const std::string& xml,
                                                     const std::string& source,
                                                     const UrdfOptions& options);
  static std::unique_ptr<UrdfManipulator> FromFile(const std::string& path,
                                                   const UrdfOptions& options);

  int dof() const override { return static_cast<int>(chain_.getNrOfJoints()); }
  std::string name() const override { return "urdf"; }
  std::unique_ptr<ManipulatorData> CreateData() const override;
  /// Σ −m_i gᵀ p_i over the links' centres of mass (forward kinematics).
  std::optional<double> PotentialEnergy(const Vec& q) const override;
  /// Each joint's link (with the fixed links after it, up to the next
  /// joint) has its mass and inertia scaled by that joint's factor.
  std::unique_ptr<Manipulator> WithScaledLinks(const Vec& factors) const override;

  const KDL::Chain& chain() const { return chain_; }

 protected:
  Mat DoM(const Vec& q, ManipulatorData& data) const override;
  Vec DoG(const Vec& q, ManipulatorData& data) const override;
  Vec DoCoriolisTorque(const Vec& q, const Vec& qdot, ManipulatorData& data) const override;
  /// One Newton–Euler recursion.
  Vec DoInverseDynamics(const Vec& q, const Vec& qdot, const Vec& qddot,
                        ManipulatorData& data) const override;

 private:
  UrdfManipulator(KDL::Chain chain, Vec gravity);

  KDL::Chain chain_;
  Vec gravity_;
};

}  // namespace tsm
