#include "tsm/model/manipulator.h"

#include "tsm/common/spd_solve.h"

namespace tsm {

Vec Manipulator::ForwardDynamics(const Vec& q, const Vec& qdot, const Vec& tau) const {
  const Vec rhs = tau - CoriolisTorque(q, qdot) - G(q);
  return SolveSpd(M(q), rhs);  // M is SPD; bit-identical to M(q).llt().solve(rhs)
}

double Manipulator::KineticEnergy(const Vec& q, const Vec& qdot) const {
  return 0.5 * qdot.dot(M(q) * qdot);
}

}  // namespace tsm
