#pragma once
// Serial chains for the rigid-body dynamics test and benchmark
// (tsm/model/rigid_body_dynamics.h): random chains, two real arms, and the
// same chain as an orocos-kdl KDL::Chain, the independent reference.
#include <Eigen/Geometry>
#include <cmath>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>
#include <string>

#include "tsm/common/random.h"
#include "tsm/common/types.h"
#include "tsm/model/rigid_body_chain.h"

namespace tsm::test {

// Draws are made one statement each: the order in which a call's arguments are evaluated is
// unspecified, and the chains must be the same with every compiler.

/// Three uniform draws on [lo, hi), in order.
inline Eigen::Vector3d RandomVector(Rng& rng, double lo, double hi) {
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v(k) = rng.Uniform(lo, hi);
  return v;
}

/// A rotation uniform over SO(3): a unit quaternion from four normals.
inline Eigen::Matrix3d RandomRotation(Rng& rng) {
  Eigen::Vector4d u;
  for (int k = 0; k < 4; ++k) u(k) = rng.Normal();
  return Eigen::Quaterniond(u(0), u(1), u(2), u(3)).normalized().toRotationMatrix();
}

/// A unit vector uniform over the sphere.
inline Eigen::Vector3d RandomUnit(Rng& rng) {
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v(k) = rng.Normal();
  return v.normalized();
}

/// A rotational inertia about the centre of mass with products of inertia: principal moments
/// (b + c, a + c, a + b) from the second moments a, b, c > 0 of the mass distribution along
/// the principal axes, so positive definite and strictly triangular (each moment below the sum
/// of the other two), then turned to random principal axes.
inline Eigen::Matrix3d RandomInertia(Rng& rng, double mass) {
  const double a = mass * rng.Uniform(5e-4, 2e-2);
  const double b = mass * rng.Uniform(5e-4, 2e-2);
  const double c = mass * rng.Uniform(5e-4, 2e-2);
  const Eigen::Matrix3d q = RandomRotation(rng);
  return q * Eigen::Vector3d(b + c, a + c, a + b).asDiagonal() * q.transpose();
}

/// A random n-joint chain: joint frames turned and shifted at random (translations up to
/// 0.3 m per axis), unit axes with |a_z| <= 0.9 (at least 25° away from ±z, the usual URDF
/// axis, so that a mix-up of frames cannot hide behind it), masses 0.1–5 kg, centres of mass
/// up to 0.15 m per axis off the joint frame, inertias of RandomInertia, and rotor inertias
/// 0.01–0.2 kg·m² when `rotor`.
inline RigidBodyChain RandomChain(Rng& rng, int n, bool rotor) {
  RigidBodyChain c;
  c.n = n;
  for (int i = 0; i < n; ++i) {
    c.rotation[i] = RandomRotation(rng);
    c.translation[i] = RandomVector(rng, -0.3, 0.3);
    do {
      c.axis[i] = RandomUnit(rng);
    } while (std::abs(c.axis[i].z()) > 0.9);
    c.mass[i] = rng.Uniform(0.1, 5.0);
    c.com[i] = RandomVector(rng, -0.15, 0.15);
    c.inertia_com[i] = RandomInertia(rng, c.mass[i]);
    c.rotor_inertia[i] = rotor ? rng.Uniform(0.01, 0.2) : 0.0;
  }
  return c;
}

/// A joint-space vector uniform on [lo, hi) per entry.
inline Vec RandomJointVec(Rng& rng, int n, double lo, double hi) {
  Vec v(n);
  for (int i = 0; i < n; ++i) v(i) = rng.Uniform(lo, hi);
  return v;
}

/// The same chain for orocos-kdl. Segment i's root frame is body i − 1's: its joint turns about
/// the line through `translation` along rotation·axis (both in the root frame, as KDL::Joint's
/// origin and axis are), and its tip frame at q = 0 is (rotation, translation), so the tip is
/// (rotation, translation) ∘ Rot(axis, q), body i's frame. KDL::RigidBodyInertia takes the
/// centre of mass in the tip frame and the rotational inertia about the centre of mass
/// (kdl/rigidbodyinertia.hpp). The rotor inertia is left out: KDL::Joint's own inertia term is
/// not used by every KDL solver alike, so callers add J by hand.
inline KDL::Chain ToKdlChain(const RigidBodyChain& c) {
  KDL::Chain chain;
  for (int i = 0; i < c.n; ++i) {
    const Eigen::Matrix3d& r = c.rotation[i];
    const Eigen::Vector3d& p = c.translation[i];
    const Eigen::Vector3d axis = r * c.axis[i];
    const KDL::Vector origin(p.x(), p.y(), p.z());
    const KDL::Frame tip(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2),
                                       r(2, 0), r(2, 1), r(2, 2)),
                         origin);
    const Eigen::Matrix3d& in = c.inertia_com[i];
    const KDL::RotationalInertia rot(in(0, 0), in(1, 1), in(2, 2), in(0, 1), in(0, 2), in(1, 2));
    const KDL::RigidBodyInertia inertia(c.mass[i],
                                        KDL::Vector(c.com[i].x(), c.com[i].y(), c.com[i].z()), rot);
    const std::string name = "joint" + std::to_string(i + 1);
    chain.addSegment(KDL::Segment(
        "link" + std::to_string(i + 1),
        KDL::Joint(name, origin, KDL::Vector(axis.x(), axis.y(), axis.z()), KDL::Joint::RotAxis),
        tip, inertia));
  }
  return chain;
}

namespace random_chain_internal {

// URDF rpy = (roll, 0, 0): Rx(roll).
inline Eigen::Matrix3d RotX(double roll) {
  return Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

// Inertia tensor from URDF's six numbers.
inline Eigen::Matrix3d Tensor(double ixx, double ixy, double ixz, double iyy, double iyz,
                              double izz) {
  Eigen::Matrix3d i;
  i << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return i;
}

// Joint i of a URDF whose joints all have axis z and rpy = (roll, 0, 0).
inline void SetJoint(RigidBodyChain& c, int i, double x, double y, double z, double roll) {
  c.rotation[i] = RotX(roll);
  c.translation[i] = Eigen::Vector3d(x, y, z);
  c.axis[i] = Eigen::Vector3d::UnitZ();
  c.rotor_inertia[i] = 0.0;
}

inline void SetLink(RigidBodyChain& c, int i, double mass, double cx, double cy, double cz,
                    const Eigen::Matrix3d& inertia) {
  c.mass[i] = mass;
  c.com[i] = Eigen::Vector3d(cx, cy, cz);
  c.inertia_com[i] = inertia;
}

}  // namespace random_chain_internal

/// The PUMA 560 of robots/puma560.urdf (the Corke & Armstrong-Hélouvry consensus model,
/// standard DH): its joints' origins and its links' inertials, copied by hand; no rotor
/// inertia (the URDF has none).
inline RigidBodyChain Puma560Chain() {
  using random_chain_internal::SetJoint;
  using random_chain_internal::SetLink;
  using random_chain_internal::Tensor;
  constexpr double half_pi = 1.5707963267948966;  // as the URDFs spell it
  RigidBodyChain c;
  c.n = 6;
  SetJoint(c, 0, 0, 0, 0, 0);
  SetJoint(c, 1, 0, 0, 0, half_pi);
  SetJoint(c, 2, 0.4318, 0, 0.15005, 0);
  SetJoint(c, 3, 0.0203, 0.4318, 0, -half_pi);
  SetJoint(c, 4, 0, 0, 0, half_pi);
  SetJoint(c, 5, 0, 0, 0, -half_pi);
  SetLink(c, 0, 0.0, 0, 0, 0, Tensor(0, 0, 0, 0, 0, 0.35));
  SetLink(c, 1, 17.4, 0.068, 0.006, 0.2275, Tensor(0.13, 0, 0, 0.524, 0, 0.539));
  SetLink(c, 2, 4.8, 0, 0.070, 0.0141, Tensor(0.066, 0, 0, 0.0125, 0, 0.086));
  SetLink(c, 3, 0.82, 0, 0, 0.019, Tensor(1.8e-3, 0, 0, 1.8e-3, 0, 1.3e-3));
  SetLink(c, 4, 0.34, 0, 0, 0, Tensor(0.3e-3, 0, 0, 0.3e-3, 0, 0.4e-3));
  SetLink(c, 5, 0.09, 0, 0, 0.032, Tensor(0.15e-3, 0, 0, 0.15e-3, 0, 0.04e-3));
  return c;
}

/// The Franka Emika Panda of robots/panda.urdf up to panda_link8 (FCI kinematics, the
/// identified inertials of Gaz et al., RA-L 2019), copied by hand; no hand, no rotor inertia.
inline RigidBodyChain PandaChain() {
  using random_chain_internal::SetJoint;
  using random_chain_internal::SetLink;
  using random_chain_internal::Tensor;
  constexpr double half_pi = 1.5707963267948966;  // as the URDFs spell it
  RigidBodyChain c;
  c.n = 7;
  SetJoint(c, 0, 0, 0, 0.333, 0);
  SetJoint(c, 1, 0, 0, 0, -half_pi);
  SetJoint(c, 2, 0, -0.316, 0, half_pi);
  SetJoint(c, 3, 0.0825, 0, 0, half_pi);
  SetJoint(c, 4, -0.0825, 0.384, 0, -half_pi);
  SetJoint(c, 5, 0, 0, 0, half_pi);
  SetJoint(c, 6, 0.088, 0, 0, half_pi);
  SetLink(c, 0, 4.970684, 3.875e-03, 2.081e-03, 0,
          Tensor(7.0337e-01, -1.3900e-04, 6.7720e-03, 7.0661e-01, 1.9169e-02, 9.1170e-03));
  SetLink(c, 1, 0.646926, -3.141e-03, -2.872e-02, 3.495e-03,
          Tensor(7.9620e-03, -3.9250e-03, 1.0254e-02, 2.8110e-02, 7.0400e-04, 2.5995e-02));
  SetLink(c, 2, 3.228604, 2.7518e-02, 3.9252e-02, -6.6502e-02,
          Tensor(3.7242e-02, -4.7610e-03, -1.1396e-02, 3.6155e-02, -1.2805e-02, 1.0830e-02));
  SetLink(c, 3, 3.587895, -5.317e-02, 1.04419e-01, 2.7454e-02,
          Tensor(2.5853e-02, 7.7960e-03, -1.3320e-03, 1.9552e-02, 8.6410e-03, 2.8323e-02));
  SetLink(c, 4, 1.225946, -1.1953e-02, 4.1065e-02, -3.8437e-02,
          Tensor(3.5549e-02, -2.1170e-03, -4.0370e-03, 2.9474e-02, 2.2900e-04, 8.6270e-03));
  SetLink(c, 5, 1.666555, 6.0149e-02, -1.4117e-02, -1.0517e-02,
          Tensor(1.9640e-03, 1.0900e-04, -1.1580e-03, 4.3540e-03, 3.4100e-04, 5.4330e-03));
  SetLink(c, 6, 7.35522e-01, 1.0517e-02, -4.252e-03, 6.1597e-02,
          Tensor(1.2516e-02, -4.2800e-04, -1.1960e-03, 1.0027e-02, -7.4100e-04, 4.8150e-03));
  return c;
}

}  // namespace tsm::test
