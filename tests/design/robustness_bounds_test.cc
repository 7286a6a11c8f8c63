// Tests for the Section 4 robustness bounds (tsm/design/robustness_bounds.h),
// on the paper's Fig. 4 design (docs/paper.md "The paper's Section 5 example", eq. 47):
// d̄ = 3, k1 = k2 = 16, η1 = η2 = 1, ρ = 0.2, β = 0.5, γ = 1.48, η3 = 0.1.
#include "tsm/design/robustness_bounds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "support/expect_invalid.h"
#include "tsm/common/error.h"
#include "tsm/common/random.h"
#include "tsm/design/design_error.h"

namespace {

using tsm::ComputeRobustnessBounds;
using tsm::JointDesign;
using tsm::RobustnessBounds;

JointDesign Fig4Design() {
  JointDesign j;
  j.d_bar = 3.0;
  j.k1 = 16.0;
  j.k2 = 16.0;
  j.rho = 0.2;
  j.beta = 0.5;
  j.gamma = 1.48;
  j.eta1 = 1.0;
  j.eta2 = 1.0;
  j.eta3 = 0.1;
  return j;
}

void ExpectRelNear(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, rel * std::fabs(expected)) << "expected " << expected;
}

TEST(RobustnessBoundsTest, PapersEq47Numbers) {
  const RobustnessBounds b = ComputeRobustnessBounds(Fig4Design());
  // eq. (34): Δ1 = d̄/(k1 − η1) = 3/15 = 0.2 (paper: Δ1 = 0.2).
  ExpectRelNear(b.delta1, 0.2, 1e-12);
  // eq. (35): Δ2 = (d̄/(k2 − η2))^(1/ρ) = 0.2^5 = 0.00032 (paper: Δ2 = 0.00032).
  ExpectRelNear(b.delta2, 0.00032, 1e-12);
  // eq. (33): Δ = min(Δ1, Δ2) = Δ2 (paper: Δ = Δ2).
  EXPECT_EQ(b.delta, b.delta2);
}

TEST(RobustnessBoundsTest, ErrorBoundsClosedForms) {
  const RobustnessBounds b = ComputeRobustnessBounds(Fig4Design());
  // eq. (42): |q̃| <= (β/(β − η3) + 1) Δ = 2.25 · 0.00032 = 0.00072.
  ExpectRelNear(b.q_error_bound, 0.00072, 1e-12);
  // eq. (41): |q̃̇| <= (Δ/(β − η3))^(1/γ) = 0.0008^(1/1.48).
  ExpectRelNear(b.qdot_error_bound, std::pow(0.0008, 1.0 / 1.48), 1e-12);
  // The paper's design meets its own specs |q̃| <= 0.001, |q̃̇| <= 0.01 (misprint 3).
  EXPECT_LT(b.q_error_bound, 0.001);
  EXPECT_LT(b.qdot_error_bound, 0.01);
}

TEST(RobustnessBoundsTest, TightBoundIsTheRootAndNeverLooser) {
  const JointDesign j = Fig4Design();
  const RobustnessBounds b = ComputeRobustnessBounds(j);
  const double x = b.delta_tight;
  // Residual of (k1 − η1) x + (k2 − η2) x^ρ = d̄.
  EXPECT_NEAR(15.0 * x + 15.0 * std::pow(x, 0.2) - 3.0, 0.0, 1e-12);
  // Bracketing: f changes sign across x (f increasing), so x is the root to ~1e-12 relative.
  EXPECT_LT(15.0 * x * (1 - 1e-12) + 15.0 * std::pow(x * (1 - 1e-12), 0.2), 3.0);
  EXPECT_GT(15.0 * x * (1 + 1e-12) + 15.0 * std::pow(x * (1 + 1e-12), 0.2), 3.0);
  EXPECT_GT(x, 0.0);
  EXPECT_LE(x, b.delta);
  // The tight error bounds are eqs. (41), (42) at Δ = delta_tight.
  ExpectRelNear(b.q_error_bound_tight, 2.25 * x, 1e-12);
  ExpectRelNear(b.qdot_error_bound_tight, std::pow(x / 0.4, 1.0 / 1.48), 1e-12);
}

TEST(RobustnessBoundsTest, SolveTightBoundMatchesQuadraticClosedForm) {
  // ρ = ½: with y = √x, a y² + b y − d̄ = 0, so y = (−b + √(b² + 4 a d̄)) / (2a).
  EXPECT_NEAR(tsm::SolveTightBound(1.0, 1.0, 0.5, 2.0), 1.0, 1e-15);  // x + √x = 2
  EXPECT_NEAR(tsm::SolveTightBound(2.0, 3.0, 0.5, 5.0), 1.0, 1e-15);  // 2x + 3√x = 5
  tsm::Rng rng(61);
  for (int k = 0; k < 200; ++k) {
    const double a = rng.Uniform(0.1, 100), b = rng.Uniform(0.1, 100), d = rng.Uniform(0.0, 50);
    const double y = (-b + std::sqrt(b * b + 4 * a * d)) / (2 * a);
    ExpectRelNear(tsm::SolveTightBound(a, b, 0.5, d), y * y, 1e-12);
  }
  EXPECT_EQ(tsm::SolveTightBound(15.0, 15.0, 0.2, 0.0), 0.0);
}

TEST(RobustnessBoundsTest, TightBoundBelowDeltaForRandomDesigns) {
  // By the derivation in robustness_bounds.h, delta_tight <= min(Δ1, Δ2) always.
  tsm::Rng rng(62);
  for (int k = 0; k < 300; ++k) {
    JointDesign j = Fig4Design();
    j.d_bar = rng.Uniform(0.01, 20);
    j.k1 = rng.Uniform(1.5, 100);
    j.k2 = rng.Uniform(1.5, 100);
    j.eta1 = rng.Uniform(0.01, 1.0);
    j.eta2 = rng.Uniform(0.01, 1.0);
    j.rho = rng.Uniform(0.05, 0.95);
    const RobustnessBounds b = ComputeRobustnessBounds(j);
    EXPECT_LE(b.delta_tight, b.delta * (1 + 1e-12));
    const double a = j.k1 - j.eta1, c = j.k2 - j.eta2;
    const double residual = a * b.delta_tight + c * std::pow(b.delta_tight, j.rho) - j.d_bar;
    EXPECT_NEAR(residual, 0.0, 1e-11 * j.d_bar);
    EXPECT_LE(b.q_error_bound_tight, b.q_error_bound * (1 + 1e-12));
    EXPECT_LE(b.qdot_error_bound_tight, b.qdot_error_bound * (1 + 1e-12));
  }
}

TEST(RobustnessBoundsTest, ZeroDisturbanceGivesZeroBounds) {
  JointDesign j = Fig4Design();
  j.d_bar = 0.0;
  const RobustnessBounds b = ComputeRobustnessBounds(j);
  EXPECT_EQ(b.delta1, 0.0);
  EXPECT_EQ(b.delta2, 0.0);
  EXPECT_EQ(b.delta, 0.0);
  EXPECT_EQ(b.delta_tight, 0.0);
  EXPECT_EQ(b.q_error_bound, 0.0);
  EXPECT_EQ(b.qdot_error_bound, 0.0);
}

TEST(RobustnessBoundsTest, StandaloneErrorBoundFunctions) {
  // eq. (41): ((β − η3)⁻¹ Δ)^(1/γ); eq. (42): (β/(β − η3) + 1) Δ.
  ExpectRelNear(tsm::QdotErrorBound(0.01, 0.5, 1.5, 0.1), std::pow(0.025, 1.0 / 1.5), 1e-14);
  ExpectRelNear(tsm::QErrorBound(0.01, 0.5, 0.1), 0.0225, 1e-14);
  // Δ equal to β − η3 gives a velocity bound of exactly 1 for every γ.
  EXPECT_NEAR(tsm::QdotErrorBound(0.4, 0.5, 1.3, 0.1), 1.0, 1e-15);
}

TEST(RobustnessBoundsTest, ValidDesignPasses) {
  EXPECT_NO_THROW(tsm::ValidateJointDesign(Fig4Design(), 0));
  JointDesign j = Fig4Design();
  j.d_bar = 0.0;  // d̄ >= 0 allowed
  EXPECT_NO_THROW(tsm::ValidateJointDesign(j, 0));
}

void ExpectInvalid(const JointDesign& j, int joint, const std::string& field,
                   const std::string& expected_what) {
  tsm::test::ExpectInvalid([&] { tsm::ValidateJointDesign(j, joint); }, field, expected_what);
  // The error is a DesignError whose field id and joint give the same name.
  try {
    tsm::ValidateJointDesign(j, joint);
  } catch (const tsm::DesignError& e) {
    EXPECT_EQ(tsm::FieldId(e.id(), e.joint()), field);
    EXPECT_EQ(e.joint(), joint);
  }
}

TEST(RobustnessBoundsTest, ValidateRejectsMarginsOutOfRange) {
  JointDesign j = Fig4Design();
  j.eta1 = 16.0;  // η1 = k1: eq. (29) needs η1 < k1
  ExpectInvalid(j, 0, "eta1[0]", "eta1[0]: 16 is outside the allowed range (0, 16)");
  j.eta1 = 20.0;
  ExpectInvalid(j, 1, "eta1[1]", "eta1[1]: 20 is outside the allowed range (0, 16)");
  j = Fig4Design();
  j.eta2 = 16.0;  // eq. (30): η2 < k2
  ExpectInvalid(j, 1, "eta2[1]", "eta2[1]: 16 is outside the allowed range (0, 16)");
  j = Fig4Design();
  j.eta3 = 0.5;  // eq. (40): η3 < β
  ExpectInvalid(j, 0, "eta3[0]", "eta3[0]: 0.5 is outside the allowed range (0, 0.5)");
  j.eta3 = 0.0;  // η3 > 0
  ExpectInvalid(j, 0, "eta3[0]", "eta3[0]: 0 is outside the allowed range (0, 0.5)");
  j.eta3 = -0.1;
  ExpectInvalid(j, 0, "eta3[0]", "eta3[0]: -0.1 is outside the allowed range (0, 0.5)");
  j = Fig4Design();
  j.eta1 = 0.0;  // η1 > 0
  ExpectInvalid(j, 0, "eta1[0]", "eta1[0]: 0 is outside the allowed range (0, 16)");
}

TEST(RobustnessBoundsTest, ValidateRejectsGainsOutOfRange) {
  JointDesign j = Fig4Design();
  j.d_bar = -3.0;
  ExpectInvalid(j, 1, "d_bar[1]", "d_bar[1]: -3 must be finite and >= 0");
  j = Fig4Design();
  j.k1 = 0.0;
  ExpectInvalid(j, 0, "k1[0]", "k1[0]: 0 must be finite and > 0");
  j = Fig4Design();
  j.k2 = -1.0;
  ExpectInvalid(j, 0, "k2[0]", "k2[0]: -1 must be finite and > 0");
  j = Fig4Design();
  j.rho = 1.0;
  ExpectInvalid(j, 0, "rho[0]", "rho[0]: 1 is outside the allowed range (0, 1)");
  j = Fig4Design();
  j.beta = 0.0;
  ExpectInvalid(j, 0, "beta[0]", "beta[0]: 0 must be finite and > 0");
  j = Fig4Design();
  j.gamma = 2.0;
  ExpectInvalid(j, 1, "gamma[1]", "gamma[1]: 2 is outside the allowed range (1, 2)");
  j = Fig4Design();
  j.gamma = std::numeric_limits<double>::quiet_NaN();
  ExpectInvalid(j, 0, "gamma[0]", "gamma[0]: NaN is outside the allowed range (1, 2)");
}

}  // namespace
