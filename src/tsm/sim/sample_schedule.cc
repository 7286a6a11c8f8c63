#include "tsm/sim/sample_schedule.h"

#include <algorithm>
#include <cmath>

namespace tsm::sim_internal {
namespace {

// RK4 evaluates the right-hand side at t + c h, c = 0, 1/2, 1/2, 1 (odeint's
// generic_rk_algorithm: t + stage.c * dt).
constexpr double kMidStage = 0.5, kEndStage = 1.0;

}  // namespace

FixedStep FixedStepOf(const SimulationOptions& o) {
  const std::int64_t steps = std::max<std::int64_t>(1, std::ceil(o.horizon / o.dt - 1e-9));
  return {steps, o.horizon / steps};
}

SampledSchedule SampledScheduleOf(const SimulationOptions& o) {
  const double period = 1.0 / o.sample_rate_hz;
  return {period, std::max<std::int64_t>(1, std::ceil(o.horizon * o.sample_rate_hz - 1e-9)),
          std::max(1, static_cast<int>(std::ceil(period / o.dt - 1e-9))), o.horizon};
}

double UsualStep(const SimulationOptions& o) {
  if (o.implementation == Implementation::kSampled) return SampledScheduleOf(o).Sample(0).h;
  return FixedStepOf(o).h;
}

TimeGrid SampledInstants(const SimulationOptions& options) {
  const SampledSchedule schedule = SampledScheduleOf(options);
  TimeGrid grid;
  grid.spacing = schedule.period / schedule.substeps;
  for (std::int64_t k = 0; k < schedule.samples; ++k) {  // as RunSampled computes them
    const SampledSchedule::Interval interval = schedule.Sample(k);
    grid.instants.push_back(interval.t0);
    for (int j = 0; j + 1 < schedule.substeps; ++j) {
      grid.instants.push_back(schedule.SubstepEnd(interval, j));
    }
  }
  grid.instants.push_back(options.horizon);
  return grid;
}

TimeGrid Rk4Instants(const SimulationOptions& options) {
  const auto [steps, h] = FixedStepOf(options);
  TimeGrid grid;
  grid.spacing = h / 2.0;
  grid.instants.push_back(0.0);
  for (std::int64_t k = 0; k < steps; ++k) {  // as RunFixed and odeint compute them
    const double t = k * h;
    grid.instants.push_back(t + kMidStage * h);
    grid.instants.push_back(t + kEndStage * h);
    grid.instants.push_back((k + 1) * h);
  }
  return grid;
}

}  // namespace tsm::sim_internal
