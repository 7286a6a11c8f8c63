// Tests for the inverse design (tsm/design/inverse_design.h): from the accuracy
// specs to Δ, γ, k1, k2 and ρ limits by inverting eqs. (34), (35), (41), (42).
// Reference numbers: the paper's Fig. 4 design task (docs/paper.md, misprint 3 reading
// |q̃| <= 0.001, |q̃̇| <= 0.01).
#include "tsm/design/inverse_design.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tsm/common/error.h"
#include "tsm/design/robustness_bounds.h"

namespace {

using tsm::AccuracySpec;
using tsm::ComputeInverseDesign;
using tsm::ComputeRobustnessBounds;
using tsm::InverseDesign;
using tsm::JointDesign;

JointDesign Fig4Design(double gamma = 1.48) {
  JointDesign j;
  j.d_bar = 3.0;
  j.k1 = 16.0;
  j.k2 = 16.0;
  j.rho = 0.2;
  j.beta = 0.5;
  j.gamma = gamma;
  j.eta1 = 1.0;
  j.eta2 = 1.0;
  j.eta3 = 0.1;
  return j;
}

const AccuracySpec kFig4Spec{0.001, 0.01};

void ExpectRelNear(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, rel * std::fabs(expected)) << "expected " << expected;
}

TEST(InverseDesignTest, DeltaRequiredIsPapers000044) {
  const InverseDesign d = ComputeInverseDesign(Fig4Design(), kFig4Spec, 0);
  // eq. (42) inverted: Δ <= e_q / (β/(β − η3) + 1) = 0.001 / 2.25 = 0.000444…
  ExpectRelNear(d.delta_required, 0.001 / 2.25, 1e-12);
  EXPECT_NEAR(d.delta_required, 0.00044, 5e-6);  // the paper's rounded figure
  // eq. (41) inverted at the joint's γ: Δ <= (β − η3) e_v^γ = 0.4 · 0.01^1.48.
  ExpectRelNear(d.delta_required_qdot, 0.4 * std::pow(0.01, 1.48), 1e-12);
}

TEST(InverseDesignTest, GammaMaxIsPapers148) {
  const InverseDesign d = ComputeInverseDesign(Fig4Design(), kFig4Spec, 0);
  ASSERT_TRUE(d.gamma_max.has_value());
  // eq. (41) at Δ = delta_required: ((β − η3)⁻¹ Δ)^(1/γ) <= e_v ⇔
  // γ <= ln(Δ/(β − η3)) / ln(e_v) = ln(0.000444…/0.4) / ln(0.01) = 1.4771…
  const double expected = std::log((0.001 / 2.25) / 0.4) / std::log(0.01);
  ExpectRelNear(*d.gamma_max, expected, 1e-9);
  EXPECT_NEAR(*d.gamma_max, 1.4771, 1e-4);
  EXPECT_NEAR(*d.gamma_max, 1.48, 0.005);  // the paper rounds to 1.48
  // At γ = gamma_max the velocity bound (41) is exactly the spec.
  ExpectRelNear(tsm::QdotErrorBound(d.delta_required, 0.5, *d.gamma_max, 0.1), 0.01, 1e-9);
  // gamma_max does not depend on the joint's own γ.
  const InverseDesign d2 = ComputeInverseDesign(Fig4Design(1.2), kFig4Spec, 0);
  ASSERT_TRUE(d2.gamma_max.has_value());
  EXPECT_EQ(*d2.gamma_max, *d.gamma_max);
}

TEST(InverseDesignTest, GainAndExponentLimitsInvertEqs34And35) {
  for (double gamma : {1.48, 1.3}) {
    const JointDesign j = Fig4Design(gamma);
    const InverseDesign d = ComputeInverseDesign(j, kFig4Spec, 0);
    const double target = std::min(d.delta_required, d.delta_required_qdot);
    // Closed forms: k1 = η1 + d̄/Δ (eq. 34), k2 = η2 + d̄/Δ^ρ (eq. 35),
    // ρ = ln(d̄/(k2 − η2)) / ln Δ (eq. 35 solved for ρ).
    ExpectRelNear(d.k1_min, 1.0 + 3.0 / target, 1e-12);
    ExpectRelNear(d.k2_min, 1.0 + 3.0 / std::pow(target, 0.2), 1e-12);
    ASSERT_TRUE(d.rho_max.has_value());
    ExpectRelNear(*d.rho_max, std::log(3.0 / 15.0) / std::log(target), 1e-12);
    // Plugging the limits back into the forward bounds gives Δ equal to the target.
    JointDesign j1 = j;
    j1.k1 = d.k1_min;
    ExpectRelNear(ComputeRobustnessBounds(j1).delta1, target, 1e-12);
    JointDesign j2 = j;
    j2.k2 = d.k2_min;
    ExpectRelNear(ComputeRobustnessBounds(j2).delta2, target, 1e-12);
    JointDesign j3 = j;
    j3.rho = *d.rho_max;
    ExpectRelNear(ComputeRobustnessBounds(j3).delta2, target, 1e-12);
    // The paper's k2 = 16, ρ = 0.2 meet the target through Δ2 (eq. 47), while the
    // linear term alone would need k1 of several thousand (Remark 6).
    EXPECT_LE(d.k2_min, 16.0);
    EXPECT_GT(*d.rho_max, 0.2);
    EXPECT_GT(d.k1_min, 1000.0);
  }
}

TEST(InverseDesignTest, BindingSpecSwitchesWithGamma) {
  // γ = 1.48 > gamma_max: the velocity spec binds; γ = 1.3 < gamma_max: the position spec.
  const InverseDesign hi = ComputeInverseDesign(Fig4Design(1.48), kFig4Spec, 0);
  EXPECT_LT(hi.delta_required_qdot, hi.delta_required);
  const InverseDesign lo = ComputeInverseDesign(Fig4Design(1.3), kFig4Spec, 0);
  EXPECT_GT(lo.delta_required_qdot, lo.delta_required);
  ExpectRelNear(lo.k1_min, 1.0 + 3.0 / lo.delta_required, 1e-12);
}

TEST(InverseDesignTest, GammaMaxEmptyWhenInfeasible) {
  // e_q = 0.1: Δ/(β − η3) = (0.1/2.25)/0.4 = 0.111 > e_v = 0.01, and
  // 0.111^(1/γ) > 0.111 for every γ > 1: no γ meets the velocity spec.
  EXPECT_FALSE(ComputeInverseDesign(Fig4Design(), AccuracySpec{0.1, 0.01}, 0).gamma_max);
  // Δ/(β − η3) = (10/2.25)/0.4 = 11.1 >= 1 and e_v = 0.5 < 1: a^(1/γ) > 1 > e_v.
  EXPECT_FALSE(ComputeInverseDesign(Fig4Design(), AccuracySpec{10.0, 0.5}, 0).gamma_max);
  // a = 11.1, e_v = 3: a^(1/γ) <= 3 needs γ >= ln 11.1 / ln 3 = 2.19.
  EXPECT_FALSE(ComputeInverseDesign(Fig4Design(), AccuracySpec{10.0, 3.0}, 0).gamma_max);
}

TEST(InverseDesignTest, GammaMaxIsTwoWhenEveryGammaWorks) {
  // a = (0.001/2.25)/0.4 = 0.00111 <= e_v² = 0.25: a^(1/γ) <= a^(1/2) < e_v on (1, 2).
  auto d = ComputeInverseDesign(Fig4Design(), AccuracySpec{0.001, 0.5}, 0);
  ASSERT_TRUE(d.gamma_max.has_value());
  EXPECT_EQ(*d.gamma_max, 2.0);
  // e_v >= 1 with a < 1: a^(1/γ) < 1 <= e_v.
  d = ComputeInverseDesign(Fig4Design(), AccuracySpec{0.001, 2.0}, 0);
  ASSERT_TRUE(d.gamma_max.has_value());
  EXPECT_EQ(*d.gamma_max, 2.0);
  // a = 11.1 < e_v = 100: 11.1^(1/γ) < 11.1 < 100.
  d = ComputeInverseDesign(Fig4Design(), AccuracySpec{10.0, 100.0}, 0);
  ASSERT_TRUE(d.gamma_max.has_value());
  EXPECT_EQ(*d.gamma_max, 2.0);
}

TEST(InverseDesignTest, GammaMaxJustBelowTwo) {
  // Choose e_v so that the crossing γ* = ln a / ln e_v = 1.9: e_v = a^(1/1.9).
  const double a = (0.001 / 2.25) / 0.4;
  const auto d = ComputeInverseDesign(Fig4Design(), AccuracySpec{0.001, std::pow(a, 1.0 / 1.9)}, 0);
  ASSERT_TRUE(d.gamma_max.has_value());
  EXPECT_NEAR(*d.gamma_max, 1.9, 1e-12);
}

TEST(InverseDesignTest, GammaMinIsOneUnlessLooseSpecsMakeSmallGammaFail) {
  // The paper's specs: every γ down to 1 meets eq. (41), so the range is (1, 1.477].
  auto d = ComputeInverseDesign(Fig4Design(), kFig4Spec, 0);
  ASSERT_TRUE(d.gamma_min.has_value());
  EXPECT_EQ(*d.gamma_min, 1.0);
  // a = (10/2.25)/0.4 = 11.1 > 1 and e_v = 5: a^(1/γ) <= 5 ⇔ γ >= ln a / ln 5
  // = 1.4963…; every γ up to 2 works (11.1^(1/2) = 3.33 < 5).
  d = ComputeInverseDesign(Fig4Design(), AccuracySpec{10.0, 5.0}, 0);
  ASSERT_TRUE(d.gamma_min.has_value() && d.gamma_max.has_value());
  const double a = (10.0 / 2.25) / 0.4;
  ExpectRelNear(*d.gamma_min, std::log(a) / std::log(5.0), 1e-12);
  EXPECT_EQ(*d.gamma_max, 2.0);
  // At γ = gamma_min the velocity bound (41) is exactly the spec.
  ExpectRelNear(tsm::QdotErrorBound(d.delta_required, 0.5, *d.gamma_min, 0.1), 5.0, 1e-9);
  // No γ: both empty.
  d = ComputeInverseDesign(Fig4Design(), AccuracySpec{10.0, 3.0}, 0);
  EXPECT_FALSE(d.gamma_min.has_value());
  EXPECT_FALSE(d.gamma_max.has_value());
}

TEST(InverseDesignTest, RhoMaxEdgeCases) {
  // No disturbance: every ρ works, reported as 1 (open bound); k limits reduce to η.
  JointDesign j = Fig4Design();
  j.d_bar = 0.0;
  InverseDesign d = ComputeInverseDesign(j, kFig4Spec, 0);
  ASSERT_TRUE(d.rho_max.has_value());
  EXPECT_EQ(*d.rho_max, 1.0);
  EXPECT_EQ(d.k1_min, 1.0);
  EXPECT_EQ(d.k2_min, 1.0);
  // d̄/(k2 − η2) = 3/2.5 = 1.2 >= 1: (1.2)^(1/ρ) > 1 > Δ for every ρ: empty.
  j = Fig4Design();
  j.k2 = 3.5;
  EXPECT_FALSE(ComputeInverseDesign(j, kFig4Spec, 0).rho_max.has_value());
  // Huge k2: d̄/(k2 − η2) = 3e-7 < Δ, so even ρ → 1 meets Δ: 1.
  j = Fig4Design();
  j.k2 = 1e7 + 1.0;
  d = ComputeInverseDesign(j, kFig4Spec, 0);
  ASSERT_TRUE(d.rho_max.has_value());
  EXPECT_EQ(*d.rho_max, 1.0);
}

TEST(InverseDesignTest, InvalidSpecsThrow) {
  try {
    ComputeInverseDesign(Fig4Design(), AccuracySpec{0.0, 0.01}, 1);
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const tsm::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "q_error[1]");
    EXPECT_EQ(std::string(e.what()), "q_error[1]: 0 must be finite and > 0");
  }
  try {
    ComputeInverseDesign(Fig4Design(), AccuracySpec{0.001, -0.01}, 0);
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const tsm::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "qdot_error[0]");
    EXPECT_NE(std::string(e.what()).find("-0.01"), std::string::npos);
  }
  // An invalid design is rejected too (η3 >= β).
  JointDesign j = Fig4Design();
  j.eta3 = 0.6;
  try {
    ComputeInverseDesign(j, kFig4Spec, 0);
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const tsm::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "eta3[0]");
  }
}

}  // namespace
