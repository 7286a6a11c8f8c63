#include "tsm/study/convergence_check.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace tsm {
namespace {

struct Field {
  const char* name;
  std::function<std::optional<double>(const JointMetrics&)> get;
  bool is_time;
};

const std::vector<Field>& Fields() {
  static const std::vector<Field> fields = {
      {"settle_time_q", [](const JointMetrics& m) { return m.settle_time_q; }, true},
      {"settle_time_qdot", [](const JointMetrics& m) { return m.settle_time_qdot; }, true},
      {"reach_time_s", [](const JointMetrics& m) { return m.reach_time_s; }, true},
      {"final_abs_q_error",
       [](const JointMetrics& m) { return std::optional(m.final_abs_q_error); }, false},
      {"final_abs_qdot_error",
       [](const JointMetrics& m) { return std::optional(m.final_abs_qdot_error); }, false},
      {"final_abs_s", [](const JointMetrics& m) { return std::optional(m.final_abs_s); }, false},
      {"peak_torque", [](const JointMetrics& m) { return std::optional(m.peak_torque); }, false},
      {"rms_torque", [](const JointMetrics& m) { return std::optional(m.rms_torque); }, false},
      {"chattering_index", [](const JointMetrics& m) { return std::optional(m.chattering_index); },
       false},
      {"tau_hf_rms", [](const JointMetrics& m) { return std::optional(m.tau_hf_rms); }, false},
  };
  return fields;
}

}  // namespace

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
    for (const Field& f : Fields()) {
      const auto a = f.get(coarse.joints[j]), b = f.get(fine.joints[j]);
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
        m.tolerance = f.is_time ? 2.0 * coarse.time_resolution
                                : std::max(1e-9, 0.01 * std::max(std::fabs(*a), std::fabs(*b)));
        m.converged = std::fabs(*a - *b) <= m.tolerance + 1e-12;
      }
      check.metrics.push_back(m);
    }
  }
  return check;
}

}  // namespace tsm
