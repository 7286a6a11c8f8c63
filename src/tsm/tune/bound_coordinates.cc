#include "tsm/tune/bound_coordinates.h"

#include <algorithm>
#include <cmath>

namespace tsm {
namespace {

// {x in box : A / x <= B} for x > 0: the exponent condition c^(1/x) <= e
// with A = ln c, B = ln e, which is eq. (35) in ρ and eq. (41) in γ.
std::optional<Interval> ExponentRange(double A, double B, const Interval& box) {
  Interval r = box;
  if (A == -kInfinity || (A <= 0.0 && B >= 0.0)) return r;  // holds for every x > 0
  if (A >= 0.0 && B <= 0.0) {
    if (A == 0.0 && B == 0.0) return r;
    return std::nullopt;
  }
  const double x = A / B;  // A, B of one sign
  if (A < 0.0) {
    r.hi = std::min(r.hi, x);  // 1/x >= B/A
  } else {
    r.lo = std::max(r.lo, x);  // 1/x <= B/A
  }
  if (!(r.lo <= r.hi)) return std::nullopt;
  return r;
}

}  // namespace

double PaperDelta(const JointBoundData& j, double k1, double k2, double rho) {
  const double delta1 = j.d_bar / (k1 - j.eta1);                       // eq. (34)
  const double delta2 = std::pow(j.d_bar / (k2 - j.eta2), 1.0 / rho);  // eq. (35)
  return std::min(delta1, delta2);                                     // eq. (33)
}

std::optional<Interval> RhoMeetingQBound(const JointBoundData& j, double k1, double k2, double beta,
                                         const Interval& box) {
  const double delta_required = j.q_error / (beta / (beta - j.eta3) + 1.0);  // eq. (42)
  if (j.d_bar / (k1 - j.eta1) <= delta_required) return box;                 // Δ1 suffices
  return ExponentRange(std::log(j.d_bar / (k2 - j.eta2)), std::log(delta_required), box);
}

std::optional<Interval> GammaMeetingQdotBound(const JointBoundData& j, double delta, double beta,
                                              const Interval& box) {
  return ExponentRange(std::log(delta / (beta - j.eta3)), std::log(j.qdot_error), box);  // (41)
}

}  // namespace tsm
