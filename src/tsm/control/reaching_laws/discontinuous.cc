#include "tsm/control/reaching_laws/discontinuous.h"

#include <string>

#include "tsm/common/error.h"
#include "tsm/common/signed_power.h"

namespace tsm {

const LawDescriptor& DiscontinuousReaching::Descriptor() {
  static const LawDescriptor d{
      "discontinuous_tsm",
      "k sign(s)",
      /*cpp_expression=*/"k[i] * sign(s)",  // r() below
      "(16)/(43)",
      {PositiveGain("k", "rad/s²", {1.0, 100.0})},
      /*paper_bounds_apply=*/false,
      [](const LawGains& g) -> std::shared_ptr<const ReachingLaw> {
        return std::make_shared<const DiscontinuousReaching>(GainOf(g, "k"));
      }};
  return d;
}

DiscontinuousReaching::DiscontinuousReaching(Vec k) : k_(std::move(k)) {
  Descriptor().parameters[0].CheckAll(k_);
}

double DiscontinuousReaching::r(int i, double s) const { return k_(i) * sign(s); }  // eq. (43)

}  // namespace tsm
