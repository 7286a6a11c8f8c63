#include "tsm/control/reaching_laws/boundary_layer.h"

#include <string>

#include "tsm/common/error.h"
#include "tsm/common/signed_power.h"

namespace tsm {

const LawDescriptor& BoundaryLayerReaching::Descriptor() {
  static const LawDescriptor d{
      "boundary_layer_tsm",
      "k sat(s/epsilon)",
      /*cpp_expression=*/"k[i] * sat(s / epsilon[i])",  // r() below
      "(44)",
      {PositiveGain("k", "rad/s²", {1.0, 100.0}), PositiveGain("epsilon", "rad", {1e-3, 1.0})},
      /*paper_bounds_apply=*/false,
      [](const LawGains& g) -> std::shared_ptr<const ReachingLaw> {
        const Vec& k = GainOf(g, "k");  // in order: argument evaluation order is unspecified
        return std::make_shared<const BoundaryLayerReaching>(k, GainOf(g, "epsilon"));
      }};
  return d;
}

BoundaryLayerReaching::BoundaryLayerReaching(Vec k, Vec epsilon)
    : k_(std::move(k)), epsilon_(std::move(epsilon)) {
  if (epsilon_.size() != k_.size()) {
    throw InvalidArgument("epsilon", "expected " + std::to_string(k_.size()) + " values, got " +
                                         std::to_string(epsilon_.size()));
  }
  // Joint by joint, k before epsilon (as the messages have always come).
  const LawDescriptor& d = Descriptor();
  for (int i = 0; i < dof(); ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    d.parameters[0].Check("k" + idx, k_(i));
    d.parameters[1].Check("epsilon" + idx, epsilon_(i));
  }
}

double BoundaryLayerReaching::r(int i, double s) const {
  return k_(i) * sat(s / epsilon_(i));  // eq. (44)
}

}  // namespace tsm
