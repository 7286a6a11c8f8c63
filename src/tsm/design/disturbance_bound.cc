#include "tsm/design/disturbance_bound.h"

#include <Eigen/LU>
#include <string>

#include "tsm/common/error.h"

namespace tsm {

Vec AccelerationBoundFromTorque(const Manipulator& nominal, const Reference& reference,
                                double horizon, const Vec& D, const Vec& omega, int samples) {
  const int n = nominal.dof();
  if (samples < 1) throw InvalidArgument("samples", std::to_string(samples) + " must be >= 1");
  RequireAtLeast("horizon", horizon, 0.0);
  if (D.size() != n || omega.size() != n) {
    throw InvalidArgument(
        "D/omega", "expected " + std::to_string(n) + " values (one per joint) in each, got " +
                       std::to_string(D.size()) + " and " + std::to_string(omega.size()));
  }
  Vec bound = Vec::Zero(n);
  const Vec torque_bound = D + omega;
  const std::unique_ptr<ManipulatorData> data = nominal.CreateData();
  for (int k = 0; k <= samples; ++k) {
    const double t = horizon * k / samples;
    const Mat M0inv = nominal.M(reference.Evaluate(t).q, *data).inverse();
    bound = bound.cwiseMax(M0inv.cwiseAbs() * torque_bound);  // eq. (28), row i of M0⁻¹
  }
  return bound;
}

}  // namespace tsm
