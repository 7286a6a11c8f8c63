// The sampled-data estimate (src/tsm/design/sampled_data_estimate.h) on the
// paper's Fig. 4 joint design (d̄ = 3, k1 = k2 = 16, ρ = 0.2, β = 0.5,
// γ = 1.48, η = 1, 1, 0.1): its limit as T → 0 is eq. (33), it grows with
// the input's age, it has no fixed point at a slow rate, and its ē solves the
// fixed-point equation of the header (recomputed here independently).
#include "tsm/design/sampled_data_estimate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tsm {
namespace {

const JointDesign kFig4{3.0, 16.0, 16.0, 0.2, 0.5, 1.48, 1.0, 1.0, 0.1};

SampledDataInput Age(double tau, double rate = 8.0, double quantization = 0.0) {
  return {tau, rate, quantization};
}

// ē shrinks only as τ^ρ (the Hölder exponent of sig(s)^ρ, ρ = 0.2): τ = 1e-50 s
// leaves it near 1e-9 rad/s².
TEST(SampledDataEstimateTest, AVanishingPeriodGivesEq33) {
  const SampledDataEstimate e = EstimateSampledData(kFig4, Age(1e-50, 0.0));
  ASSERT_TRUE(e.converged);
  EXPECT_LT(e.e_bar, 1e-6);
  EXPECT_NEAR(e.delta, 0.00032, 1e-8);            // (3/15)^(1/0.2), eq. (35)
  EXPECT_NEAR(e.q_bound, 2.25 * e.delta, 1e-15);  // eq. (42): (β/(β − η3) + 1) Δ
}

TEST(SampledDataEstimateTest, GrowsWithTheInputsAgeAndFailsWhenSlow) {
  double previous = 0.0;
  for (double tau : {1e-5, 1e-4, 1e-3, 3e-3}) {
    const SampledDataEstimate e = EstimateSampledData(kFig4, Age(tau));
    ASSERT_TRUE(e.converged) << tau;
    EXPECT_GT(e.delta, previous) << tau;
    previous = e.delta;
  }
  EXPECT_FALSE(EstimateSampledData(kFig4, Age(0.1)).converged);
}

TEST(SampledDataEstimateTest, ItsDisturbanceSolvesTheFixedPointEquation) {
  const double tau = 1e-3, rate = 8.0, eps = 4.8e-5;
  const SampledDataEstimate e = EstimateSampledData(kFig4, Age(tau, rate, eps));
  ASSERT_TRUE(e.converged);
  const JointDesign& j = kFig4;
  const double d = j.d_bar + e.e_bar;
  const double delta = std::min(d / (j.k1 - j.eta1), std::pow(d / (j.k2 - j.eta2), 1.0 / j.rho));
  EXPECT_NEAR(delta, e.delta, 1e-12 * delta);
  const double v = std::pow(delta / (j.beta - j.eta3), 1.0 / j.gamma);  // eq. (41)
  const double bg = j.beta * j.gamma, reach = j.k1 * delta + j.k2 * std::pow(delta, j.rho);
  const double a = std::pow(v, 2.0 - j.gamma) / bg + reach + d;
  const double sigma = tau * bg * std::pow(v, j.gamma - 1.0) * (d + reach) + eps / 2.0;
  const double holder_q = std::pow(2.0, j.gamma - 1.0) * std::pow(tau * a, 2.0 - j.gamma) / bg;
  const double holder_s = std::pow(2.0, 1.0 - j.rho) * std::pow(sigma, j.rho);
  const double e_bar = holder_q + j.k1 * sigma + j.k2 * holder_s + tau * rate;
  EXPECT_NEAR(e_bar, e.e_bar, 1e-9 * e_bar);
  EXPECT_NEAR(e.qdot_bound, v, 1e-12 * v);
}

}  // namespace
}  // namespace tsm
