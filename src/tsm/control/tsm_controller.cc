#include "tsm/control/tsm_controller.h"

#include <string>

#include "tsm/common/copy_entries.h"
#include "tsm/common/error.h"

namespace tsm {

TsmController::TsmController(std::shared_ptr<const Manipulator> nominal, SlidingSurface surface,
                             std::shared_ptr<const ReachingLaw> law)
    : nominal_(std::move(nominal)), surface_(std::move(surface)), law_(std::move(law)) {
  if (nominal_->dof() != surface_.dof() || law_->dof() != surface_.dof()) {
    throw InvalidArgument("controller", "the nominal model has " + std::to_string(nominal_->dof()) +
                                            " joints but the gains have " +
                                            std::to_string(surface_.dof()) + " and " +
                                            std::to_string(law_->dof()));
  }
}

ControlOutput TsmController::Compute(const Vec& q, const Vec& qdot, const ReferenceSample& ref,
                                     ManipulatorData& data) const {
  const int n = dof();
  ControlOutput out;
  out.s.resize(n);
  Vec v(n);  // commanded acceleration, eq. (24)
  // Two passes: the signed powers of the first (s and the velocity-error
  // term, on every joint) are independent of each other, so the CPU can
  // overlap them; only r(s) of the second pass waits for s.
  for (int i = 0; i < n; ++i) {
    const double e = q(i) - ref.q(i), edot = qdot(i) - ref.qdot(i);
    out.s(i) = surface_.s(i, e, edot);
    v(i) = surface_.EquivalentTerm(i, edot);
  }
  for (int i = 0; i < n; ++i) v(i) = ref.qddot(i) - law_->r(i, out.s(i)) - v(i);
  const Vec tau = nominal_->InverseDynamics(q, qdot, v, data);  // M0 v + C0 q̇ + G0, eq. (24)
  // entry by entry: the model has just stored them one by one
  out.tau.resize(n);
  CopyEntries(tau.data(), n, out.tau.data());
  return out;
}

}  // namespace tsm
