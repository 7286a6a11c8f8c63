#include "tsm/control/reaching_laws/continuous.h"

#include <string>

#include "tsm/common/error.h"
#include "tsm/common/signed_power.h"

namespace tsm {

ContinuousReaching::ContinuousReaching(ContinuousGains gains) : g_(std::move(gains)) {
  const int n = dof();
  if (g_.k2.size() != n || g_.rho.size() != n) {
    throw InvalidArgument("k2/rho", "expected " + std::to_string(n) + " values per gain");
  }
  for (int i = 0; i < n; ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    RequireGreater("k1" + idx, g_.k1(i), 0.0);
    RequireGreater("k2" + idx, g_.k2(i), 0.0);
    RequireOpenInterval("rho" + idx, g_.rho(i), 0.0, 1.0);
  }
}

double ContinuousReaching::r(int i, double s) const {
  return g_.k1(i) * s + g_.k2(i) * sig(s, g_.rho(i));  // eq. (45)
}

}  // namespace tsm
