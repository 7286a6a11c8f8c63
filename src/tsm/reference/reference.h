#pragma once
// Desired joint trajectory q_d(t) with analytic derivatives.
#include "tsm/common/types.h"

namespace tsm {

/// q_d, q̇_d, q̈_d at one instant [rad, rad/s, rad/s²].
struct ReferenceSample {
  Vec q;
  Vec qdot;
  Vec qddot;
};

class Reference {
 public:
  virtual ~Reference() = default;
  virtual int dof() const = 0;
  /// Evaluates q_d(t) and its first two derivatives, t in seconds.
  virtual ReferenceSample Evaluate(double t) const = 0;
};

}  // namespace tsm
