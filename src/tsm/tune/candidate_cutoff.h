#pragma once
// Early termination of a candidate's run: an observer that ends
// the run as soon as the candidate can no longer be accepted or win. Every
// value it acts on is a lower bound on the completed run's (peak |τ|,
// ∫τ² dt over the horizon, settle times), so a cut-off candidate is one the
// full run would also have rejected or ranked behind the cutoff.
#include <limits>

#include "tsm/sim/metrics.h"
#include "tsm/sim/observer.h"
#include "tsm/tune/tuning_problem.h"

namespace tsm {

/// When the tuner may stop a candidate's runs early.
struct Cutoff {
  /// Stop once a settle time must exceed the deadline or the peak torque
  /// exceeds its limit.
  bool constraints = true;
  /// Stop once the objective must exceed this value (the best feasible so far).
  double objective = std::numeric_limits<double>::infinity();
};

class CandidateCutoff final : public Observer {
 public:
  /// `metrics` is the run's accumulator, observed before this observer.
  CandidateCutoff(const MetricsAccumulator& metrics, const TuningProblem& problem, double horizon,
                  const Cutoff& cutoff);
  void Observe(const StepRecord& r) override;
  bool Done() const override { return done_; }

 private:
  const MetricsAccumulator& metrics_;
  const TuningProblem& problem_;
  double horizon_;
  Cutoff cutoff_;
  /// The objective's metrics that are monotone in time (not the chattering
  /// index): their values so far bound the objective from below.
  ObjectiveWeights bounding_;
  double next_check_ = 0.0;
  bool done_ = false;
};

}  // namespace tsm
