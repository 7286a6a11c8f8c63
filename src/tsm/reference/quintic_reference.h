#pragma once
// Quintic point-to-point motion from q_start to q_end over [t_start,
// t_start + duration] with zero velocity and acceleration at both ends:
// q_d = q0 + (q1 − q0)(10 u³ − 15 u⁴ + 6 u⁵), u = (t − t_start)/duration.
// Constant before and after the motion.
#include "tsm/reference/reference.h"

namespace tsm {

class QuinticReference final : public Reference {
 public:
  /// Throws InvalidArgument if sizes differ or duration <= 0.
  QuinticReference(Vec q_start, Vec q_end, double t_start, double duration);
  int dof() const override { return static_cast<int>(q_start_.size()); }

 protected:
  void DoEvaluate(double t, ReferenceSample& out) const override;

 private:
  Vec q_start_, q_end_;
  double t_start_, duration_;
};

}  // namespace tsm
