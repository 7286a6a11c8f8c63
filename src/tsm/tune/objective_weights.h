#pragma once
// A tuning objective: weights on metrics of the one metric table
// (sim/metric_table.h), each metric maximised over scenarios and joints.
#include <string>
#include <utility>
#include <vector>

#include "tsm/sim/metric_table.h"

namespace tsm {

/// Σ w·(metric maximised over scenarios and joints), a settle time not held
/// counting as the horizon. Only simulated metrics (not kCandidate ones).
class ObjectiveWeights {
 public:
  ObjectiveWeights() = default;
  /// Weight 1 on `m` alone.
  static ObjectiveWeights Only(Metric m);
  /// Sets the weight of `m` (0 removes it). Throws std::invalid_argument for
  /// a metric that is not a simulated objective or a negative weight.
  void Set(Metric m, double weight);
  double Of(Metric m) const;
  /// The nonzero weights, in table order.
  const std::vector<std::pair<Metric, double>>& terms() const { return terms_; }
  /// "peak_torque", "0.5*rms_torque + settle_time", ...
  std::string Name() const;

 private:
  std::vector<std::pair<Metric, double>> terms_;
};

/// Σ w·(metric maximised over `joints`).
double WeightedObjective(const ObjectiveWeights& w, const std::vector<JointMetrics>& joints,
                         double horizon);

/// The values whose maximum is WeightedObjective() when one weight is
/// nonzero (that weight times each joint's metric); empty otherwise.
std::vector<double> ObjectiveParts(const ObjectiveWeights& w,
                                   const std::vector<JointMetrics>& joints, double horizon);

}  // namespace tsm
