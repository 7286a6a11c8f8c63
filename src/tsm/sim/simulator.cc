#include "tsm/sim/simulator.h"

#include <string>

#include "tsm/common/error.h"
#include "tsm/sim/sample_schedule.h"
#include "tsm/sim/simulation_run.h"

namespace tsm {

TimeGrid ReferenceInstants(const SimulationOptions& options) {
  if (options.implementation == Implementation::kSampled) {
    return sim_internal::SampledInstants(options);
  }
  if (options.method == IntegratorMethod::kRk4) return sim_internal::Rk4Instants(options);
  return {};
}

std::string ToString(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::kOk:
      return "ok";
    case SimulationStatus::kDiverged:
      return "diverged";
    case SimulationStatus::kNonFinite:
      return "non_finite";
    case SimulationStatus::kStepLimit:
      return "step_limit";
    case SimulationStatus::kStopped:
      return "stopped";
  }
  return "unknown";
}

SimulationResult Simulate(const ClosedLoop& loop, const SimulationOptions& options,
                          const std::vector<Observer*>& observers) {
  loop.Validate();
  options.Validate();
  if (loop.dof() < 1 || loop.dof() > kMaxDof) {
    throw InvalidArgument("plant", std::to_string(loop.dof()) + " joints; 1 to " +
                                       std::to_string(kMaxDof) + " are supported");
  }
  if (loop.engine && options.implementation == Implementation::kContinuous &&
      options.method == IntegratorMethod::kDopri5) {
    throw InvalidArgument("simulation.integrator.method",
                          "dopri5 cannot drive the " + loop.engine->name() +
                              " plant engine, which steps at a fixed h; use rk4 or the sampled "
                              "implementation");
  }
  return sim_internal::Run(loop, options, observers).Execute();
}

}  // namespace tsm
