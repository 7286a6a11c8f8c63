#pragma once
// What a digital controller does between the plant and the law in the
// sampled implementation: encoder quantisation of the measured q, the q̇
// estimate the law is given (TSM laws use q̃̇ twice, eqs. 13 and 24), a
// computation delay (whole and fractional samples), and the actuator's
// torque-rate limit.
// ControllerHardware is per run (it has state); its options are immutable.
#include <string>
#include <vector>

#include "tsm/common/types.h"
#include "tsm/model/torque_limit.h"

namespace tsm {

enum class VelocityEstimate {
  kMeasured,            ///< the measured q̇ (a velocity sensor)
  kBackwardDifference,  ///< (q_k − q_(k−1)) / T of the measured q
  kFirstOrder,          ///< that difference through a first-order low-pass filter
  kLevant,              ///< Levant's first-order robust exact differentiator
};

/// "measured", "backward_difference", "first_order", "levant".
std::string ToString(VelocityEstimate e);

struct ControllerHardwareOptions {
  /// The delay between the measurement at t_k and the torque it gives being
  /// applied, in samples or in seconds (at most one of them non-zero; in
  /// seconds it stays fixed when the sample rate changes). The actuator
  /// applies zero until the first command arrives.
  double delay_samples = 0.0;
  double delay_seconds = 0.0;
  Vec quantization;  ///< encoder resolution per joint [rad]; empty: none
  VelocityEstimate velocity_estimate = VelocityEstimate::kMeasured;
  double cutoff_hz = 0.0;  ///< kFirstOrder: the filter's cutoff [Hz]
  double lipschitz = 0.0;  ///< kLevant: the bound L on |q̈| [rad/s²]
  Vec torque_rate_limit;   ///< per joint [N·m/s]; empty: none

  /// The measurement and the command pass unchanged.
  bool Ideal() const;
  /// Throws InvalidArgument naming the offending field (n joints).
  void Validate(int n) const;
  /// The delay in samples of `period` [s].
  double DelayIn(double period) const;
};

class ControllerHardware {
 public:
  /// `period` is the sample period T [s].
  ControllerHardware(const ControllerHardwareOptions& options, double period, int n);

  /// The measurement the law is given at this sample: q quantised, q̇
  /// replaced by its estimate from the quantised q (the first sample's
  /// estimate is the measured q̇).
  void Measure(Vec& q, Vec& qdot);
  /// The torque applied from SwitchOffset() after this sample's instant
  /// until as long after the next one, given the law's command of this
  /// sample: delayed, rate-limited (at most limit·T of change per sample)
  /// and saturated by `saturation`. Until the switch the previous one holds.
  const Vec& Actuate(const Vec& tau_cmd, const TorqueLimit& saturation);
  /// The fractional part of the delay [s], in [0, T).
  double SwitchOffset() const { return switch_offset_; }

 private:
  void Quantize(Vec& q) const;
  void Estimate(const Vec& q, Vec& qdot);

  const ControllerHardwareOptions& o_;
  const double period_;
  double switch_offset_ = 0.0;
  bool first_ = true;
  Vec q_prev_, v_, z0_, z1_;  ///< estimator state
  /// Commands computed but not yet applied, a ring of (whole samples of
  /// delay + 1) slots from head_, sized once: a sample allocates nothing.
  std::vector<Vec> pending_;
  std::size_t head_ = 0;
  Vec applied_;
};

}  // namespace tsm
