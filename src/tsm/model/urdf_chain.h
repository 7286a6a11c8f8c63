#pragma once
// The serial chain a URDF describes from a base link to a tip link, with
// every body rigidly attached to it lumped in: what both engines simulate
// (the own one through orocos-kdl, MuJoCo through a model generated from
// this). One body per moving joint, in that joint's child-link frame:
//   - fixed joints on the path are folded into the body before them;
//   - side branches (links hanging off the path, and everything past the tip
//     link) are lumped into the body they hang on, their moving joints
//     locked at a given position (default 0);
//   - links between the base link and the first moving joint belong to the
//     fixed base and are ignored.
// docs/robots.md says what is read from a URDF and what is ignored.
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tsm/model/manipulator.h"
#include "tsm/model/urdf_document.h"

namespace tsm {

/// One moving joint and the rigid body it moves.
struct UrdfBody {
  std::string joint;  ///< the URDF joint
  std::string link;   ///< its child link: the body's frame
  /// Pose at q = 0 of the body frame in the previous body's frame (the base
  /// link's for the first): p_prev = rotation · p + translation.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();    ///< unit, in the body frame
  double mass = 0.0;                                  ///< [kg], lumped
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< centre of mass, body frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the centre of mass [kg·m²]
  std::vector<std::string> lumped;  ///< other links lumped in (fixed on the path, side branches)
};

/// A moving joint off the path, locked and lumped.
struct LockedJoint {
  std::string name;
  double position = 0.0;  ///< [rad] (or [m] for a prismatic joint)
  std::string body;       ///< the chain link it was lumped into
};

struct UrdfChain {
  std::string robot;             ///< <robot name>
  std::vector<UrdfBody> bodies;  ///< base to tip, one per moving joint
  /// The tip link's pose in the last body's frame (the fixed joints after
  /// the last moving joint): p_body = tip_rotation · p_tip + tip_translation.
  Eigen::Matrix3d tip_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d tip_translation = Eigen::Vector3d::Zero();
  std::vector<JointInfo> joints;  ///< the moving joints' names and limits
  std::vector<LockedJoint> locked;
  std::vector<std::string> unlimited;  ///< chain joints declared revolute without <limit>
  /// Per chain joint, the reflected rotor inertia the file declares.
  std::vector<std::optional<DeclaredRotorInertia>> rotor_inertia;
  /// Links with mass that are fixed to the base (the base link among them):
  /// ignored, as a fixed base does not move them.
  std::vector<std::string> base_links;
  /// What was taken as given although no rigid body has it: a link with
  /// mass 0 and a non-zero inertia, principal inertias that fail the
  /// triangle inequality (both occur in published models, e.g. the PUMA 560's
  /// link 1 and link 3 in Corke's toolbox).
  std::vector<std::string> warnings;
};

struct UrdfChainOptions {
  std::string base_link, tip_link;
  /// Positions of moving joints off the path [rad or m]; default 0.
  std::map<std::string, double> locked_positions;
};

/// Builds the chain from URDF text. Throws InvalidArgument naming `source`
/// and the element: not a URDF (quoting urdfdom), a xacro file, a missing
/// link, a prismatic, floating, planar or mimic joint on the path, a link
/// with a negative mass or an inertia that is not positive semidefinite, no
/// moving joint or more than kMaxDof, and a locked position for a joint that
/// is not off the path.
UrdfChain ReadUrdfChain(const std::string& xml, const std::string& source,
                        const UrdfChainOptions& options);

}  // namespace tsm
