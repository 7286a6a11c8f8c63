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
  ReferenceSample Evaluate(double t) const {
    ReferenceSample out;
    EvaluateInto(t, out);
    return out;
  }
  /// The same written into out (its vectors resized to dof()): the
  /// simulator's per-stage form, which fills its cache entry in place.
  void EvaluateInto(double t, ReferenceSample& out) const {
    const int n = dof();
    out.q.resize(n);
    out.qdot.resize(n);
    out.qddot.resize(n);
    DoEvaluate(t, out);
  }

 protected:
  /// Writes q_d(t), q̇_d(t), q̈_d(t) into out, whose vectors have dof() entries.
  virtual void DoEvaluate(double t, ReferenceSample& out) const = 0;
};

}  // namespace tsm
