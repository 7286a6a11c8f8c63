#include "tsm/design/interval.h"

#include <cmath>
#include <limits>

#include "tsm/common/signed_power.h"

namespace tsm {

// (ulps + 1) ε |x|: the extra ulp covers the rounding of the widening itself.
double Slack(double x, int ulps) {
  return std::fabs(x) * ((ulps + 1) * std::numeric_limits<double>::epsilon()) +
         std::numeric_limits<double>::denorm_min();
}

double WidenDown(double x, int ulps) { return x - Slack(x, ulps); }

double WidenUp(double x, int ulps) { return x + Slack(x, ulps); }

namespace {

// sig(v)^a. The exponents 1/2 and 3/2 (2 − γ and γ of the paper's γ = 3/2,
// eqs. 13 and 24) by a square root: within the widening's 2 ulp, as pow is,
// at a fraction of its cost (pow was a third of a certificate's time).
double SigPowAt(double v, double a) {
  const double m = std::fabs(v);
  if (a == 0.5) return std::copysign(std::sqrt(m), v);
  if (a == 1.5) return std::copysign(m * std::sqrt(m), v);
  return sig(v, a);
}

}  // namespace

Enclosure SigPow(const Enclosure& x, double a) {
  return MonotoneImage(
      x, [a](double v) { return SigPowAt(v, a); }, 2);
}

}  // namespace tsm
