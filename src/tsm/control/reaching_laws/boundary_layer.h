#pragma once
// Boundary-layer TSM reaching term, eq. (44): r(s) = k sat(s/ε).
#include "tsm/control/law_descriptor.h"
#include "tsm/control/reaching_law.h"

namespace tsm {

class BoundaryLayerReaching final : public ReachingLaw {
 public:
  /// Name, parameters with ranges and units, equations, factory.
  static const LawDescriptor& Descriptor();
  /// Throws InvalidArgument naming k[i] or epsilon[i] unless both are > 0.
  BoundaryLayerReaching(Vec k, Vec epsilon);
  std::string name() const override { return Descriptor().name; }
  int dof() const override { return static_cast<int>(k_.size()); }
  double r(int i, double s) const override;
  const Vec& k() const { return k_; }
  const Vec& epsilon() const { return epsilon_; }

 private:
  Vec k_, epsilon_;
};

}  // namespace tsm
