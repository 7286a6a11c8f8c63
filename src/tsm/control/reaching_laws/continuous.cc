#include "tsm/control/reaching_laws/continuous.h"

#include <string>

#include "tsm/common/error.h"
#include "tsm/common/signed_power.h"

namespace tsm {

const LawDescriptor& ContinuousReaching::Descriptor() {
  static const LawDescriptor d{
      "continuous_tsm",
      "k1 s + k2 sig(s)^rho",
      /*cpp_expression=*/"k1[i] * s + k2[i] * sig(s, rho[i])",  // r() below
      "(17)/(24)/(45)",
      {PositiveGain("k1", "1/s²", {1.05, 60.0}, "eta1"),             // η1 < k1, eq. (29)
       PositiveGain("k2", "rad^(1-rho)/s²", {1.05, 200.0}, "eta2"),  // η2 < k2, eq. (30)
       OpenRange("rho", "1", 0.0, 1.0, {0.02, 0.9})},
      /*paper_bounds_apply=*/true,
      [](const LawGains& g) -> std::shared_ptr<const ReachingLaw> {
        return std::make_shared<const ContinuousReaching>(
            ContinuousGains{GainOf(g, "k1"), GainOf(g, "k2"), GainOf(g, "rho")});
      }};
  return d;
}

ContinuousReaching::ContinuousReaching(ContinuousGains gains) : g_(std::move(gains)) {
  const int n = dof();
  if (g_.k2.size() != n || g_.rho.size() != n) {
    throw InvalidArgument("k2/rho", "expected " + std::to_string(n) + " values per gain");
  }
  const LawDescriptor& d = Descriptor();
  d.parameters[0].CheckAll(g_.k1);
  d.parameters[1].CheckAll(g_.k2);
  d.parameters[2].CheckAll(g_.rho);
}

double ContinuousReaching::r(int i, double s) const {
  return g_.k1(i) * s + g_.k2(i) * sig(s, g_.rho(i));  // eq. (45)
}

}  // namespace tsm
