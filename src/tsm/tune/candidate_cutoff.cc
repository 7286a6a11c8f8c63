#include "tsm/tune/candidate_cutoff.h"

#include <algorithm>

namespace tsm {
namespace {

// Checked once per millisecond of simulated time: the bounds are cheap but
// not free, and a millisecond more of a doomed run costs nothing.
constexpr double kCheckInterval = 1e-3;

}  // namespace

CandidateCutoff::CandidateCutoff(const MetricsAccumulator& metrics, const TuningProblem& problem,
                                 double horizon, const Cutoff& cutoff)
    : metrics_(metrics), problem_(problem), horizon_(horizon), cutoff_(cutoff) {
  for (const auto& [metric, weight] : problem.weights.terms()) {
    if (Info(metric).bounded_during_run) bounding_.Set(metric, weight);
  }
}

void CandidateCutoff::Observe(const StepRecord& r) {
  if (done_ || r.t < next_check_) return;
  next_check_ = r.t + kCheckInterval;
  const std::vector<JointMetrics> m = metrics_.AtLeast();
  if (WeightedObjective(bounding_, m, horizon_) > cutoff_.objective) done_ = true;
  if (!cutoff_.constraints) return;
  const TuningSpecs& specs = problem_.specs;
  for (int j = 0; j < static_cast<int>(m.size()); ++j) {
    if (specs.settle_deadline && (*m[j].settle_time_q > *specs.settle_deadline ||
                                  *m[j].settle_time_qdot > *specs.settle_deadline)) {
      done_ = true;
    }
    if (specs.peak_torque_limit && m[j].peak_torque > (*specs.peak_torque_limit)(j)) done_ = true;
  }
}

}  // namespace tsm
