#pragma once
// Actuator saturation: the applied torque is the commanded one clipped to
// ±limit per joint. A limit of +inf means no saturation on that joint.
#include <algorithm>
#include <cmath>

#include "tsm/common/types.h"

namespace tsm {

class TorqueLimit {
 public:
  /// No limit on any of n joints.
  static TorqueLimit None(int n);
  /// Throws InvalidArgument unless every limit is > 0 (inf allowed).
  explicit TorqueLimit(const Vec& limit);

  /// τ clipped to [−limit, limit] element-wise.
  Vec Apply(const Vec& tau) const {
    Vec out = tau;
    ApplyTo(out);
    return out;
  }
  /// τ clipped in place.
  void ApplyTo(Vec& tau) const {
    if (!active_) return;
    for (int i = 0; i < tau.size(); ++i) tau(i) = std::clamp(tau(i), -limit_(i), limit_(i));
  }
  /// True when joint i would be clipped.
  bool Saturates(int i, double tau_i) const { return std::fabs(tau_i) > limit_(i); }
  bool active() const { return active_; }
  const Vec& limit() const { return limit_; }

 private:
  Vec limit_;
  bool active_ = false;
};

}  // namespace tsm
