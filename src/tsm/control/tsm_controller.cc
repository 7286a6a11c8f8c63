#include "tsm/control/tsm_controller.h"

#include <string>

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

ControlOutput TsmController::Compute(const Vec& q, const Vec& qdot,
                                     const ReferenceSample& ref) const {
  const Vec e = q - ref.q;
  const Vec edot = qdot - ref.qdot;
  ControlOutput out;
  out.s = surface_.s(e, edot);
  const Vec v = ref.qddot - law_->Evaluate(out.s) - surface_.EquivalentTerm(edot);  // eq. (24)
  out.tau = nominal_->M(q) * v + nominal_->CoriolisTorque(q, qdot) + nominal_->G(q);
  return out;
}

}  // namespace tsm
