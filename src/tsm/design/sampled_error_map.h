#pragma once
// One joint's tracking error over one sample of the sampled inverse-dynamics
// law (eq. 24 held for one period T), as an interval enclosure
// (docs/sampled_certificate.md, "The one-sample map"):
//   u_k   = −r(s^m) − (1/(βγ)) sig(q̃̇^m)^(2−γ),  s^m = q̃^m + β sig(q̃̇^m)^γ
//   q̃̇'  = q̃̇ + T (u + w)
//   q̃'   = q̃ + T q̃̇ + T²/2 (u + w)
// where (q̃^m, q̃̇^m) is what the law was given (within `MeasurementError` of
// the state at the sample), u ranges over the law on those inputs (a command
// that changes inside the sample, as with a fractional delay, stays in that
// range), and |w| <= w̄ lumps the disturbance d̄ of eq. (28) with what
// changes inside one sample.
#include <memory>

#include "tsm/control/reaching_law.h"
#include "tsm/design/interval.h"

namespace tsm {

/// Bounds on |q̃^m − q̃| [rad] and |q̃̇^m − q̃̇| [rad/s] of the law's input.
struct MeasurementError {
  double e = 0.0, edot = 0.0;
};

class SampledErrorMap {
 public:
  /// Joint `joint` of `law`; r must be nondecreasing in s (every registered
  /// law is). Throws InvalidArgument unless T, β > 0, 1 < γ < 2, w̄ >= 0.
  SampledErrorMap(double period, double beta, double gamma, std::shared_ptr<const ReachingLaw> law,
                  int joint, double w_bar);

  /// The law's output u over measured inputs in `measured` [rad/s²].
  Enclosure Command(const Box2& measured) const;
  /// Every state one sample after a state in `x`, for every input within
  /// `m` of it and every |w| <= w̄.
  Box2 Image(const Box2& x, const MeasurementError& m) const;
  /// Every state one sample after a state in `x` with the law's output in
  /// `command` (Command of its inputs) and every |w| <= w̄.
  Box2 Advance(const Box2& x, const Enclosure& command) const;
  /// Every state within the sample that starts in `x` (at any instant of
  /// [t_k, t_k + T]), for the same inputs.
  Box2 Between(const Box2& x, const MeasurementError& m) const;
  /// The box of law inputs within `m` of a state in `x`.
  static Box2 Measured(const Box2& x, const MeasurementError& m);

  double period() const { return period_; }
  double beta() const { return beta_; }
  double gamma() const { return gamma_; }
  double w_bar() const { return w_bar_; }

 private:
  double period_, beta_, gamma_;
  std::shared_ptr<const ReachingLaw> law_;
  int joint_;
  double w_bar_;
};

/// s = q̃ + β sig(q̃̇)^γ over a box (eq. 13).
Enclosure SlidingVariable(const Box2& x, double beta, double gamma);

}  // namespace tsm
