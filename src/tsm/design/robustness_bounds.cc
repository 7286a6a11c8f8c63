#include "tsm/design/robustness_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tsm/design/design_error.h"

namespace tsm {

void ValidateJointDesign(const JointDesign& j, int joint) {
  using F = DesignField;
  RequireAtLeast(F::kDBar, joint, j.d_bar, 0.0);
  RequireGreater(F::kK1, joint, j.k1, 0.0);
  RequireGreater(F::kK2, joint, j.k2, 0.0);
  RequireOpenInterval(F::kRho, joint, j.rho, 0.0, 1.0);
  RequireGreater(F::kBeta, joint, j.beta, 0.0);
  RequireOpenInterval(F::kGamma, joint, j.gamma, 1.0, 2.0);
  RequireOpenInterval(F::kEta1, joint, j.eta1, 0.0, j.k1);    // η1 < k1, eq. (29)
  RequireOpenInterval(F::kEta2, joint, j.eta2, 0.0, j.k2);    // η2 < k2, eq. (30)
  RequireOpenInterval(F::kEta3, joint, j.eta3, 0.0, j.beta);  // 0 < η3 < β, eq. (40)
}

double QdotErrorBound(double delta, double beta, double gamma, double eta3) {
  return std::pow(delta / (beta - eta3), 1.0 / gamma);  // eq. (41)
}

double QErrorBound(double delta, double beta, double eta3) {
  return (beta / (beta - eta3) + 1.0) * delta;  // eq. (42)
}

double SolveTightBound(double a, double b, double rho, double d_bar) {
  if (d_bar <= 0.0) return 0.0;
  auto f = [&](double x) { return a * x + b * std::pow(x, rho) - d_bar; };
  double lo = 0.0;
  double hi = std::min(d_bar / a, std::pow(d_bar / b, 1.0 / rho));  // f(hi) >= 0
  for (int it = 0; it < 2000 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return hi;
}

RobustnessBounds ComputeRobustnessBounds(const JointDesign& j) {
  RobustnessBounds b{};
  b.delta1 = j.d_bar / (j.k1 - j.eta1);                                   // eq. (34)
  b.delta2 = std::pow(j.d_bar / (j.k2 - j.eta2), 1.0 / j.rho);            // eq. (35)
  b.delta = std::min(b.delta1, b.delta2);                                 // eq. (33)
  b.qdot_error_bound = QdotErrorBound(b.delta, j.beta, j.gamma, j.eta3);  // eq. (41)
  b.q_error_bound = QErrorBound(b.delta, j.beta, j.eta3);                 // eq. (42)
  b.delta_tight = SolveTightBound(j.k1 - j.eta1, j.k2 - j.eta2, j.rho, j.d_bar);
  b.qdot_error_bound_tight = QdotErrorBound(b.delta_tight, j.beta, j.gamma, j.eta3);
  b.q_error_bound_tight = QErrorBound(b.delta_tight, j.beta, j.eta3);
  return b;
}

}  // namespace tsm
