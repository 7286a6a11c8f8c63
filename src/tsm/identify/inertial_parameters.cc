#include "tsm/identify/inertial_parameters.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>

#include "tsm/common/error.h"

namespace tsm {
namespace {

Eigen::Matrix3d InertiaAboutOrigin(const BodyParameters& pi) {
  Eigen::Matrix3d i;
  i << pi(4), pi(5), pi(6), pi(5), pi(7), pi(8), pi(6), pi(8), pi(9);
  return i;
}

// J(π) of Wensing et al. (2018), eq. (8).
Eigen::Matrix4d PseudoInertia(const BodyParameters& pi) {
  const Eigen::Matrix3d inertia = InertiaAboutOrigin(pi);
  Eigen::Matrix4d j = Eigen::Matrix4d::Zero();
  j.topLeftCorner<3, 3>() = 0.5 * inertia.trace() * Eigen::Matrix3d::Identity() - inertia;
  j.topRightCorner<3, 1>() = pi.segment<3>(1);
  j.bottomLeftCorner<1, 3>() = pi.segment<3>(1).transpose();
  j(3, 3) = pi(0);
  return j;
}

// The parallel-axis term m (cᵀc 1 − c cᵀ).
Eigen::Matrix3d Shift(double m, const Eigen::Vector3d& c) {
  return m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

}  // namespace

const std::string& BodyParameterName(int k) {
  static const std::array<std::string, kBodyParameters> names = {"m",   "mcx", "mcy", "mcz", "Ixx",
                                                                 "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};
  return names.at(k);
}

const std::string& BodyParameterUnit(int k) {
  static const std::string kg = "kg", kg_m = "kg·m", kg_m2 = "kg·m²";
  return k == 0 ? kg : k < 4 ? kg_m : kg_m2;
}

BodyParameters BodyParametersOf(const RigidBodyChain& chain, int i) {
  const double m = chain.mass[i];
  const Eigen::Vector3d& c = chain.com[i];
  const Eigen::Matrix3d inertia = chain.inertia_com[i] + Shift(m, c);
  BodyParameters pi;
  pi << m, m * c.x(), m * c.y(), m * c.z(), inertia(0, 0), inertia(0, 1), inertia(0, 2),
      inertia(1, 1), inertia(1, 2), inertia(2, 2);
  return pi;
}

bool SettableBodyParameters(const BodyParameters& pi) {
  return pi(0) > 0.0 || (pi(0) == 0.0 && pi.segment<3>(1).isZero());
}

void SetBodyParameters(RigidBodyChain& chain, int i, const BodyParameters& pi) {
  const double m = pi(0);
  if (m == 0.0 && SettableBodyParameters(pi)) {  // no mass: the same inertia about every point
    chain.mass[i] = 0.0;
    chain.inertia_com[i] = InertiaAboutOrigin(pi);
    return;
  }
  if (!(m > 0.0)) {
    throw InvalidArgument("mass", "body " + std::to_string(i + 1) + " has mass " + FormatValue(m) +
                                      "; a rigid body's is > 0");
  }
  const Eigen::Vector3d c = pi.segment<3>(1) / m;
  chain.mass[i] = m;
  chain.com[i] = c;
  chain.inertia_com[i] = InertiaAboutOrigin(pi) - Shift(m, c);
}

double PseudoInertiaMinEigenvalue(const BodyParameters& pi) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(PseudoInertia(pi), Eigen::EigenvaluesOnly)
      .eigenvalues()(0);
}

BodyParameters NearestConsistent(const BodyParameters& pi) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(PseudoInertia(pi));
  const double floor = 1e-6 * std::max(eig.eigenvalues().maxCoeff(), 1e-6);
  if (eig.eigenvalues().minCoeff() >= floor) return pi;
  const Eigen::Matrix4d j = eig.eigenvectors() * eig.eigenvalues().cwiseMax(floor).asDiagonal() *
                            eig.eigenvectors().transpose();
  // J read back as (m, h, Ī): Ī = tr(Σ) 1 − Σ, Σ its upper-left block.
  const Eigen::Matrix3d sigma = j.topLeftCorner<3, 3>();
  const Eigen::Matrix3d ibar = sigma.trace() * Eigen::Matrix3d::Identity() - sigma;
  BodyParameters out;
  out << j(3, 3), j(0, 3), j(1, 3), j(2, 3), ibar(0, 0), ibar(0, 1), ibar(0, 2), ibar(1, 1),
      ibar(1, 2), ibar(2, 2);
  return out;
}

BodyParameters LogCholeskyOf(const BodyParameters& pi) {
  // J = U Uᵀ with U upper triangular: the Cholesky factor of J's reversal
  // P J P (P the exchange matrix) is lower triangular L, and U = P L P.
  const Eigen::Matrix4d j = PseudoInertia(pi);
  const Eigen::Matrix4d p = Eigen::Matrix4d::Identity().rowwise().reverse();
  const Eigen::LLT<Eigen::Matrix4d> llt(p * j * p);
  if (llt.info() != Eigen::Success) {
    throw InvalidArgument("inertial parameters",
                          "not a rigid body's (pseudo-inertia not positive definite)");
  }
  const Eigen::Matrix4d u = p * Eigen::Matrix4d(llt.matrixL()) * p;
  const double a = u(3, 3);
  BodyParameters theta;
  theta << std::log(a), std::log(u(0, 0) / a), std::log(u(1, 1) / a), std::log(u(2, 2) / a),
      u(0, 1) / a, u(1, 2) / a, u(0, 2) / a, u(0, 3) / a, u(1, 3) / a, u(2, 3) / a;
  return theta;
}

}  // namespace tsm
