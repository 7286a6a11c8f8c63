#pragma once
// The time grids of a simulation run (internal to the simulator): the fixed
// RK4 step, the sample schedule of a sampled run, the step a plant engine is
// prepared for, and the instants at which each asks the reference.
#include <algorithm>
#include <cstdint>

#include "tsm/sim/simulation_options.h"
#include "tsm/sim/simulator.h"

namespace tsm::sim_internal {

// The fixed RK4 step: `steps` steps of h that end exactly at the horizon.
struct FixedStep {
  std::int64_t steps;
  double h;
};
FixedStep FixedStepOf(const SimulationOptions& o);

// The time grid of a sampled run: sample k holds its torque over
// [t0, t1] = [k T, min(horizon, (k + 1) T)], integrated in `substeps` RK4
// steps of h; the run observes at each sample instant, after each substep
// but the last, and at the horizon.
struct SampledSchedule {
  double period;
  std::int64_t samples;
  int substeps;
  double horizon;

  struct Interval {
    double t0, t1, h;
  };
  Interval Sample(std::int64_t k) const {
    const double t0 = k * period;
    const double t1 = std::min(horizon, (k + 1) * period);
    return {t0, t1, (t1 - t0) / substeps};
  }
  // The end of substep j of interval i.
  double SubstepEnd(const Interval& i, int j) const {
    return j + 1 == substeps ? i.t1 : i.t0 + (j + 1) * i.h;
  }
};
SampledSchedule SampledScheduleOf(const SimulationOptions& o);

// The usual step of a fixed-step run (a plant engine is prepared for it).
double UsualStep(const SimulationOptions& o);

// Sampled: the law and the observations ask q_d at the observation instants
// of the schedule.
TimeGrid SampledInstants(const SimulationOptions& options);

// Continuous fixed-step RK4: each step's start, midpoint and end.
TimeGrid Rk4Instants(const SimulationOptions& options);

}  // namespace tsm::sim_internal
