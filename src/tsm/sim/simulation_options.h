#pragma once
// How a closed loop is simulated.
#include <cstdint>
#include <optional>
#include <string>

#include "tsm/common/types.h"
#include "tsm/sim/controller_hardware.h"

namespace tsm {

/// "continuous": the law is evaluated wherever the integrator evaluates the
/// right-hand side. "sampled": the law is computed at sample_rate_hz from
/// (optionally noisy) measurements and held between samples (zero-order hold).
enum class Implementation { kContinuous, kSampled };

/// Fixed-step classical Runge–Kutta, or adaptive Dormand–Prince 5(4) with a
/// step floor (continuous implementation only).
enum class IntegratorMethod { kRk4, kDopri5 };

struct SimulationOptions {
  double horizon = 6.0;  ///< [s]
  Implementation implementation = Implementation::kContinuous;
  IntegratorMethod method = IntegratorMethod::kRk4;
  /// Continuous: the RK4 step, or dopri5's largest step. Sampled: the largest
  /// integration sub-step between samples. [s]
  double dt = 1e-4;
  double abs_tol = 1e-10;          ///< dopri5 absolute tolerance
  double rel_tol = 1e-10;          ///< dopri5 relative tolerance
  double min_step = 1e-8;          ///< dopri5 step floor [s]: below it a step is taken anyway
  double sample_rate_hz = 1000.0;  ///< sampled implementation [Hz]
  /// Standard deviation of white Gaussian measurement noise on q [rad] and
  /// q̇ [rad/s] per joint (sampled implementation); empty = none.
  Vec noise_sigma_q, noise_sigma_qdot;
  std::uint64_t noise_seed = 0;
  /// The controller's delay, encoder, q̇ estimate and torque-rate limit
  /// (sampled implementation); the default passes everything unchanged.
  ControllerHardwareOptions hardware;
  /// A run whose |q| or |q̇| exceeds this ends with status "diverged".
  double divergence_limit = 1e6;
  /// Hard cap on integration steps (guards against step-size collapse).
  std::int64_t max_steps = 20'000'000;

  /// Throws InvalidArgument naming the offending option.
  void Validate() const;
  /// Interval between observations [s] (resolution of settle times).
  double ObservationInterval() const;
};

std::string ToString(Implementation implementation);
std::string ToString(IntegratorMethod method);

}  // namespace tsm
