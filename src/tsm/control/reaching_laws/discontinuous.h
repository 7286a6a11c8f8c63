#pragma once
// Discontinuous TSM reaching term, eqs. (16)/(43): r(s) = k sign(s).
#include "tsm/control/law_descriptor.h"
#include "tsm/control/reaching_law.h"

namespace tsm {

class DiscontinuousReaching final : public ReachingLaw {
 public:
  /// Name, parameters with ranges and units, equations, factory.
  static const LawDescriptor& Descriptor();
  /// Throws InvalidArgument naming k[i] unless every k > 0.
  explicit DiscontinuousReaching(Vec k);
  std::string name() const override { return Descriptor().name; }
  bool continuous() const override { return false; }
  int dof() const override { return static_cast<int>(k_.size()); }
  double r(int i, double s) const override;
  const Vec& k() const { return k_; }

 private:
  Vec k_;
};

}  // namespace tsm
