// Tests for the three reaching terms r(s) (tsm/control/reaching_laws/):
// discontinuous k sign(s) (eqs. 16, 43), boundary layer k sat(s/ε) (eq. 44),
// continuous k1 s + k2 sig(s)^ρ (eqs. 17, 24, 45).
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

namespace {

using tsm::BoundaryLayerReaching;
using tsm::ContinuousGains;
using tsm::ContinuousReaching;
using tsm::DiscontinuousReaching;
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

// ---------------------------------------------------------------- common properties

TEST(ReachingLawPropertiesTest, OddAndPointingTowardsTheSurface) {
  // Every law satisfies r(−s) = −r(s) and s r(s) > 0 for s ≠ 0, so ṡ ∝ −r(s) drives
  // s towards 0 (reaching conditions (15)/(17)); Evaluate applies r joint by joint.
  std::vector<std::shared_ptr<const tsm::ReachingLaw>> laws = {
      std::make_shared<DiscontinuousReaching>(Vec2(10.0, 4.0)),
      std::make_shared<BoundaryLayerReaching>(Vec2(10.0, 4.0), Vec2(1.0, 0.2)),
      std::make_shared<ContinuousReaching>(
          ContinuousGains{Vec2(10.0, 16.0), Vec2(30.0, 16.0), Vec2(0.2, 0.5)})};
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
