#include "tsm/sim/controller_hardware.h"

#include <algorithm>
#include <cmath>

#include "tsm/common/error.h"
#include "tsm/design/levant_error_set.h"  // λ0, λ1 (Levant 2003, first order)

namespace tsm {
namespace {

// The longest delays accepted (a million samples, or an hour).
constexpr double kMaxDelaySamples = 1e6;
constexpr double kMaxDelaySeconds = 3600.0;
// A delay within this many samples of a whole number is that number (a delay
// in seconds divided by the period rounds).
constexpr double kWholeSampleTolerance = 1e-9;

double Sign(double v) { return v > 0.0 ? 1.0 : v < 0.0 ? -1.0 : 0.0; }

void RequirePerJoint(const char* field, const Vec& v, int n, bool allow_empty) {
  if (v.size() == 0 && allow_empty) return;
  if (v.size() != n) {
    throw InvalidArgument(field, "expected " + std::to_string(n) +
                                     " values (one per joint), found " + std::to_string(v.size()));
  }
  for (int i = 0; i < n; ++i) RequireGreater(field, v(i), 0.0);
}

void RequireDelay(const char* field, double delay, double max) {
  if (!(delay >= 0.0 && delay <= max)) {
    throw InvalidArgument(
        field, FormatValue(delay) + " is outside the allowed range [0, " + FormatValue(max) + "]");
  }
}

}  // namespace

std::string ToString(VelocityEstimate e) {
  switch (e) {
    case VelocityEstimate::kMeasured:
      return "measured";
    case VelocityEstimate::kBackwardDifference:
      return "backward_difference";
    case VelocityEstimate::kFirstOrder:
      return "first_order";
    case VelocityEstimate::kLevant:
      return "levant";
  }
  return "unknown";
}

bool ControllerHardwareOptions::Ideal() const {
  return delay_samples == 0.0 && delay_seconds == 0.0 && quantization.size() == 0 &&
         velocity_estimate == VelocityEstimate::kMeasured && torque_rate_limit.size() == 0;
}

void ControllerHardwareOptions::Validate(int n) const {
  RequireDelay("simulation.delay.samples", delay_samples, kMaxDelaySamples);
  RequireDelay("simulation.delay.seconds", delay_seconds, kMaxDelaySeconds);
  if (delay_samples > 0.0 && delay_seconds > 0.0) {
    throw InvalidArgument("simulation.delay", "give it in samples or in seconds, not both");
  }
  RequirePerJoint("simulation.quantization", quantization, n, true);
  RequirePerJoint("simulation.torque_rate_limit", torque_rate_limit, n, true);
  if (velocity_estimate == VelocityEstimate::kFirstOrder) {
    RequireGreater("simulation.velocity_estimate.cutoff_hz", cutoff_hz, 0.0);
  }
  if (velocity_estimate == VelocityEstimate::kLevant) {
    RequireGreater("simulation.velocity_estimate.lipschitz", lipschitz, 0.0);
  }
}

double ControllerHardwareOptions::DelayIn(double period) const {
  return delay_seconds > 0.0 ? delay_seconds / period : delay_samples;
}

ControllerHardware::ControllerHardware(const ControllerHardwareOptions& options, double period,
                                       int n)
    : o_(options), period_(period) {
  applied_.setZero(n);
  // A delay of (m + f) T: sample k's command is queued behind m others and
  // applied f T after sample k + m. A fraction within rounding of 1 is one
  // more whole sample.
  const double delay = o_.DelayIn(period);
  double whole = std::floor(delay);
  if (delay - whole > 1.0 - kWholeSampleTolerance) whole += 1.0;
  if (delay - whole > kWholeSampleTolerance) switch_offset_ = (delay - whole) * period;
  pending_.assign(static_cast<std::size_t>(whole) + 1, Vec::Zero(n));
}

void ControllerHardware::Quantize(Vec& q) const {
  for (int i = 0; i < o_.quantization.size(); ++i) {
    q(i) = std::round(q(i) / o_.quantization(i)) * o_.quantization(i);
  }
}

void ControllerHardware::Estimate(const Vec& q, Vec& qdot) {
  if (o_.velocity_estimate == VelocityEstimate::kMeasured) return;
  if (first_) {  // no earlier sample: start from the measured q̇
    q_prev_ = q;
    v_ = qdot;
    z0_ = q;
    z1_ = qdot;
    return;
  }
  const Vec diff = (q - q_prev_) / period_;
  q_prev_ = q;
  switch (o_.velocity_estimate) {
    case VelocityEstimate::kBackwardDifference:
      v_ = diff;
      break;
    case VelocityEstimate::kFirstOrder: {
      const double alpha = 1.0 - std::exp(-2.0 * M_PI * o_.cutoff_hz * period_);
      v_ += alpha * (diff - v_);
      break;
    }
    case VelocityEstimate::kLevant:
      // Explicit Euler of z0' = −λ1 √L |e|^½ sign(e) + z1, z1' = −λ0 L sign(e), e = z0 − q.
      for (int i = 0; i < q.size(); ++i) {
        const double e = z0_(i) - q(i);
        const double dz0 =
            -kLevantLambda1 * std::sqrt(o_.lipschitz * std::fabs(e)) * Sign(e) + z1_(i);
        z1_(i) += period_ * (-kLevantLambda0 * o_.lipschitz * Sign(e));
        z0_(i) += period_ * dz0;
      }
      v_ = z1_;
      break;
    case VelocityEstimate::kMeasured:
      break;
  }
  qdot = v_;
}

void ControllerHardware::Measure(Vec& q, Vec& qdot) {
  Quantize(q);
  Estimate(q, qdot);
  first_ = false;
}

const Vec& ControllerHardware::Actuate(const Vec& tau_cmd, const TorqueLimit& saturation) {
  // The newest command goes behind the delayed ones; the oldest comes out
  // (with no delay, the one just put in).
  const std::size_t slots = pending_.size();
  Vec& newest = pending_[(head_ + slots - 1) % slots];
  for (int i = 0; i < tau_cmd.size(); ++i) newest(i) = tau_cmd(i);
  Vec& next = pending_[head_];
  head_ = (head_ + 1) % slots;
  for (int i = 0; i < o_.torque_rate_limit.size(); ++i) {
    const double step = o_.torque_rate_limit(i) * period_;
    next(i) = applied_(i) + std::clamp(next(i) - applied_(i), -step, step);
  }
  for (int i = 0; i < next.size(); ++i) applied_(i) = next(i);
  saturation.ApplyTo(applied_);
  return applied_;
}

}  // namespace tsm
