#include "tsm/sim/trajectory.h"

namespace tsm {

void TrajectoryRecorder::Observe(const StepRecord& r) {
  if (interval_ > 0.0 && r.t < next_ - 1e-9 * interval_) return;
  records_.push_back(r);
  next_ = r.t + interval_;
}

}  // namespace tsm
