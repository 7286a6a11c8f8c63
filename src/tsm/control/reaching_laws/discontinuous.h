#pragma once
// Discontinuous TSM reaching term, eqs. (16)/(43): r(s) = k sign(s).
#include "tsm/control/reaching_law.h"

namespace tsm {

class DiscontinuousReaching final : public ReachingLaw {
 public:
  /// Throws InvalidArgument naming k[i] unless every k > 0.
  explicit DiscontinuousReaching(Vec k);
  std::string name() const override { return "discontinuous_tsm"; }
  int dof() const override { return static_cast<int>(k_.size()); }
  double r(int i, double s) const override;
  const Vec& k() const { return k_; }

 private:
  Vec k_;
};

}  // namespace tsm
