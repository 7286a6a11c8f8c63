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

Enclosure SigPow(const Enclosure& x, double a) {
  return MonotoneImage(
      x, [a](double v) { return sig(v, a); }, 2);
}

}  // namespace tsm
