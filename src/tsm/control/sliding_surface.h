#pragma once
// Non-singular terminal sliding surface, eq. (13):
//   s = q̃ + β sig(q̃̇)^γ,   β > 0, 1 < γ < 2 (per joint).
#include "tsm/common/types.h"

namespace tsm {

class SlidingSurface {
 public:
  /// Throws InvalidArgument naming beta[i] or gamma[i] when β <= 0 or γ ∉ (1, 2),
  /// or when the sizes differ.
  SlidingSurface(Vec beta, Vec gamma);

  int dof() const { return static_cast<int>(beta_.size()); }
  /// s, eq. (13).
  Vec s(const Vec& e, const Vec& edot) const;
  /// The velocity-error feedback of eq. (24), (1/(βγ)) sig(q̃̇)^(2−γ), with the
  /// signed power of NOTES.md misprint 1.
  Vec EquivalentTerm(const Vec& edot) const;

  const Vec& beta() const { return beta_; }
  const Vec& gamma() const { return gamma_; }

 private:
  Vec beta_, gamma_;
};

}  // namespace tsm
