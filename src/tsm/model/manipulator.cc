#include "tsm/model/manipulator.h"

#include "tsm/common/spd_solve.h"

namespace tsm {

Vec Manipulator::ForwardDynamics(const Vec& q, const Vec& qdot, const Vec& tau) const {
  // M is SPD; bit-identical to M(q).llt().solve(τ − C q̇ − G).
  return SolveSpd(M(q), tau - CoriolisTorque(q, qdot) - G(q));
}

Vec Manipulator::ForwardDynamics(const Vec& q, const Vec& qdot, const Vec& tau,
                                 SpdSolver& solver) const {
  return solver.Solve(M(q), tau - CoriolisTorque(q, qdot) - G(q));
}

double Manipulator::KineticEnergy(const Vec& q, const Vec& qdot) const {
  return 0.5 * qdot.dot(M(q) * qdot);
}

}  // namespace tsm
