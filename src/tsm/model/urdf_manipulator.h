#pragma once
// A serial arm described in URDF. Its dynamics come from the own recursive
// algorithms (tsm/model/rigid_body_dynamics.h: Newton–Euler for τ, C q̇ + G
// and G, the composite-rigid-body algorithm for M, the articulated-body
// algorithm for q̈), or, with UrdfDynamics::kKdl, from orocos-kdl: M(q)
// (ChainDynParam::JntToMass), C(q, q̇) q̇ (JntToCoriolis), G(q)
// (JntToGravity), τ by ChainIdSolver_RNE. Both keep scratch state, so each
// run owns its own in UrdfData; the model itself is immutable.
//
// The chain is the URDF's path from base_link to tip_link with every body
// rigidly attached to it lumped in (tsm/model/urdf_chain.h): one KDL segment
// per moving joint. Joints on the path: revolute and continuous (q in rad)
// and fixed; prismatic, floating, planar and mimic joints there are refused.
// An optional reflected actuator inertia G²·Jm per joint is added to M's
// diagonal only (no gyroscopic terms), as the robotics toolboxes model it.
#include <kdl/chain.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tsm/model/manipulator.h"
#include "tsm/model/rigid_body_chain.h"
#include "tsm/model/urdf_chain.h"

namespace tsm {

/// Which implementation computes the dynamics (the other is the cross-check).
enum class UrdfDynamics {
  kTsm,  ///< the own recursive algorithms (default)
  kKdl,  ///< orocos-kdl's solvers
};

struct UrdfOptions {
  std::string base_link;      ///< root of the chain
  std::string tip_link;       ///< end of the chain
  Vec gravity;                ///< [m/s²] in the base frame, 3 entries (empty: (0, 0, −9.81))
  Vec joint_inertia = Vec();  ///< [kg·m²] per joint, added to M's diagonal (empty: none)
  /// Take joint_inertia from the file's <transmission> (Drake's
  /// drake:rotor_inertia, drake:gear_ratio) or <dynamics armature>, 0 where
  /// it declares none; joint_inertia must then be empty.
  bool joint_inertia_from_file = false;
  /// Positions of the moving joints off the chain, which are locked [rad or
  /// m]; default 0.
  std::map<std::string, double> locked_positions = {};
  UrdfDynamics dynamics = UrdfDynamics::kTsm;
};

class UrdfManipulator final : public Manipulator {
 public:
  /// Parses `xml` (`source` names it in errors, e.g. the file path). Throws
  /// InvalidArgument naming the source and the element when the XML is not a
  /// URDF, a link is missing, a joint type is not supported, a link has a
  /// negative mass or an inertia that is not positive semidefinite, or the
  /// chain has no moving joint or more than kMaxDof.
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
  /// The same chain as the own algorithms' plain data: scaled links, the
  /// joint inertia as rotor inertia, the gravity.
  const RigidBodyChain& rigid_body_chain() const { return rbc_; }
  UrdfDynamics dynamics() const { return source_->options.dynamics; }
  /// Names and limits as the URDF declares them (lower/upper of a continuous
  /// joint or a revolute joint without <limit>: ±inf).
  std::vector<JointInfo> joints() const override { return source_->chain.joints; }
  /// The chain as read: bodies, what was lumped and locked, where the joint
  /// inertia came from.
  const UrdfChain& urdf_chain() const { return source_->chain; }
  /// The URDF text, where it came from and the options it was built with
  /// (an independent engine loads the same description).
  const std::string& xml() const { return source_->xml; }
  const std::string& source() const { return source_->name; }
  const UrdfOptions& options() const { return source_->options; }
  /// Product of the WithScaledLinks factors applied so far, per joint.
  const Vec& link_scale() const { return link_scale_; }
  const Vec& gravity() const { return gravity_; }
  const Vec& joint_inertia() const { return joint_inertia_; }
  /// Whether joint_inertia() is the file's (UrdfOptions::joint_inertia_from_file).
  bool joint_inertia_from_file() const { return source_->joint_inertia_from_file; }

 protected:
  Mat DoM(const Vec& q, ManipulatorData& data) const override;
  Vec DoG(const Vec& q, ManipulatorData& data) const override;
  Vec DoCoriolisTorque(const Vec& q, const Vec& qdot, ManipulatorData& data) const override;
  /// M(q) by JntToMass and C q̇ + G by one Newton–Euler pass at q̈ = 0: two
  /// recursions instead of three (JntToCoriolis and JntToGravity).
  void DoForwardDynamics(const double* q, const double* qdot, const Vec& tau, ManipulatorData& data,
                         double* qddot) const override;
  /// One Newton–Euler recursion.
  Vec DoInverseDynamics(const Vec& q, const Vec& qdot, const Vec& qddot,
                        ManipulatorData& data) const override;

 private:
  struct Source {
    std::string xml, name;
    UrdfOptions options;  ///< resolved: joint_inertia filled in, joint_inertia_from_file false
    UrdfChain chain;
    bool joint_inertia_from_file = false;
  };
  UrdfManipulator(KDL::Chain chain, RigidBodyChain rbc, std::shared_ptr<const Source> source,
                  Vec link_scale);
  bool kdl() const { return source_->options.dynamics == UrdfDynamics::kKdl; }
  /// M(q) (with the joint inertia) into data.m, q into the KDL input array.
  void MassIntoData(const Vec& q, ManipulatorData& data) const;

  KDL::Chain chain_;
  RigidBodyChain rbc_;
  std::shared_ptr<const Source> source_;
  Vec gravity_, joint_inertia_, link_scale_;
};

}  // namespace tsm
