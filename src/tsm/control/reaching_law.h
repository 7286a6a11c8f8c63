#pragma once
// Reaching term r(s) of the inverse-dynamics TSM law (docs/paper.md table):
// the controller commands q̈ = q̈_d − r(s) − (1/(βγ)) sig(q̃̇)^(2−γ).
#include <memory>
#include <string>

#include "tsm/common/types.h"

namespace tsm {

class ReachingLaw {
 public:
  virtual ~ReachingLaw() = default;
  /// Law name as used in specs: a registered name (control/law_registry.h).
  virtual std::string name() const = 0;
  virtual int dof() const = 0;
  /// r_i(s_i) for joint i [rad/s²].
  virtual double r(int i, double s) const = 0;
  /// Whether r is continuous in s, at s = 0 too (false for sign(s)): the
  /// simulator then records each step's mean torque (sim/simulator.h).
  virtual bool continuous() const { return true; }
  /// r(s) for every joint.
  Vec Evaluate(const Vec& s) const {
    Vec out(s.size());
    for (int i = 0; i < s.size(); ++i) out(i) = r(i, s(i));
    return out;
  }
};

}  // namespace tsm
