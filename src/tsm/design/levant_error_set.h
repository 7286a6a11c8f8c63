#pragma once
// The error of Levant's first-order differentiator as the controller runs it
// (Euler at T of z0' = −λ1 √L |σ|^½ sign σ + z1, z1' = −λ0 L sign σ,
// σ = z0 − q^m; docs/sampled_certificate.md, "Levant's differentiator"):
// with e0 = z0 − q, e1 = z1 − q̇ before the update at a sample, one sample
// is the map of the plane
//   e0' = e0 − T λ1 √L sig(e0 − n)^½ + T e1 − r0,   e1' = e1 − T λ0 L sign(e0 − n) − r1,
// |n| ≤ the measured q's error, |r0| ≤ L_q T²/2, |r1| ≤ L_q T for |q̈| ≤ L_q,
// and the estimate it gives is off by e1 − T λ0 L sign(e0 − n). Its invariant
// sets are found with the same interval paving as the law's
// (design/invariant_paving.h), with |q̈| ≤ L_q = L: the bound the
// differentiator is designed for, which the certificate then checks.
#include <string>
#include <vector>

#include "tsm/design/interval.h"

namespace tsm {

/// Levant's gains λ0, λ1 (Levant 2003, first order), as the controller uses them.
inline constexpr double kLevantLambda0 = 1.1, kLevantLambda1 = 1.5;

struct LevantDifferentiator {
  double period = 0.0;      ///< T [s]
  double lipschitz = 0.0;   ///< L [rad/s²]: its gain, and the bound on |q̈| assumed
  double q_error = 0.0;     ///< bound on |q^m − q| (encoder, noise) [rad]
  double qdot_error = 0.0;  ///< bound on the measured q̇'s error, given at the first sample [rad/s]

  /// One sample of (e0, e1) for states in `x` (x.e: e0, x.edot: e1): a box
  /// for each sign of σ = e0 − n the states may have (sign 0 included),
  /// appended to `out`.
  void Images(const Box2& x, std::vector<Box2>& out) const;
  /// The estimate's error at the sample for states in `x`.
  Enclosure EstimateError(const Box2& x) const;
};

struct LevantErrorSet {
  bool ok = false;
  std::string reason;           ///< why not, when not ok
  double estimate_error = 0.0;  ///< sup |v − q̇| at the samples, once (e0, e1) is in the set [rad/s]
  Box2 hull{Enclosure(0.0), Enclosure(0.0)};  ///< of (e0, e1) [rad, rad/s]
  int cells = 0;
};

/// The least union of grid cells closed under Image() that holds the origin:
/// once (e0, e1) is in it, it stays, and the estimate's error is at most
/// estimate_error. Refined around the set while that bound improves.
LevantErrorSet SteadyLevantError(const LevantDifferentiator& d);

/// The invariant set closed from a run's start, for a run
/// whose q̇(0) is `qdot0`: the differentiator starts at (q^m, q̇^m), gives q̇^m
/// at the first sample and is first updated at the second, where
/// e0 = q^m(0) − q(T) lags by T q̇(0). Its estimate_error holds from the
/// first sample on.
LevantErrorSet LevantErrorFrom(const LevantDifferentiator& d, double qdot0);

}  // namespace tsm
