#pragma once
// Element-wise nonlinearities of the paper: sig(x)^a (eq. 12), sign, sat.
#include <cmath>

namespace tsm {

/// sig(x)^a = |x|^a sign(x), eq. (12). Defined (and zero) at x = 0 for a > 0.
inline double sig(double x, double a) {
  if (x == 0.0) return 0.0;
  return std::copysign(std::pow(std::fabs(x), a), x);
}

/// sign(x) with sign(0) = 0.
inline double sign(double x) { return (x > 0.0) - (x < 0.0); }

/// sat(x) = x for |x| <= 1, sign(x) otherwise.
inline double sat(double x) { return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x); }

}  // namespace tsm
