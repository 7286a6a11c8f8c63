#include "tsm/design/interval.h"

#include <cmath>
#include <limits>

#include "tsm/common/signed_power.h"

namespace tsm {

double WidenDown(double x, int ulps) {
  for (int k = 0; k < ulps; ++k) x = std::nextafter(x, -std::numeric_limits<double>::infinity());
  return x;
}

double WidenUp(double x, int ulps) {
  for (int k = 0; k < ulps; ++k) x = std::nextafter(x, std::numeric_limits<double>::infinity());
  return x;
}

Enclosure SigPow(const Enclosure& x, double a) {
  return MonotoneImage(x, [a](double v) { return sig(v, a); }, 2);
}

}  // namespace tsm
