#include "tsm/control/reaching_laws/boundary_layer.h"

#include <string>

#include "tsm/common/error.h"
#include "tsm/common/signed_power.h"

namespace tsm {

BoundaryLayerReaching::BoundaryLayerReaching(Vec k, Vec epsilon)
    : k_(std::move(k)), epsilon_(std::move(epsilon)) {
  if (epsilon_.size() != k_.size()) {
    throw InvalidArgument("epsilon", "expected " + std::to_string(k_.size()) + " values, got " +
                                         std::to_string(epsilon_.size()));
  }
  for (int i = 0; i < dof(); ++i) {
    RequireGreater("k[" + std::to_string(i) + "]", k_(i), 0.0);
    RequireGreater("epsilon[" + std::to_string(i) + "]", epsilon_(i), 0.0);
  }
}

double BoundaryLayerReaching::r(int i, double s) const {
  return k_(i) * sat(s / epsilon_(i));  // eq. (44)
}

}  // namespace tsm
