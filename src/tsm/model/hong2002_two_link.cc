#include "tsm/model/hong2002_two_link.h"

#include <string>

#include "tsm/common/error.h"

namespace tsm {

Hong2002TwoLink::Hong2002TwoLink(const Hong2002Parameters& p) : p_(p) {
  RequireGreater("m1", p.m1, 0.0);
  RequireGreater("m2", p.m2, 0.0);
  RequireAtLeast("g", p.g, 0.0);
  m_ = Mat::Zero(2, 2);
  m_(0, 0) = p_.m1 + p_.m2;
  m_(1, 1) = p_.m2;
}

Mat Hong2002TwoLink::DoM(const Vec& /*q*/, ManipulatorData& /*data*/) const { return m_; }

std::optional<Mat> Hong2002TwoLink::CoriolisMatrix(const Vec& /*q*/, const Vec& /*qdot*/) const {
  return Mat::Zero(2, 2);
}

Vec Hong2002TwoLink::DoG(const Vec& q, ManipulatorData& /*data*/) const {
  Vec g(2);
  g << 0.0, p_.g * p_.m2 * q(1);
  return g;
}

void Hong2002TwoLink::DoForwardDynamics(const double* q, const double* /*qdot*/, const Vec& tau,
                                        ManipulatorData& /*data*/, double* qddot) const {
  // M is diagonal and constant (eq. 10): q̈ = (τ − G) / diag(M), C = 0.
  qddot[0] = tau(0) / m_(0, 0);
  qddot[1] = (tau(1) - p_.g * p_.m2 * q[1]) / m_(1, 1);
}

Vec Hong2002TwoLink::DoInverseDynamics(const Vec& q, const Vec& /*qdot*/, const Vec& qddot,
                                       ManipulatorData& /*data*/) const {
  Vec tau(2);
  tau(0) = m_(0, 0) * qddot(0);
  tau(1) = m_(1, 1) * qddot(1) + p_.g * p_.m2 * q(1);
  return tau;
}

std::optional<double> Hong2002TwoLink::PotentialEnergy(const Vec& q) const {
  return 0.5 * p_.g * p_.m2 * q(1) * q(1);
}

Vec Hong2002TwoLink::DoCoriolisTorque(const Vec& /*q*/, const Vec& /*qdot*/,
                                      ManipulatorData& /*data*/) const {
  return Vec::Zero(2);
}

std::unique_ptr<Manipulator> Hong2002TwoLink::WithScaledLinks(const Vec& factors) const {
  if (factors.size() != 2) {
    throw InvalidArgument(
        "factors", "expected 2 values (one per link), got " + std::to_string(factors.size()));
  }
  Hong2002Parameters p = p_;
  p.m1 *= factors(0);
  p.m2 *= factors(1);
  return std::make_unique<Hong2002TwoLink>(p);
}

}  // namespace tsm
