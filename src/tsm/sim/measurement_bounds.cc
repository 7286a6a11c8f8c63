#include "tsm/sim/measurement_bounds.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

namespace tsm {
namespace {

double At(const Vec& v, int i) { return v.size() ? v(i) : 0.0; }

double QdotNoise(const SimulationOptions& o, int i) {
  return kNoiseSigmas * At(o.noise_sigma_qdot, i);
}

}  // namespace

SampledErrorBounds ErrorBoundsOf(const SimulationOptions& sampled, int n) {
  const ControllerHardwareOptions& hw = sampled.hardware;
  SampledErrorBounds out;
  const double t = 1.0 / sampled.sample_rate_hz;
  out.period = t;
  // A fractional delay applies the previous command first: the input is up
  // to the whole samples, rounded up, old.
  const double delay = hw.DelayIn(t);
  const double age = std::ceil(delay - 1e-9) * t;
  const double fraction = delay - std::floor(delay);
  std::optional<std::pair<LevantDifferentiator, LevantErrorSet>> levant;  // the last joint's
  for (int i = 0; i < n; ++i) {
    SampledMeasurement m;
    m.e_error = 0.5 * At(hw.quantization, i) + kNoiseSigmas * At(sampled.noise_sigma_q, i);
    m.age = age;
    m.command_switches = fraction > 1e-9 && fraction < 1.0 - 1e-9;
    switch (hw.velocity_estimate) {
      case VelocityEstimate::kMeasured:
        m.edot_error = QdotNoise(sampled, i);
        break;
      // Both start from the measured q̇ (its noise) and then difference the
      // measured q (each difference within 2 e_error / T of the true one).
      case VelocityEstimate::kBackwardDifference:  // (q_k − q_(k−1))/T lags q̇_k by ≤ T/2 · sup|q̈|
        m.edot_error = std::max(2.0 * m.e_error / t, QdotNoise(sampled, i));
        m.velocity_lag = 0.5 * t;
        break;
      case VelocityEstimate::kFirstOrder: {  // weights α(1−α)^j on differences j samples old
        const double alpha = 1.0 - std::exp(-2.0 * M_PI * hw.cutoff_hz * t);
        m.edot_error = std::max(2.0 * m.e_error / t, QdotNoise(sampled, i));
        m.velocity_lag = t * ((1.0 - alpha) / alpha + 0.5);
        m.velocity_memory = 1.0 - alpha;
        break;
      }
      case VelocityEstimate::kLevant: {
        const LevantDifferentiator d{t, hw.lipschitz, m.e_error, QdotNoise(sampled, i)};
        // joints with the same encoder and noise share one set
        if (!levant || levant->first.q_error != d.q_error ||
            levant->first.qdot_error != d.qdot_error)
          levant.emplace(d, SteadyLevantError(d));
        const LevantErrorSet& set = levant->second;
        if (!set.ok) {
          out.reason = "joint " + std::to_string(i + 1) + ": " + set.reason;
          return out;
        }
        m.edot_error = std::max(set.estimate_error, d.qdot_error);
        m.levant = d;
        break;
      }
    }
    out.measurement.push_back(m);
  }
  return out;
}

}  // namespace tsm
