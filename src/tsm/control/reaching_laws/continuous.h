#pragma once
// The paper's continuous finite-time reaching term, eqs. (17)/(24)/(45):
// r(s) = k1 s + k2 sig(s)^ρ, 0 < ρ < 1.
#include "tsm/control/law_descriptor.h"
#include "tsm/control/reaching_law.h"

namespace tsm {

struct ContinuousGains {
  Vec k1;   ///< linear gain [1/s²]
  Vec k2;   ///< fractional-power gain [rad^(1−ρ)/s²]
  Vec rho;  ///< fractional power, 0 < ρ < 1
};

class ContinuousReaching final : public ReachingLaw {
 public:
  /// Name, parameters with ranges and units, equations, factory.
  static const LawDescriptor& Descriptor();
  /// Throws InvalidArgument naming k1[i], k2[i] or rho[i] unless k1, k2 > 0
  /// and 0 < ρ < 1, or when the sizes differ.
  explicit ContinuousReaching(ContinuousGains gains);
  std::string name() const override { return Descriptor().name; }
  int dof() const override { return static_cast<int>(g_.k1.size()); }
  double r(int i, double s) const override;
  const ContinuousGains& gains() const { return g_; }

 private:
  ContinuousGains g_;
};

}  // namespace tsm
