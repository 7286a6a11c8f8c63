#pragma once
// Constant set-point: q_d = q*, q̇_d = q̈_d = 0.
#include "tsm/reference/reference.h"

namespace tsm {

class SetpointReference final : public Reference {
 public:
  explicit SetpointReference(Vec q) : q_(std::move(q)) {}
  int dof() const override { return static_cast<int>(q_.size()); }

 protected:
  void DoEvaluate(double /*t*/, ReferenceSample& out) const override {
    out.q = q_;
    out.qdot.setZero();
    out.qddot.setZero();
  }

 private:
  Vec q_;
};

}  // namespace tsm
