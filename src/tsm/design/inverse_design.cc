#include "tsm/design/inverse_design.h"

#include <algorithm>
#include <cmath>

#include "tsm/design/design_error.h"

namespace tsm {
namespace {

// The p in (lo, hi) with a^(1/p) <= c, given a, c > 0. ln(a)/p is monotone in
// p, so the valid p form an interval that reaches lo or hi (open ends: "all
// p on that side") and otherwise ends at the root p* = ln a / ln c. Empty for
// none.
struct ExponentRange {
  double low, high;
};
std::optional<ExponentRange> ValidExponents(double a, double c, double lo, double hi) {
  auto ok = [&](double p) { return std::log(a) / p <= std::log(c); };
  const bool ok_lo = ok(lo), ok_hi = ok(hi);
  if (ok_lo && ok_hi) return ExponentRange{lo, hi};
  if (!ok_lo && !ok_hi) return std::nullopt;
  const double root = std::clamp(std::log(a) / std::log(c), lo, hi);
  return ok_lo ? ExponentRange{lo, root} : ExponentRange{root, hi};
}

}  // namespace

InverseDesign ComputeInverseDesign(const JointDesign& j, const AccuracySpec& spec, int joint) {
  RequireGreater(DesignField::kQError, joint, spec.q_error, 0.0);
  RequireGreater(DesignField::kQdotError, joint, spec.qdot_error, 0.0);
  ValidateJointDesign(j, joint);

  InverseDesign d{};
  d.delta_required = spec.q_error / (j.beta / (j.beta - j.eta3) + 1.0);  // eq. (42) inverted
  d.delta_required_qdot = (j.beta - j.eta3) * std::pow(spec.qdot_error, j.gamma);  // eq. (41)
  if (const auto gamma =
          ValidExponents(d.delta_required / (j.beta - j.eta3), spec.qdot_error, 1.0, 2.0)) {
    d.gamma_min = gamma->low;
    d.gamma_max = gamma->high;
  }
  const double delta = std::min(d.delta_required, d.delta_required_qdot);
  d.k1_min = j.eta1 + j.d_bar / delta;                   // eq. (34) inverted
  d.k2_min = j.eta2 + j.d_bar / std::pow(delta, j.rho);  // eq. (35) inverted
  if (j.d_bar == 0.0) {
    d.rho_max = 1.0;
  } else {
    if (const auto rho = ValidExponents(j.d_bar / (j.k2 - j.eta2), delta, 0.0, 1.0)) {
      d.rho_max = rho->high;
    }
  }
  return d;
}

}  // namespace tsm
