// Tests for the non-singular terminal sliding surface, eq. (13):
// s = q̃ + β sig(q̃̇)^γ, 1 < γ < 2, and the equivalent term (1/(βγ)) sig(q̃̇)^(2−γ)
// of eq. (24) with the signed power of docs/paper.md misprint 1.
#include "tsm/control/sliding_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "support/expect_invalid.h"
#include "support/test_vectors.h"
#include "tsm/common/error.h"
#include "tsm/common/random.h"

namespace {

using tsm::SlidingSurface;
using tsm::Vec;

using tsm::test::Vec2;

// The paper's surface parameters (Section 5): β = 0.5, γ = 1.5.
SlidingSurface PaperSurface() { return SlidingSurface(Vec2(0.5, 0.5), Vec2(1.5, 1.5)); }

TEST(SlidingSurfaceTest, Eq13ExactValues) {
  // β = 0.5, γ = 1.5: sig(0.25)^1.5 = 0.125, sig(−4)^1.5 = −8 (exact in binary), so
  // s = [0.1 + 0.5·0.125, −0.2 + 0.5·(−8)] = [0.1625, −4.2].
  const SlidingSurface surface = PaperSurface();
  EXPECT_EQ(surface.dof(), 2);
  const Vec s = surface.s(Vec2(0.1, -0.2), Vec2(0.25, -4.0));
  EXPECT_NEAR(s(0), 0.1625, 1e-15);
  EXPECT_NEAR(s(1), -4.2, 1e-15);
}

TEST(SlidingSurfaceTest, Eq13PerJointGainsAtRandomPoints) {
  // s_i = e_i + β_i |ė_i|^γ_i sign(ė_i), written out with std::pow.
  const SlidingSurface surface(Vec2(0.5, 2.0), Vec2(1.2, 1.9));
  tsm::Rng rng(31);
  for (int k = 0; k < 200; ++k) {
    const Vec e = Vec2(rng.Uniform(-3, 3), rng.Uniform(-3, 3));
    const Vec edot = Vec2(rng.Uniform(-3, 3), rng.Uniform(-3, 3));
    const Vec s = surface.s(e, edot);
    const double beta[2] = {0.5, 2.0}, gamma[2] = {1.2, 1.9};
    for (int i = 0; i < 2; ++i) {
      const double mag = std::pow(std::fabs(edot(i)), gamma[i]);
      const double expected = e(i) + beta[i] * (edot(i) < 0 ? -mag : mag);
      EXPECT_NEAR(s(i), expected, 1e-14);
    }
  }
}

TEST(SlidingSurfaceTest, ZeroVelocityErrorGivesSEqualsE) {
  const SlidingSurface surface = PaperSurface();
  const Vec e = Vec2(3.0, -0.7);
  EXPECT_EQ(surface.s(e, Vec::Zero(2)), e);
}

TEST(SlidingSurfaceTest, EquivalentTermExactValues) {
  // 1/(βγ) = 1/0.75 = 4/3 and 2 − γ = 0.5: sig(0.25)^0.5 = 0.5, sig(−4)^0.5 = −2,
  // so the term is [2/3, −8/3]. The second entry is negative: signed power.
  const SlidingSurface surface = PaperSurface();
  const Vec eq = surface.EquivalentTerm(Vec2(0.25, -4.0));
  EXPECT_NEAR(eq(0), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(eq(1), -8.0 / 3.0, 1e-15);
  EXPECT_EQ(surface.EquivalentTerm(Vec::Zero(2)), Vec::Zero(2));
}

TEST(SlidingSurfaceTest, EquivalentTermIsOddInVelocityError) {
  // Misprint 1 of docs/paper.md: the term is sig(ė)^(2−γ)/(βγ), odd in ė. The printed
  // |ė|^(2−γ)/(βγ) is even and would fail both checks below for ė < 0.
  const SlidingSurface surface(Vec2(0.5, 1.3), Vec2(1.48, 1.1));
  tsm::Rng rng(32);
  for (int k = 0; k < 200; ++k) {
    const Vec edot = Vec2(rng.Uniform(-5, 5), rng.Uniform(-5, 5));
    const Vec plus = surface.EquivalentTerm(edot);
    const Vec minus = surface.EquivalentTerm(-edot);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(minus(i), -plus(i)) << "edot=" << edot(i);
      // Same sign as ė, magnitude |ė|^(2−γ)/(βγ).
      EXPECT_EQ(std::signbit(plus(i)), std::signbit(edot(i)));
    }
    EXPECT_NEAR(std::fabs(plus(0)), std::pow(std::fabs(edot(0)), 2.0 - 1.48) / (0.5 * 1.48), 1e-13);
    EXPECT_NEAR(std::fabs(plus(1)), std::pow(std::fabs(edot(1)), 2.0 - 1.1) / (1.3 * 1.1), 1e-13);
  }
}

TEST(SlidingSurfaceTest, EquivalentTermKeepsSConstantWithoutReaching) {
  // docs/paper.md derivation: ṡ = ė + βγ|ė|^(γ−1) ë, and ë = −(1/(βγ)) sig(ė)^(2−γ) gives
  // ṡ = ė − sign(ė)|ė| = 0. Check ṡ by a central difference along (ė, ë) for both
  // signs of ė; with the unsigned power ṡ = 2ė for ė < 0.
  const SlidingSurface surface(Vec2(0.5, 0.8), Vec2(1.5, 1.3));
  const double h = 1e-6;
  for (double v : {-2.0, -0.3, 0.3, 2.0}) {
    const Vec e = Vec2(0.4, -0.9);
    const Vec edot = Vec2(v, -v);
    const Vec eddot = -surface.EquivalentTerm(edot);
    const Vec sdot =
        (surface.s(e + h * edot, edot + h * eddot) - surface.s(e - h * edot, edot - h * eddot)) /
        (2.0 * h);
    EXPECT_LT(sdot.cwiseAbs().maxCoeff(), 1e-6) << "edot=" << edot.transpose();
  }
}

void ExpectInvalid(const Vec& beta, const Vec& gamma, const std::string& field,
                   const std::string& expected_what) {
  tsm::test::ExpectInvalid([&] { SlidingSurface surface(beta, gamma); }, field, expected_what);
}

TEST(SlidingSurfaceTest, InvalidGammaThrowsWithRange) {
  ExpectInvalid(Vec2(0.5, 0.5), Vec2(1.5, 2.3), "gamma[1]",
                "gamma[1]: 2.3 is outside the allowed range (1, 2)");
  ExpectInvalid(Vec2(0.5, 0.5), Vec2(1.0, 1.5), "gamma[0]",
                "gamma[0]: 1 is outside the allowed range (1, 2)");
  ExpectInvalid(Vec2(0.5, 0.5), Vec2(1.5, 2.0), "gamma[1]",
                "gamma[1]: 2 is outside the allowed range (1, 2)");
  ExpectInvalid(Vec2(0.5, 0.5), Vec2(0.5, 1.5), "gamma[0]",
                "gamma[0]: 0.5 is outside the allowed range (1, 2)");
  ExpectInvalid(Vec2(0.5, 0.5), Vec2(1.5, std::numeric_limits<double>::quiet_NaN()), "gamma[1]",
                "gamma[1]: NaN is outside the allowed range (1, 2)");
}

TEST(SlidingSurfaceTest, InvalidBetaThrows) {
  ExpectInvalid(Vec2(0.0, 0.5), Vec2(1.5, 1.5), "beta[0]", "beta[0]: 0 must be finite and > 0");
  ExpectInvalid(Vec2(0.5, -0.5), Vec2(1.5, 1.5), "beta[1]", "beta[1]: -0.5 must be finite and > 0");
  ExpectInvalid(Vec2(std::numeric_limits<double>::infinity(), 0.5), Vec2(1.5, 1.5), "beta[0]",
                "beta[0]: inf must be finite and > 0");
}

TEST(SlidingSurfaceTest, SizeMismatchThrows) {
  Vec three(3);
  three << 1.5, 1.5, 1.5;
  try {
    SlidingSurface surface(Vec2(0.5, 0.5), three);
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const tsm::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "gamma");
    EXPECT_NE(std::string(e.what()).find("expected 2 values"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("got 3"), std::string::npos) << e.what();
  }
}

TEST(SlidingSurfaceTest, Accessors) {
  const SlidingSurface surface(Vec2(0.5, 0.7), Vec2(1.5, 1.48));
  EXPECT_EQ(surface.beta(), Vec2(0.5, 0.7));
  EXPECT_EQ(surface.gamma(), Vec2(1.5, 1.48));
}

}  // namespace
