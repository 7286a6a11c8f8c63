#include "tsm/sim/simulation_options.h"

#include <algorithm>
#include <cmath>

#include "tsm/common/error.h"

namespace tsm {

void SimulationOptions::Validate() const {
  RequireOpenInterval("simulation.horizon", horizon, 0.0, 1e6);
  RequireOpenInterval("simulation.integrator.dt", dt, 0.0, horizon + 1e-12);
  if (horizon / dt > 1e8) {
    throw InvalidArgument("simulation.integrator.dt",
                          FormatValue(dt) + " s gives more than 1e8 steps over the horizon");
  }
  RequireGreater("simulation.integrator.abs_tol", abs_tol, 0.0);
  RequireGreater("simulation.integrator.rel_tol", rel_tol, 0.0);
  RequireOpenInterval("simulation.integrator.min_step", min_step, 0.0, dt);
  if (implementation == Implementation::kSampled) {
    RequireOpenInterval("simulation.sample_rate_hz", sample_rate_hz, 0.0, 1e7);
    if (horizon * sample_rate_hz < 1.0) {
      throw InvalidArgument("simulation.sample_rate_hz",
                            FormatValue(sample_rate_hz) + " Hz gives no sample within the horizon");
    }
  }
  for (int i = 0; i < noise_sigma_q.size(); ++i) {
    RequireAtLeast("simulation.measurement_noise.q", noise_sigma_q(i), 0.0);
  }
  for (int i = 0; i < noise_sigma_qdot.size(); ++i) {
    RequireAtLeast("simulation.measurement_noise.qdot", noise_sigma_qdot(i), 0.0);
  }
  RequireGreater("simulation.divergence_limit", divergence_limit, 0.0);
  if (implementation != Implementation::kSampled && !hardware.Ideal()) {
    throw InvalidArgument("simulation",
                          "delay, quantization, velocity_estimate and torque_rate_limit need "
                          "\"implementation\": \"sampled\"");
  }
}

double SimulationOptions::ObservationInterval() const {
  if (implementation == Implementation::kContinuous) return dt;
  const double period = 1.0 / sample_rate_hz;
  return period / std::max(1.0, std::ceil(period / dt - 1e-9));
}

std::string ToString(Implementation implementation) {
  return implementation == Implementation::kSampled ? "sampled" : "continuous";
}

std::string ToString(IntegratorMethod method) {
  return method == IntegratorMethod::kDopri5 ? "dopri5" : "rk4";
}

}  // namespace tsm
