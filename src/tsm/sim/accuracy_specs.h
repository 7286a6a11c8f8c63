#pragma once
// What a closed-loop run must show to meet a problem's specs, per joint.
#include <optional>

#include "tsm/common/types.h"
#include "tsm/sim/metrics.h"

namespace tsm {

struct AccuracySpecs {
  Vec q_error, qdot_error;                  ///< |q̃|, |q̃̇| accuracy [rad], [rad/s]
  std::optional<double> settle_deadline;    ///< both bands held from this time on [s]
  std::optional<Vec> peak_torque_limit;     ///< per joint [N·m]
  std::optional<double> chattering_budget;  ///< [N·m/s]

  /// Joint `joint` of a completed run meets the specs: both bands held from
  /// the deadline on (or, without a deadline, the final-window maxima within
  /// the bands), and the torque limit and chattering budget when given.
  bool JointMeets(const JointMetrics& m, int joint) const;
};

}  // namespace tsm
