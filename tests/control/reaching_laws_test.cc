// Tests for the three reaching terms r(s) (tsm/control/reaching_laws/):
// discontinuous k sign(s) (eqs. 16, 43), boundary layer k sat(s/ε) (eq. 44),
// continuous k1 s + k2 sig(s)^ρ (eqs. 17, 24, 45), and the double power
// k1 sig(s)^α + k2 sig(s)^ρ (reaching_laws/double_power.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "support/expect_invalid.h"
#include "support/test_vectors.h"
#include "tsm/common/error.h"
#include "tsm/common/random.h"
#include "tsm/control/reaching_laws/boundary_layer.h"
#include "tsm/control/reaching_laws/continuous.h"
#include "tsm/control/reaching_laws/discontinuous.h"
#include "tsm/control/reaching_laws/double_power.h"

namespace {

using tsm::BoundaryLayerReaching;
using tsm::ContinuousGains;
using tsm::ContinuousReaching;
using tsm::DiscontinuousReaching;
using tsm::DoublePowerGains;
using tsm::DoublePowerReaching;
using tsm::Vec;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using tsm::test::Vec2;

using tsm::test::ExpectInvalid;

// ---------------------------------------------------------------- discontinuous

TEST(DiscontinuousReachingTest, KTimesSign) {
  // Fig. 1 gains k = 10 (joint 0); joint 1 uses 4 to check per-joint gains.
  const DiscontinuousReaching law(Vec2(10.0, 4.0));
  EXPECT_EQ(law.name(), "discontinuous_tsm");
  EXPECT_EQ(law.dof(), 2);
  EXPECT_EQ(law.r(0, 0.3), 10.0);
  EXPECT_EQ(law.r(0, 1e-300), 10.0);
  EXPECT_EQ(law.r(0, -1e-12), -10.0);
  EXPECT_EQ(law.r(0, 0.0), 0.0);  // sign(0) = 0
  EXPECT_EQ(law.r(1, -7.0), -4.0);
  EXPECT_EQ(law.Evaluate(Vec2(-2.0, 2.0)), Vec2(-10.0, 4.0));
  EXPECT_EQ(law.k(), Vec2(10.0, 4.0));
}

TEST(DiscontinuousReachingTest, InvalidGainThrows) {
  ExpectInvalid([] { DiscontinuousReaching(Vec2(0.0, 1.0)); }, "k[0]",
                "k[0]: 0 must be finite and > 0");
  ExpectInvalid([] { DiscontinuousReaching(Vec2(1.0, -10.0)); }, "k[1]",
                "k[1]: -10 must be finite and > 0");
  ExpectInvalid([] { DiscontinuousReaching(Vec2(kNaN, 1.0)); }, "k[0]",
                "k[0]: NaN must be finite and > 0");
  ExpectInvalid([] { DiscontinuousReaching(Vec2(1.0, kInf)); }, "k[1]",
                "k[1]: inf must be finite and > 0");
}

// ---------------------------------------------------------------- boundary layer

TEST(BoundaryLayerReachingTest, KTimesSaturation) {
  // Fig. 2: k = 10, ε = 1 on joint 0; joint 1: k = 4, ε = 0.2.
  const BoundaryLayerReaching law(Vec2(10.0, 4.0), Vec2(1.0, 0.2));
  EXPECT_EQ(law.name(), "boundary_layer_tsm");
  EXPECT_EQ(law.dof(), 2);
  EXPECT_EQ(law.r(0, 0.5), 5.0);  // linear inside: k s/ε
  EXPECT_EQ(law.r(0, -0.25), -2.5);
  EXPECT_EQ(law.r(0, 1.0), 10.0);  // edge of the layer
  EXPECT_EQ(law.r(0, 2.0), 10.0);  // saturated outside
  EXPECT_EQ(law.r(0, -3.0), -10.0);
  EXPECT_EQ(law.r(0, 0.0), 0.0);
  EXPECT_NEAR(law.r(1, 0.1), 2.0, 1e-15);  // 4 · 0.1/0.2
  EXPECT_EQ(law.r(1, 0.5), 4.0);
  EXPECT_EQ(law.k(), Vec2(10.0, 4.0));
  EXPECT_EQ(law.epsilon(), Vec2(1.0, 0.2));
}

TEST(BoundaryLayerReachingTest, ContinuousAcrossLayerEdge) {
  const BoundaryLayerReaching law(Vec2(10.0, 4.0), Vec2(1.0, 0.2));
  for (int i = 0; i < 2; ++i) {
    const double eps = law.epsilon()(i), k = law.k()(i);
    EXPECT_NEAR(law.r(i, eps * (1 - 1e-9)), k, 1e-7);
    EXPECT_NEAR(law.r(i, -eps * (1 - 1e-9)), -k, 1e-7);
  }
}

TEST(BoundaryLayerReachingTest, InvalidArgumentsThrow) {
  ExpectInvalid([] { BoundaryLayerReaching(Vec2(0.0, 1.0), Vec2(1.0, 1.0)); }, "k[0]",
                "k[0]: 0 must be finite and > 0");
  ExpectInvalid([] { BoundaryLayerReaching(Vec2(1.0, 1.0), Vec2(1.0, -0.5)); }, "epsilon[1]",
                "epsilon[1]: -0.5 must be finite and > 0");
  ExpectInvalid([] { BoundaryLayerReaching(Vec2(1.0, 1.0), Vec2(0.0, 1.0)); }, "epsilon[0]",
                "epsilon[0]: 0 must be finite and > 0");
  Vec three(3);
  three << 1.0, 1.0, 1.0;
  try {
    BoundaryLayerReaching law(Vec2(1.0, 1.0), three);
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const tsm::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "epsilon");
    EXPECT_NE(std::string(e.what()).find("expected 2 values, got 3"), std::string::npos);
  }
}

// ---------------------------------------------------------------- continuous

ContinuousReaching Fig3Law() {
  // Fig. 3 gains k1 = 10, k2 = 30, ρ = 0.2 on joint 0; joint 1: k1 = 16, k2 = 16, ρ = 0.5.
  return ContinuousReaching(ContinuousGains{Vec2(10.0, 16.0), Vec2(30.0, 16.0), Vec2(0.2, 0.5)});
}

TEST(ContinuousReachingTest, LinearPlusFractionalPower) {
  const ContinuousReaching law = Fig3Law();
  EXPECT_EQ(law.name(), "continuous_tsm");
  EXPECT_EQ(law.dof(), 2);
  // s = 1/32: (1/32)^0.2 = 1/2, so r = 10/32 + 30/2 = 15.3125 (exact).
  EXPECT_NEAR(law.r(0, 1.0 / 32.0), 15.3125, 1e-14);
  EXPECT_NEAR(law.r(0, -1.0 / 32.0), -15.3125, 1e-14);
  // s = 4, ρ = 0.5: r = 16·4 + 16·2 = 96.
  EXPECT_NEAR(law.r(1, 4.0), 96.0, 1e-13);
  EXPECT_NEAR(law.r(1, -4.0), -96.0, 1e-13);
  EXPECT_EQ(law.r(0, 0.0), 0.0);
  // Random points against k1 s + k2 |s|^ρ sign(s) written out.
  tsm::Rng rng(41);
  for (int k = 0; k < 100; ++k) {
    const double s = rng.Uniform(-3, 3);
    const double mag = std::pow(std::fabs(s), 0.2);
    EXPECT_NEAR(law.r(0, s), 10.0 * s + 30.0 * (s < 0 ? -mag : mag), 1e-13);
  }
  EXPECT_EQ(law.gains().k2, Vec2(30.0, 16.0));
}

TEST(ContinuousReachingTest, DominatedByFractionalTermNearZero) {
  // For |s| << 1 the sig(s)^ρ term dominates the linear one (Remark 6): r/s grows
  // without bound as s → 0, like k2 |s|^(ρ−1).
  const ContinuousReaching law = Fig3Law();
  const double s = 1e-10;
  EXPECT_NEAR(law.r(0, s) / s, 10.0 + 30.0 * std::pow(s, 0.2 - 1.0),
              1e-6 * 30.0 * std::pow(s, -0.8));
  EXPECT_GT(law.r(0, s) / s, 1e7);
}

TEST(ContinuousReachingTest, InvalidGainsThrowWithRange) {
  auto make = [](double k1, double k2, double rho) {
    return ContinuousReaching(ContinuousGains{Vec2(10.0, k1), Vec2(30.0, k2), Vec2(0.2, rho)});
  };
  ExpectInvalid([&] { make(0.0, 16.0, 0.2); }, "k1[1]", "k1[1]: 0 must be finite and > 0");
  ExpectInvalid([&] { make(16.0, -3.0, 0.2); }, "k2[1]", "k2[1]: -3 must be finite and > 0");
  ExpectInvalid([&] { make(16.0, 16.0, 1.0); }, "rho[1]",
                "rho[1]: 1 is outside the allowed range (0, 1)");
  ExpectInvalid([&] { make(16.0, 16.0, 0.0); }, "rho[1]",
                "rho[1]: 0 is outside the allowed range (0, 1)");
  ExpectInvalid([&] { make(16.0, 16.0, 1.2); }, "rho[1]",
                "rho[1]: 1.2 is outside the allowed range (0, 1)");
  ExpectInvalid([&] { make(16.0, 16.0, kNaN); }, "rho[1]",
                "rho[1]: NaN is outside the allowed range (0, 1)");
}

TEST(ContinuousReachingTest, SizeMismatchThrows) {
  Vec three(3);
  three << 1.0, 1.0, 1.0;
  EXPECT_THROW(ContinuousReaching(ContinuousGains{Vec2(1, 1), three, Vec2(0.5, 0.5)}),
               tsm::InvalidArgument);
  try {
    ContinuousReaching law(ContinuousGains{Vec2(1, 1), Vec2(1, 1), three});
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const tsm::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "k2/rho");
  }
}

// ---------------------------------------------------------------- double power

DoublePowerReaching TestDoublePower() {
  // Joint 0: k1 = 10, α = 1.2, k2 = 30, ρ = 0.2 (powers of 32 are exact);
  // joint 1: k1 = 2, α = 2, k2 = 4, ρ = 0.5.
  return DoublePowerReaching(
      DoublePowerGains{Vec2(10.0, 2.0), Vec2(1.2, 2.0), Vec2(30.0, 4.0), Vec2(0.2, 0.5)});
}

TEST(DoublePowerReachingTest, TwoSignedPowers) {
  const DoublePowerReaching law = TestDoublePower();
  EXPECT_EQ(law.name(), "double_power_tsm");
  EXPECT_EQ(law.dof(), 2);
  // Closed forms: 32^1.2 = 64, 32^0.2 = 2, so r(32) = 10·64 + 30·2 = 700;
  // (1/32)^1.2 = 1/64, (1/32)^0.2 = 1/2, so r(1/32) = 10/64 + 15 = 15.15625.
  EXPECT_NEAR(law.r(0, 32.0), 700.0, 1e-12);
  EXPECT_NEAR(law.r(0, -32.0), -700.0, 1e-12);
  EXPECT_NEAR(law.r(0, 1.0 / 32.0), 15.15625, 1e-13);
  // Joint 1: r(4) = 2·16 + 4·2 = 40, r(1/4) = 2/16 + 4/2 = 2.125.
  EXPECT_NEAR(law.r(1, 4.0), 40.0, 1e-13);
  EXPECT_NEAR(law.r(1, -0.25), -2.125, 1e-14);
  EXPECT_EQ(law.r(0, 0.0), 0.0);
  // Random points against k1 |s|^α sign(s) + k2 |s|^ρ sign(s) written out.
  tsm::Rng rng(43);
  for (int k = 0; k < 100; ++k) {
    const double s = rng.Uniform(-50, 50), sign = s < 0 ? -1.0 : 1.0;
    const double expected =
        sign * (10.0 * std::pow(std::fabs(s), 1.2) + 30.0 * std::pow(std::fabs(s), 0.2));
    EXPECT_NEAR(law.r(0, s), expected, 1e-13 * std::fabs(expected));
  }
  EXPECT_EQ(law.gains().alpha, Vec2(1.2, 2.0));
}

TEST(DoublePowerReachingTest, OutgrowsTheLinearTermFarFromTheSurface) {
  // Against (45) with the same k1, k2, ρ: larger for |s| > 1, smaller for |s| < 1.
  const DoublePowerReaching fast = TestDoublePower();
  const ContinuousReaching linear(
      ContinuousGains{Vec2(10.0, 2.0), Vec2(30.0, 4.0), Vec2(0.2, 0.5)});
  for (double s : {1.5, 10.0, 1e3}) {
    EXPECT_GT(fast.r(0, s), linear.r(0, s)) << s;
    EXPECT_GT(fast.r(1, s), linear.r(1, s)) << s;
  }
  for (double s : {0.5, 1e-3}) EXPECT_LT(fast.r(0, s), linear.r(0, s)) << s;
  EXPECT_NEAR(fast.r(0, 1.0), linear.r(0, 1.0), 1e-13);  // equal at |s| = 1
}

// Time for ṡ = −r_i(s) to go from s0 to 0: ∫_0^s0 ds / r_i(s), by Simpson's
// rule in u = ln s from 1e-12 (below it, ds/r ≤ ds/(k2 s^ρ) adds less than
// (1e-12)^(1−ρ)/(k2 (1−ρ))).
double IdealReachingTime(const DoublePowerReaching& law, int i, double s0) {
  const int n = 20000;  // even
  const double a = std::log(1e-12), h = (std::log(s0) - a) / n;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double s = std::exp(a + k * h);
    sum += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * s / law.r(i, s);
  }
  return sum * h / 3.0;
}

TEST(DoublePowerReachingTest, IdealReachingTimeIsBoundedFromAnyStart) {
  const DoublePowerReaching law = TestDoublePower();
  // Joint 1 (k1 = 2, α = 2, k2 = 4, ρ = 1/2): with s = x², ∫_0^∞ ds/(2s² + 4√s)
  // = ∫_0^∞ dx/(x³ + 2) = (2π/(3√3)) 2^(−2/3) (closed form), against the
  // bound 1/(k1 (α − 1)) + 1/(k2 (1 − ρ)) = 1/2 + 1/2.
  const double from_infinity = 2.0 * M_PI / (3.0 * std::sqrt(3.0)) * std::pow(2.0, -2.0 / 3.0);
  EXPECT_NEAR(law.ReachingTimeBound(1), 1.0, 1e-15);
  // The quadrature covers s in [1e-12, 1e6], i.e. x in [1e-6, 1e3]; the parts
  // left out are ∫_0^1e-6 dx/(x³ + 2) ≈ 1e-6/2 and ∫_1e3^∞ dx/(x³ + 2) ≈ 1/(2·1e6).
  EXPECT_NEAR(IdealReachingTime(law, 1, 1e6), from_infinity - 1e-6, 1e-9);
  EXPECT_LT(from_infinity, law.ReachingTimeBound(1));
  // Joint 0: the time grows with s0 but never passes the bound (fixed time).
  const double bound = law.ReachingTimeBound(0);
  EXPECT_NEAR(bound, 1.0 / (10.0 * 0.2) + 1.0 / (30.0 * 0.8), 1e-15);
  double previous = 0.0;
  for (double s0 : {0.5, 10.0, 1e3, 1e6, 1e12}) {
    const double t = IdealReachingTime(law, 0, s0);
    EXPECT_LT(t, bound) << s0;
    EXPECT_GT(t, previous) << s0;
    previous = t;
  }
}

TEST(DoublePowerReachingTest, InvalidGainsThrowWithRange) {
  auto make = [](double k1, double alpha, double k2, double rho) {
    return DoublePowerReaching(
        DoublePowerGains{Vec2(10.0, k1), Vec2(1.2, alpha), Vec2(30.0, k2), Vec2(0.2, rho)});
  };
  ExpectInvalid([&] { make(0.0, 1.5, 16.0, 0.2); }, "k1[1]", "k1[1]: 0 must be finite and > 0");
  ExpectInvalid([&] { make(16.0, 1.0, 16.0, 0.2); }, "alpha[1]",
                "alpha[1]: 1 must be finite and > 1");
  ExpectInvalid([&] { make(16.0, 0.5, 16.0, 0.2); }, "alpha[1]",
                "alpha[1]: 0.5 must be finite and > 1");
  ExpectInvalid([&] { make(16.0, kInf, 16.0, 0.2); }, "alpha[1]",
                "alpha[1]: inf must be finite and > 1");
  ExpectInvalid([&] { make(16.0, 1.5, -3.0, 0.2); }, "k2[1]", "k2[1]: -3 must be finite and > 0");
  ExpectInvalid([&] { make(16.0, 1.5, 16.0, 1.0); }, "rho[1]",
                "rho[1]: 1 is outside the allowed range (0, 1)");
  ExpectInvalid([&] { make(16.0, 1.5, 16.0, kNaN); }, "rho[1]",
                "rho[1]: NaN is outside the allowed range (0, 1)");
  Vec three(3);
  three << 1.5, 1.5, 1.5;
  ExpectInvalid(
      [&] {
        DoublePowerReaching(DoublePowerGains{Vec2(1, 1), three, Vec2(1, 1), Vec2(0.5, 0.5)});
      },
      "alpha/k2/rho", "alpha/k2/rho: expected 2 values per gain");
}

// ---------------------------------------------------------------- common properties

TEST(ReachingLawPropertiesTest, OddAndPointingTowardsTheSurface) {
  // Every law satisfies r(−s) = −r(s) and s r(s) > 0 for s ≠ 0, so ṡ ∝ −r(s) drives
  // s towards 0 (reaching conditions (15)/(17)); Evaluate applies r joint by joint.
  std::vector<std::shared_ptr<const tsm::ReachingLaw>> laws = {
      std::make_shared<DiscontinuousReaching>(Vec2(10.0, 4.0)),
      std::make_shared<BoundaryLayerReaching>(Vec2(10.0, 4.0), Vec2(1.0, 0.2)),
      std::make_shared<ContinuousReaching>(
          ContinuousGains{Vec2(10.0, 16.0), Vec2(30.0, 16.0), Vec2(0.2, 0.5)}),
      std::make_shared<DoublePowerReaching>(TestDoublePower())};
  tsm::Rng rng(42);
  for (const auto& law : laws) {
    for (int k = 0; k < 100; ++k) {
      const Vec s = Vec2(rng.Uniform(-3, 3), rng.Uniform(-3, 3));
      const Vec r = law->Evaluate(s);
      const Vec r_neg = law->Evaluate(-s);
      for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(r(i), law->r(i, s(i))) << law->name();
        EXPECT_EQ(r_neg(i), -r(i)) << law->name();
        EXPECT_GT(s(i) * r(i), 0.0) << law->name() << " s=" << s(i);
      }
    }
    EXPECT_EQ(law->Evaluate(Vec::Zero(2)), Vec::Zero(2)) << law->name();
  }
}

}  // namespace
