#include "tsm/control/reaching_laws/double_power.h"

#include <string>

#include "tsm/common/error.h"
#include "tsm/common/signed_power.h"

namespace tsm {

const LawDescriptor& DoublePowerReaching::Descriptor() {
  static const LawDescriptor d{
      "double_power_tsm",
      "k1 sig(s)^alpha + k2 sig(s)^rho",
      /*cpp_expression=*/"k1[i] * sig(s, alpha[i]) + k2[i] * sig(s, rho[i])",  // r() below
      "(24) with r(s) of Gao & Hung (1993) plus a fast power",
      {PositiveGain("k1", "rad^(1-alpha)/s²", {1.05, 60.0}),
       OpenRange("alpha", "1", 1.0, kInfinity, {1.1, 3.0}),
       PositiveGain("k2", "rad^(1-rho)/s²", {1.05, 200.0}),
       OpenRange("rho", "1", 0.0, 1.0, {0.02, 0.9})},
      /*paper_bounds_apply=*/false,
      [](const LawGains& g) -> std::shared_ptr<const ReachingLaw> {
        return std::make_shared<const DoublePowerReaching>(DoublePowerGains{
            GainOf(g, "k1"), GainOf(g, "alpha"), GainOf(g, "k2"), GainOf(g, "rho")});
      }};
  return d;
}

DoublePowerReaching::DoublePowerReaching(DoublePowerGains gains) : g_(std::move(gains)) {
  const int n = dof();
  if (g_.alpha.size() != n || g_.k2.size() != n || g_.rho.size() != n) {
    throw InvalidArgument("alpha/k2/rho", "expected " + std::to_string(n) + " values per gain");
  }
  const LawDescriptor& d = Descriptor();
  const Vec* values[] = {&g_.k1, &g_.alpha, &g_.k2, &g_.rho};  // descriptor order
  for (int p = 0; p < 4; ++p) d.parameters[p].CheckAll(*values[p]);
}

double DoublePowerReaching::r(int i, double s) const {
  return g_.k1(i) * sig(s, g_.alpha(i)) + g_.k2(i) * sig(s, g_.rho(i));
}

double DoublePowerReaching::ReachingTimeBound(int i) const {
  return 1.0 / (g_.k1(i) * (g_.alpha(i) - 1.0)) + 1.0 / (g_.k2(i) * (1.0 - g_.rho(i)));
}

}  // namespace tsm
