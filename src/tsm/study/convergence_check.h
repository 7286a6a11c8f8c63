#pragma once
// Step-halving check: the same run at half the integration step, and for
// every metric whether it changed by more than its resolution.
#include <string>
#include <vector>

#include "tsm/study/spec_simulation.h"

namespace tsm {

struct MetricConvergence {
  std::string metric;
  int joint = 0;
  double value = 0.0, value_half_step = 0.0;  ///< NaN-free: unheld settle times are skipped
  double tolerance = 0.0;                     ///< allowed |change|
  bool converged = false;
};

struct ConvergenceCheck {
  double dt = 0.0, dt_half = 0.0;
  std::vector<MetricConvergence> metrics;
  bool all_converged() const;
};

/// Compares `coarse` (run at the spec's step) with a rerun at half the step.
/// Tolerances: settle and reach times 2 observation intervals of the coarse
/// run; every other metric 1 % relative (with an absolute floor of 1e-9).
ConvergenceCheck CheckConvergence(const ProblemSpec& spec, const SpecSimulation& coarse);

}  // namespace tsm
