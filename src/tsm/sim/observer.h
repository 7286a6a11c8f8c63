#pragma once
// What a simulation reports at each observation instant.
#include "tsm/common/types.h"
#include "tsm/reference/reference.h"

namespace tsm {

struct StepRecord {
  double t = 0.0;  ///< [s]
  Vec q, qdot;     ///< true plant state
  ReferenceSample ref;
  Vec e, edot;      ///< true tracking error q̃ = q − q_d, q̃̇
  Vec s;            ///< eq. (13) on the true error
  Vec tau_cmd;      ///< commanded torque [N·m]
  Vec tau;          ///< applied torque after saturation [N·m]
  Vec disturbance;  ///< disturbance value at t (level as configured)
  Vec qddot;        ///< plant acceleration at t under τ and the disturbance [rad/s²]
};

/// Receives every observation of a run, in time order. An observer belongs
/// to one run (it is the run's mutable workspace).
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void Observe(const StepRecord& record) = 0;
  /// True once the observer needs no more observations: the run then ends
  /// after this one with status kStopped (the tuner cuts off candidates
  /// that can no longer win).
  virtual bool Done() const { return false; }
};

}  // namespace tsm
