#include "tsm/model/torque_limit.h"

#include <cmath>
#include <limits>
#include <string>

#include "tsm/common/error.h"

namespace tsm {

TorqueLimit TorqueLimit::None(int n) {
  return TorqueLimit(Vec::Constant(n, std::numeric_limits<double>::infinity()));
}

TorqueLimit::TorqueLimit(const Vec& limit) : limit_(limit) {
  for (int i = 0; i < limit.size(); ++i) {
    if (!(limit(i) > 0.0)) {
      throw InvalidArgument("torque_limit[" + std::to_string(i) + "]",
                            FormatValue(limit(i)) + " must be > 0 N·m");
    }
    if (std::isfinite(limit(i))) active_ = true;
  }
}

}  // namespace tsm
