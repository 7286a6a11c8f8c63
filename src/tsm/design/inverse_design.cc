#include "tsm/design/inverse_design.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "tsm/common/error.h"

namespace tsm {
namespace {

// Largest p in (lo, hi) with a^(1/p) <= c, given a, c > 0. a^(1/p) is monotone
// in p, so the set of valid p is an interval; returns hi for "all", empty for none.
std::optional<double> LargestExponent(double a, double c, double lo, double hi) {
  auto ok = [&](double p) { return std::log(a) / p <= std::log(c); };
  if (a < 1.0 && c < 1.0) {
    const double p = std::log(a) / std::log(c);  // a^(1/p) = c
    if (p <= lo) return std::nullopt;
    return std::min(p, hi);
  }
  if (ok(hi) && ok(lo)) return hi;
  if (!ok(hi) && !ok(lo)) return std::nullopt;
  return ok(hi) ? hi : std::log(a) / std::log(c);
}

}  // namespace

InverseDesign ComputeInverseDesign(const JointDesign& j, const AccuracySpec& spec, int joint) {
  const std::string idx = "[" + std::to_string(joint) + "]";
  RequireGreater("specs.q_error" + idx, spec.q_error, 0.0);
  RequireGreater("specs.qdot_error" + idx, spec.qdot_error, 0.0);
  ValidateJointDesign(j, joint);

  InverseDesign d{};
  d.delta_required = spec.q_error / (j.beta / (j.beta - j.eta3) + 1.0);  // eq. (42) inverted
  d.delta_required_qdot = (j.beta - j.eta3) * std::pow(spec.qdot_error, j.gamma);  // eq. (41)
  d.gamma_max = LargestExponent(d.delta_required / (j.beta - j.eta3), spec.qdot_error, 1.0, 2.0);
  const double delta = std::min(d.delta_required, d.delta_required_qdot);
  d.k1_min = j.eta1 + j.d_bar / delta;                   // eq. (34) inverted
  d.k2_min = j.eta2 + j.d_bar / std::pow(delta, j.rho);  // eq. (35) inverted
  if (j.d_bar == 0.0) {
    d.rho_max = 1.0;
  } else {
    d.rho_max = LargestExponent(j.d_bar / (j.k2 - j.eta2), delta, 0.0, 1.0);
  }
  return d;
}

}  // namespace tsm
