#include "tsm/control/reaching_laws/discontinuous.h"

#include <string>

#include "tsm/common/error.h"
#include "tsm/common/signed_power.h"

namespace tsm {

DiscontinuousReaching::DiscontinuousReaching(Vec k) : k_(std::move(k)) {
  for (int i = 0; i < dof(); ++i) RequireGreater("k[" + std::to_string(i) + "]", k_(i), 0.0);
}

double DiscontinuousReaching::r(int i, double s) const { return k_(i) * sign(s); }  // eq. (43)

}  // namespace tsm
