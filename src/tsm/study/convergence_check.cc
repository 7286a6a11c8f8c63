#include "tsm/study/convergence_check.h"

#include <algorithm>
#include <cmath>

#include "tsm/sim/metric_table.h"

namespace tsm {

bool ConvergenceCheck::all_converged() const {
  return std::all_of(metrics.begin(), metrics.end(), [](const auto& m) { return m.converged; });
}

ConvergenceCheck CheckConvergence(const ProblemSpec& spec, const SpecSimulation& coarse) {
  SimulationOptions half = spec.simulation;
  half.dt = spec.simulation.dt / 2.0;
  half.min_step = std::min(half.min_step, half.dt / 2.0);
  const SpecSimulation fine = SimulateSpec(spec, coarse.law, false, &half);
  ConvergenceCheck check{spec.simulation.dt, half.dt, {}};
  for (size_t j = 0; j < coarse.joints.size(); ++j) {
    for (Metric metric : MetricsShown(kInConvergence)) {
      const MetricInfo& f = Info(metric);
      const auto a = ValueOf(metric, coarse.joints[j]), b = ValueOf(metric, fine.joints[j]);
      MetricConvergence m;
      m.metric = f.name;
      m.joint = static_cast<int>(j);
      if (!a || !b) {
        m.converged = !a && !b;  // both unheld is consistent; one held is not
        m.value = a.value_or(0.0);
        m.value_half_step = b.value_or(0.0);
      } else {
        m.value = *a;
        m.value_half_step = *b;
        m.tolerance = IsTime(f) ? 2.0 * coarse.time_resolution
                                : std::max(1e-9, 0.01 * std::max(std::fabs(*a), std::fabs(*b)));
        m.converged = std::fabs(*a - *b) <= m.tolerance + 1e-12;
      }
      check.metrics.push_back(m);
    }
  }
  return check;
}

}  // namespace tsm
