#pragma once
// Records observations (optionally decimated) for export and plots.
#include <vector>

#include "tsm/sim/observer.h"

namespace tsm {

class TrajectoryRecorder final : public Observer {
 public:
  /// Keeps one observation per `interval` seconds (0 = every observation).
  explicit TrajectoryRecorder(double interval = 0.0) : interval_(interval) {}
  void Observe(const StepRecord& r) override;
  const std::vector<StepRecord>& records() const { return records_; }

 private:
  double interval_;
  double next_ = 0.0;
  std::vector<StepRecord> records_;
};

}  // namespace tsm
