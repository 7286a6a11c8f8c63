#pragma once
// Constant set-point: q_d = q*, q̇_d = q̈_d = 0.
#include "tsm/reference/reference.h"

namespace tsm {

class SetpointReference final : public Reference {
 public:
  explicit SetpointReference(Vec q) : q_(std::move(q)) {}
  int dof() const override { return static_cast<int>(q_.size()); }
  ReferenceSample Evaluate(double /*t*/) const override {
    return {q_, Vec::Zero(q_.size()), Vec::Zero(q_.size())};
  }

 private:
  Vec q_;
};

}  // namespace tsm
