#pragma once
// Trajectory export: one row per recorded observation.
#include <string>
#include <vector>

#include "tsm/sim/observer.h"

namespace tsm {

/// CSV with header t, then per joint i (1-based): q_i, qdot_i, qd_i, qdotd_i,
/// e_i, edot_i, s_i, tau_cmd_i, tau_i, d_i. Units: s, rad, rad/s, N·m, and
/// the disturbance's own level.
std::string TrajectoryCsv(const std::vector<StepRecord>& records);

}  // namespace tsm
