#pragma once
// Non-singular terminal sliding surface, eq. (13):
//   s = q̃ + β sig(q̃̇)^γ,   β > 0, 1 < γ < 2 (per joint).
#include <vector>

#include "tsm/common/signed_power.h"
#include "tsm/common/types.h"
#include "tsm/control/law_descriptor.h"

namespace tsm {

class SlidingSurface {
 public:
  /// Throws InvalidArgument naming beta[i] or gamma[i] when β <= 0 or γ ∉ (1, 2),
  /// or when the sizes differ.
  SlidingSurface(Vec beta, Vec gamma);
  /// β and γ declared like a reaching law's parameters (ranges, units,
  /// scale), for the tuner; β first.
  static const std::vector<LawParameter>& Parameters();

  int dof() const { return static_cast<int>(beta_.size()); }
  /// s, eq. (13).
  Vec s(const Vec& e, const Vec& edot) const;
  /// s_i of joint i from its errors e_i, ė_i.
  double s(int i, double e, double edot) const {
    return e + beta_(i) * sig(edot, gamma_(i));  // eq. (13)
  }
  /// The velocity-error feedback of eq. (24), (1/(βγ)) sig(q̃̇)^(2−γ), with the
  /// signed power of docs/paper.md misprint 1.
  Vec EquivalentTerm(const Vec& edot) const;
  /// Its entry for joint i.
  double EquivalentTerm(int i, double edot) const {
    return sig(edot, 2.0 - gamma_(i)) / (beta_(i) * gamma_(i));  // eq. (24), misprint 1
  }

  const Vec& beta() const { return beta_; }
  const Vec& gamma() const { return gamma_; }

 private:
  Vec beta_, gamma_;
};

}  // namespace tsm
