#pragma once
// Double-power reaching term: r(s) = k1 sig(s)^α + k2 sig(s)^ρ, α > 1,
// 0 < ρ < 1. The ρ term is Gao & Hung's power-rate reaching law (IEEE Trans.
// Ind. Electron. 40(1), 1993) and gives finite-time reaching near s = 0; the
// α term grows faster than the linear k1 s of eq. (45) far from s = 0. At
// α = 1 it would be eq. (45); the paper's bounds (33)–(42) are derived for
// (45) only and are not claimed here.
#include "tsm/control/law_descriptor.h"
#include "tsm/control/reaching_law.h"

namespace tsm {

struct DoublePowerGains {
  Vec k1;     ///< gain of the fast power [rad^(1−α)/s²]
  Vec alpha;  ///< fast power, α > 1
  Vec k2;     ///< gain of the fractional power [rad^(1−ρ)/s²]
  Vec rho;    ///< fractional power, 0 < ρ < 1
};

class DoublePowerReaching final : public ReachingLaw {
 public:
  /// Name, parameters with ranges and units, equations, factory.
  static const LawDescriptor& Descriptor();
  /// Throws InvalidArgument naming k1[i], alpha[i], k2[i] or rho[i] when a
  /// value is outside its declared range, or when the sizes differ.
  explicit DoublePowerReaching(DoublePowerGains gains);
  std::string name() const override { return Descriptor().name; }
  int dof() const override { return static_cast<int>(g_.k1.size()); }
  double r(int i, double s) const override;
  const DoublePowerGains& gains() const { return g_; }
  /// For the idealised reaching law ṡ = −r(s) of joint i: a bound on the
  /// time to reach s = 0 from any s(0), 1/(k1 (α − 1)) + 1/(k2 (1 − ρ))
  /// (|s| ≥ 1 is left within the first term by the α power alone, |s| < 1 is
  /// crossed within the second by the ρ power alone). Like eq. (10) for
  /// (17), not a strict bound on the closed loop, which scales r(s) by
  /// βγ|q̃̇|^(γ−1).
  double ReachingTimeBound(int i) const;

 private:
  DoublePowerGains g_;
};

}  // namespace tsm
