#include "tsm/reference/quintic_reference.h"

#include <algorithm>

#include "tsm/common/error.h"

namespace tsm {

QuinticReference::QuinticReference(Vec q_start, Vec q_end, double t_start, double duration)
    : q_start_(std::move(q_start)),
      q_end_(std::move(q_end)),
      t_start_(t_start),
      duration_(duration) {
  if (q_start_.size() != q_end_.size()) {
    throw InvalidArgument("reference.q_end", "expected " + std::to_string(q_start_.size()) +
                                                 " values, got " + std::to_string(q_end_.size()));
  }
  RequireGreater("reference.duration", duration, 0.0);
  RequireAtLeast("reference.t_start", t_start, 0.0);
}

void QuinticReference::DoEvaluate(double t, ReferenceSample& out) const {
  const double u = std::clamp((t - t_start_) / duration_, 0.0, 1.0);
  const bool moving = u > 0.0 && u < 1.0;
  const double u2 = u * u, u3 = u2 * u;
  const double p = u3 * (10.0 - 15.0 * u + 6.0 * u2);
  const double dp = moving ? 30.0 * u2 * (1.0 - u) * (1.0 - u) / duration_ : 0.0;
  const double ddp =
      moving ? 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (duration_ * duration_) : 0.0;
  for (int i = 0; i < dof(); ++i) {
    const double delta = q_end_(i) - q_start_(i);
    out.q(i) = q_start_(i) + p * delta;
    out.qdot(i) = dp * delta;
    out.qddot(i) = ddp * delta;
  }
}

}  // namespace tsm
