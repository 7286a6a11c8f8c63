#include "tsm/model/planar_2r.h"

#include <cmath>
#include <string>

#include "tsm/common/error.h"
#include "tsm/model/small_spd_solve.h"

namespace tsm {

Planar2R::Planar2R(const Planar2RParameters& p) : p_(p) {
  RequireGreater("l1", p.l1, 0.0);
  RequireGreater("l2", p.l2, 0.0);
  RequireGreater("m1", p.m1, 0.0);
  RequireGreater("m2", p.m2, 0.0);
  RequireGreater("I1", p.I1, 0.0);
  RequireGreater("I2", p.I2, 0.0);
  RequireAtLeast("g", p.g, 0.0);
  RequireAtLeast("lc1", p.lc1, 0.0);
  RequireAtLeast("lc2", p.lc2, 0.0);
  if (p.lc1 > p.l1)
    throw InvalidArgument("lc1", FormatValue(p.lc1) + " exceeds l1 = " + FormatValue(p.l1));
  if (p.lc2 > p.l2)
    throw InvalidArgument("lc2", FormatValue(p.lc2) + " exceeds l2 = " + FormatValue(p.l2));
}

Mat Planar2R::DoM(const Vec& q, ManipulatorData& /*data*/) const {
  const double c2 = std::cos(q(1));
  const double m22 = p_.m2 * p_.lc2 * p_.lc2 + p_.I2;
  const double m12 = m22 + p_.m2 * p_.l1 * p_.lc2 * c2;
  const double m11 = p_.m1 * p_.lc1 * p_.lc1 + p_.I1 +
                     p_.m2 * (p_.l1 * p_.l1 + p_.lc2 * p_.lc2 + 2.0 * p_.l1 * p_.lc2 * c2) + p_.I2;
  Mat m(2, 2);
  m << m11, m12, m12, m22;
  return m;
}

std::optional<Mat> Planar2R::CoriolisMatrix(const Vec& q, const Vec& qdot) const {
  // Christoffel form: h = −m2 l1 lc2 sin q2.
  const double h = -p_.m2 * p_.l1 * p_.lc2 * std::sin(q(1));
  Mat c(2, 2);
  c << h * qdot(1), h * (qdot(0) + qdot(1)), -h * qdot(0), 0.0;
  return c;
}

Vec Planar2R::DoCoriolisTorque(const Vec& q, const Vec& qdot, ManipulatorData& /*data*/) const {
  return *CoriolisMatrix(q, qdot) * qdot;
}

void Planar2R::DoForwardDynamics(const double* q_in, const double* qdot_in, const Vec& tau,
                                 ManipulatorData& data, double* qddot) const {
  const Vec q = ConstVecMap(q_in, 2), qdot = ConstVecMap(qdot_in, 2);  // as the other hooks take
  VecMap(qddot, 2) =
      SolveSmallSpd(DoM(q, data), tau - DoCoriolisTorque(q, qdot, data) - DoG(q, data));
}

Vec Planar2R::DoG(const Vec& q, ManipulatorData& /*data*/) const {
  const double c12 = std::cos(q(0) + q(1));
  Vec g(2);
  g << (p_.m1 * p_.lc1 + p_.m2 * p_.l1) * p_.g * std::cos(q(0)) + p_.m2 * p_.lc2 * p_.g * c12,
      p_.m2 * p_.lc2 * p_.g * c12;
  return g;
}

std::optional<double> Planar2R::PotentialEnergy(const Vec& q) const {
  return (p_.m1 * p_.lc1 + p_.m2 * p_.l1) * p_.g * std::sin(q(0)) +
         p_.m2 * p_.lc2 * p_.g * std::sin(q(0) + q(1));
}

std::unique_ptr<Manipulator> Planar2R::WithScaledLinks(const Vec& factors) const {
  if (factors.size() != 2) {
    throw InvalidArgument(
        "factors", "expected 2 values (one per link), got " + std::to_string(factors.size()));
  }
  Planar2RParameters p = p_;
  p.m1 *= factors(0);
  p.I1 *= factors(0);
  p.m2 *= factors(1);
  p.I2 *= factors(1);
  return std::make_unique<Planar2R>(p);
}

}  // namespace tsm
