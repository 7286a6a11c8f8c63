#pragma once
// Inverse-dynamics TSM controller, eq. (24), on the nominal model (M0, C0, G0):
//   v = q̈_d − r(s) − (1/(βγ)) sig(q̃̇)^(2−γ)
//   τ = M0(q) v + C0(q, q̇) q̇ + G0(q)
// Immutable: one controller can be shared by concurrent simulations, each
// passing its own workspace of the nominal model (CreateData()).
#include <memory>

#include "tsm/control/reaching_law.h"
#include "tsm/control/sliding_surface.h"
#include "tsm/model/manipulator.h"
#include "tsm/reference/reference.h"

namespace tsm {

/// What the controller computed at one instant.
struct ControlOutput {
  Vec tau;  ///< commanded torque [N·m]
  Vec s;    ///< sliding variable, eq. (13)
};

class TsmController {
 public:
  /// Throws InvalidArgument when the joint counts of the model, surface and law differ.
  TsmController(std::shared_ptr<const Manipulator> nominal, SlidingSurface surface,
                std::shared_ptr<const ReachingLaw> law);

  int dof() const { return surface_.dof(); }
  /// A workspace for Compute (the nominal model's data).
  std::unique_ptr<ManipulatorData> CreateData() const { return nominal_->CreateData(); }
  /// τ of eq. (24) from the measured state and the reference sample.
  ControlOutput Compute(const Vec& q, const Vec& qdot, const ReferenceSample& ref,
                        ManipulatorData& data) const;
  /// The same with a temporary workspace (one-off calls).
  ControlOutput Compute(const Vec& q, const Vec& qdot, const ReferenceSample& ref) const {
    return Compute(q, qdot, ref, *CreateData());
  }

  const Manipulator& nominal() const { return *nominal_; }
  const SlidingSurface& surface() const { return surface_; }
  const ReachingLaw& law() const { return *law_; }

 private:
  std::shared_ptr<const Manipulator> nominal_;
  SlidingSurface surface_;
  std::shared_ptr<const ReachingLaw> law_;
};

}  // namespace tsm
