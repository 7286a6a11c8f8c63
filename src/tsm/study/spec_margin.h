#pragma once
// How far a run is from violating the spec, with a sign: per joint and per
// spec, (spec − achieved) / spec, the least of them (negative: a violation).
// The specs: |q̃| and |q̃̇| (held from the settle deadline on when the spec
// has one, else over the final window), the settle deadline itself (the
// later of the two settle times; past the horizon when never held), the
// peak-torque limit and the chattering budget where the spec has them.
#include <string>
#include <vector>

#include "tsm/sim/metrics.h"
#include "tsm/sim/observer.h"
#include "tsm/sim/simulator.h"
#include "tsm/spec/problem_spec.h"

namespace tsm {

/// What a run that did not complete (diverged, failed) counts.
inline constexpr double kFailedRunMargin = -1e6;

struct SpecMargin {
  std::string spec;  ///< "q_error", "qdot_error", "settle_deadline", "peak_torque", "chattering"
  double value = 0.0;
};

struct RunMargin {
  double value = 0.0;                              ///< the least over joints and specs
  int joint = 0;                                   ///< 0-based, of the least
  std::string spec;                                ///< of the least; "completed" for a failed run
  std::vector<std::vector<SpecMargin>> per_joint;  ///< [joint] every spec's margin
  /// The least margin of each joint.
  std::vector<double> JointMargins() const;
};

/// Max |q̃|, |q̃̇| per joint from time `from` on.
class ErrorMaxima final : public Observer {
 public:
  ErrorMaxima(int dof, double from);
  void Observe(const StepRecord& r) override;
  const Vec& q() const { return q_; }
  const Vec& qdot() const { return qdot_; }

 private:
  double from_;
  Vec q_, qdot_;
};

/// The margin of a run of `spec` with metrics `joints`; `after_deadline`
/// observed it from spec.settle_deadline on (unused without a deadline).
RunMargin MarginOf(const ProblemSpec& spec, SimulationStatus status,
                   const std::vector<JointMetrics>& joints, const ErrorMaxima& after_deadline,
                   double horizon);

}  // namespace tsm
