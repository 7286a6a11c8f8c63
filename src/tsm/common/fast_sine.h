#pragma once
// sin(x) without a libm call, for sums of many sinusoids evaluated at every
// integrator stage (band-limited noise): two-constant Cody–Waite reduction
// by π/2, then the fdlibm kernels __kernel_sin / __kernel_cos (Sun
// Microsystems 1993, minimax polynomials on [−π/4, π/4]) with the quadrant
// chosen arithmetically. Plain IEEE operations only, so the result is the
// same wherever the operations are not contracted into FMAs.
//
// Accuracy: absolute error within 2e-16 of std::sin for |x| <= 1e5 (tests/common/
// fast_sine_test.cc); the reduction keeps n·π/2 exact for |n| < 2^20, so it is
// meant for moderate arguments (a few thousand radians: ω t + φ over a run).
#include <cstdint>
#include <cstring>

namespace tsm {

/// sin(x) for |x| <= 1e5 (see the file comment for the accuracy).
inline double FastSin(double x) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;  // first 33 bits of π/2
  constexpr double kPio2Lo = 6.07710050650619224932e-11;  // π/2 − kPio2Hi
  constexpr double kShift = 0x1.8p52;                     // rounds to an integer
  // n = round(x · 2/π) by the shift trick; its two low bits are the quadrant.
  const double shifted = x * kTwoOverPi + kShift;
  std::uint64_t bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  const double n = shifted - kShift;
  const double r = (x - n * kPio2Hi) - n * kPio2Lo;  // in [−π/4, π/4] (plus rounding)
  const double z = r * r;
  // __kernel_sin(r, 0): r + r³ (S1 + z (S2 + … + z⁴ S6)).
  const double sin_r =
      r + (z * r) *
              (-1.66666666666666324348e-01 +
               z * (8.33333333332248946124e-03 +
                    z * (-1.98412698298579493134e-04 +
                         z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 +
                                                                z * 1.58969099521155010221e-10)))));
  // __kernel_cos(r, 0): 1 − z/2 + z² (C1 + … + z⁵ C6), summed as fdlibm does.
  const double poly =
      z * (4.16666666666666019037e-02 +
           z * (-1.38888888888741095749e-03 +
                z * (2.48015872894767294178e-05 +
                     z * (-2.75573143513906633035e-07 +
                          z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  const double hz = 0.5 * z, w = 1.0 - hz;
  const double cos_r = w + (((1.0 - w) - hz) + z * poly);
  // Quadrant q: sin x = sin r, cos r, −sin r, −cos r.
  const unsigned q = static_cast<unsigned>(bits) & 3u;
  const double v = (q & 1u) ? cos_r : sin_r;
  return (q & 2u) ? -v : v;
}

}  // namespace tsm
