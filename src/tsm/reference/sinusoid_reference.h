#pragma once
// Per-joint sum of sinusoids: q_d,i(t) = offset_i + Σ_k a_ik sin(ω_ik t + φ_ik).
#include <vector>

#include "tsm/reference/reference.h"

namespace tsm {

/// One term a sin(ω t + φ) on every joint (per-joint a, ω, φ).
struct SinusoidTerm {
  Vec amplitude;  ///< [rad]
  Vec omega;      ///< [rad/s]
  Vec phase;      ///< [rad]
};

class SinusoidReference final : public Reference {
 public:
  /// Throws InvalidArgument if the sizes disagree or ω < 0.
  SinusoidReference(Vec offset, std::vector<SinusoidTerm> terms);
  int dof() const override { return static_cast<int>(offset_.size()); }

 protected:
  void DoEvaluate(double t, ReferenceSample& out) const override;

 private:
  Vec offset_;
  std::vector<SinusoidTerm> terms_;
};

}  // namespace tsm
