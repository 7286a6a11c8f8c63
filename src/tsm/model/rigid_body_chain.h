#pragma once
// A serial chain of revolute joints as plain data, for the rigid-body
// dynamics of tsm/model/rigid_body_dynamics.h. Immutable once filled and
// free of heap storage, so one model can be shared by any number of threads.
//
// Body i's parent is body i − 1; body −1 is the fixed base. The pose of body
// i in its parent's frame is
//   (rotation[i], translation[i]) ∘ Rot(axis[i], q_i),
// i.e. p_parent = rotation[i] Rot(axis[i], q_i) p_child + translation[i]:
// exactly a URDF revolute joint with <origin> (rotation, translation) and
// <axis> axis, with the fixed joints between two moving ones folded in.
#include <Eigen/Core>
#include <array>

#include "tsm/common/types.h"

namespace tsm {

struct RigidBodyChain {
  /// Moving joints, 1..kMaxDof.
  int n = 0;
  /// Pose of body i's frame at q_i = 0 in its parent's frame (the base frame for i = 0).
  std::array<Eigen::Matrix3d, kMaxDof> rotation;
  std::array<Eigen::Vector3d, kMaxDof> translation;  ///< [m]
  /// Unit revolute axis of joint i, in body i's frame (also in the frame at q_i = 0).
  std::array<Eigen::Vector3d, kMaxDof> axis;
  std::array<double, kMaxDof> mass;          ///< [kg]
  std::array<Eigen::Vector3d, kMaxDof> com;  ///< centre of mass in body i's frame [m]
  /// Rotational inertia about the centre of mass, in body i's axes [kg·m²].
  std::array<Eigen::Matrix3d, kMaxDof> inertia_com;
  /// Reflected rotor inertia r²·J of joint i [kg·m²]: adds J·q̈_i to τ_i and J to M's
  /// diagonal only (no gyroscopic coupling), as the robotics toolboxes model it.
  std::array<double, kMaxDof> rotor_inertia;
  /// Gravitational acceleration in the base frame [m/s²].
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
};

}  // namespace tsm
