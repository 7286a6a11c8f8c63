// Tests for the paper's Section 5 plant (tsm/model/hong2002_two_link.h):
// M = diag(m1 + m2, m2), C = 0, G = g [0, m2 q2]ᵀ, m1 = 18.8, m2 = 13.2.
#include "tsm/model/hong2002_two_link.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "support/expect_invalid.h"
#include "support/random_spd.h"
#include "support/test_vectors.h"
#include "tsm/common/error.h"
#include "tsm/common/random.h"

namespace {

using tsm::Hong2002Parameters;
using tsm::Hong2002TwoLink;
using tsm::Mat;
using tsm::Rng;
using tsm::Vec;

using tsm::test::Vec2;

TEST(Hong2002TwoLinkTest, DefaultsAreThePapersMasses) {
  // Section 5: m1 = 18.8, m2 = 13.2; g = 9.8 per docs/paper.md ("a fair reading").
  const Hong2002TwoLink plant{Hong2002Parameters{}};
  EXPECT_EQ(plant.parameters().m1, 18.8);
  EXPECT_EQ(plant.parameters().m2, 13.2);
  EXPECT_EQ(plant.parameters().g, 9.8);
  EXPECT_EQ(plant.dof(), 2);
  EXPECT_EQ(plant.name(), "hong2002_two_link");
}

TEST(Hong2002TwoLinkTest, MatricesMatchSection5ClosedForms) {
  const Hong2002TwoLink plant{Hong2002Parameters{}};
  tsm::Rng rng(21);
  for (int k = 0; k < 100; ++k) {
    const Vec q = Vec2(rng.Uniform(-4, 4), rng.Uniform(-4, 4));
    const Vec qdot = Vec2(rng.Uniform(-5, 5), rng.Uniform(-5, 5));
    // M = diag(m1 + m2, m2) = diag(32, 13.2), independent of q.
    const Mat m = plant.M(q);
    EXPECT_NEAR(m(0, 0), 32.0, 1e-12);
    EXPECT_EQ(m(0, 1), 0.0);
    EXPECT_EQ(m(1, 0), 0.0);
    EXPECT_EQ(m(1, 1), 13.2);
    // C = 0.
    EXPECT_EQ(plant.CoriolisMatrix(q, qdot).value(), Mat::Zero(2, 2));
    EXPECT_EQ(plant.CoriolisTorque(q, qdot), Vec::Zero(2));
    // G = g [0, m2 q2].
    const Vec g = plant.G(q);
    EXPECT_EQ(g(0), 0.0);
    EXPECT_NEAR(g(1), 9.8 * 13.2 * q(1), 1e-12);
  }
}

TEST(Hong2002TwoLinkTest, GravityIsGradientOfPotentialEnergy) {
  // V = ½ g m2 q2², so ∂V/∂q = G; checked by central differences.
  const Hong2002TwoLink plant{Hong2002Parameters{}};
  tsm::Rng rng(22);
  const double h = 1e-5;
  for (int k = 0; k < 50; ++k) {
    const Vec q = Vec2(rng.Uniform(-4, 4), rng.Uniform(-4, 4));
    for (int i = 0; i < 2; ++i) {
      Vec dq = Vec::Zero(2);
      dq(i) = h;
      const double fd =
          (plant.PotentialEnergy(q + dq).value() - plant.PotentialEnergy(q - dq).value()) / (2 * h);
      EXPECT_NEAR(plant.G(q)(i), fd, 1e-7);
    }
    EXPECT_NEAR(plant.PotentialEnergy(q).value(), 0.5 * 9.8 * 13.2 * q(1) * q(1), 1e-10);
  }
}

TEST(Hong2002TwoLinkTest, ForwardDynamicsClosedForm) {
  // q̈ = M⁻¹ (τ − G): q̈1 = τ1 / (m1 + m2), q̈2 = (τ2 − g m2 q2) / m2.
  const Hong2002TwoLink plant{Hong2002Parameters{}};
  const Vec q = Vec2(3.0, 3.0), qdot = Vec2(0.5, -1.0), tau = Vec2(-1900.0, 250.0);
  const Vec qddot = plant.ForwardDynamics(q, qdot, tau);
  EXPECT_NEAR(qddot(0), -1900.0 / 32.0, 1e-12);
  EXPECT_NEAR(qddot(1), (250.0 - 9.8 * 13.2 * 3.0) / 13.2, 1e-12);
  EXPECT_NEAR(plant.KineticEnergy(q, qdot), 0.5 * (32.0 * 0.25 + 13.2 * 1.0), 1e-12);
}

TEST(Hong2002TwoLinkTest, ClosedFormForwardDynamicsIsTheGenericOne) {
  // The override (τ − G) / diag(M) against the generic M⁻¹(τ − C q̇ − G) by
  // Eigen's LLT, which divides by √m twice: equal to a few ulps; inputs span
  // decades, signs and ±0.
  const Hong2002TwoLink plant(Hong2002Parameters{18.8 * 1.07, 13.2 * 0.93, 9.8});
  Rng rng(5);
  const std::unique_ptr<tsm::ManipulatorData> data = plant.CreateData();
  const auto value = [&] {
    const double u = rng.Uniform();
    if (u < 0.05) return 0.0;
    if (u < 0.1) return -0.0;
    return rng.Uniform(-1.0, 1.0) * std::pow(10.0, rng.Uniform(-6, 4));
  };
  for (int k = 0; k < 10000; ++k) {
    const Vec q = Vec2(value(), value()), qdot = Vec2(value(), value());
    const Vec tau = Vec2(value(), value());
    const Vec a = plant.ForwardDynamics(q, qdot, tau, *data);
    const Vec b = tsm::test::LltSolve(plant.M(q), tau - plant.CoriolisTorque(q, qdot) - plant.G(q));
    for (int i = 0; i < 2; ++i) {
      ASSERT_NEAR(a(i), b(i), 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(b(i)))
          << "q " << q.transpose() << " tau " << tau.transpose();
    }
    ASSERT_TRUE(tsm::test::SameBits(a, plant.ForwardDynamics(q, qdot, tau)));
  }
}

TEST(Hong2002TwoLinkTest, ForwardDynamicsPropagatesNonFiniteTorques) {
  // An infinite or NaN torque gives a non-finite q̈ on its joint (so that the
  // simulator's health check ends the run), and leaves the other joint alone.
  const Hong2002TwoLink plant{Hong2002Parameters{}};
  const std::unique_ptr<tsm::ManipulatorData> data = plant.CreateData();
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> values = {0.0, -0.0, 1.5, -2.25, 1e-310, 1e308, inf, -inf, nan};
  const Vec q = Vec2(0.0, 0.0), qdot = Vec2(0.0, 0.0);  // G(0) = 0: q̈ = τ / diag(M)
  for (double b0 : values) {
    for (double b1 : values) {
      const Vec qddot = plant.ForwardDynamics(q, qdot, Vec2(b0, b1), *data);
      EXPECT_EQ(std::isfinite(qddot(0)), std::isfinite(b0)) << b0 << " " << b1;
      EXPECT_EQ(std::isfinite(qddot(1)), std::isfinite(b1)) << b0 << " " << b1;
    }
  }
}

TEST(Hong2002TwoLinkTest, WithScaledLinksScalesEachMass) {
  const Hong2002TwoLink plant{Hong2002Parameters{}};
  const auto scaled = plant.WithScaledLinks(Vec2(2.0, 0.5));
  ASSERT_NE(scaled, nullptr);
  EXPECT_EQ(scaled->name(), "hong2002_two_link");
  const Vec q = Vec2(0.4, -1.5);
  // m1' = 37.6, m2' = 6.6: M = diag(44.2, 6.6), G2 = g m2' q2.
  const Mat m = scaled->M(q);
  EXPECT_NEAR(m(0, 0), 44.2, 1e-12);
  EXPECT_NEAR(m(1, 1), 6.6, 1e-12);
  EXPECT_EQ(m(0, 1), 0.0);
  EXPECT_NEAR(scaled->G(q)(1), 9.8 * 6.6 * -1.5, 1e-12);
  // The concrete type keeps g and reports the scaled masses.
  const auto* concrete = dynamic_cast<const Hong2002TwoLink*>(scaled.get());
  ASSERT_NE(concrete, nullptr);
  EXPECT_NEAR(concrete->parameters().m1, 37.6, 1e-12);
  EXPECT_NEAR(concrete->parameters().m2, 6.6, 1e-12);
  EXPECT_EQ(concrete->parameters().g, 9.8);
  // The original is unchanged.
  EXPECT_NEAR(plant.M(q)(0, 0), 32.0, 1e-12);
  EXPECT_EQ(plant.parameters().m2, 13.2);
}

TEST(Hong2002TwoLinkTest, WithScaledLinksRejectsNonPositiveFactor) {
  const Hong2002TwoLink plant{Hong2002Parameters{}};
  try {
    plant.WithScaledLinks(Vec2(0.0, 1.0));
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const tsm::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "m1");
  }
  EXPECT_THROW(plant.WithScaledLinks(Vec2(1.0, -2.0)), tsm::InvalidArgument);
}

void ExpectInvalid(const Hong2002Parameters& p, const std::string& field,
                   const std::string& value_text) {
  tsm::test::ExpectInvalid([&] { Hong2002TwoLink plant(p); }, field, value_text,
                           tsm::test::Message::kStartsWithFieldHas);
}

TEST(Hong2002TwoLinkTest, InvalidParametersThrowNamingFieldAndValue) {
  ExpectInvalid({0.0, 13.2, 9.8}, "m1", "0");
  ExpectInvalid({-18.8, 13.2, 9.8}, "m1", "-18.8");
  ExpectInvalid({18.8, -13.2, 9.8}, "m2", "-13.2");
  ExpectInvalid({18.8, 13.2, -9.8}, "g", "-9.8");
  ExpectInvalid({std::numeric_limits<double>::quiet_NaN(), 13.2, 9.8}, "m1", "NaN");
  ExpectInvalid({18.8, std::numeric_limits<double>::infinity(), 9.8}, "m2", "inf");
}

TEST(Hong2002TwoLinkTest, ZeroGravityAccepted) {
  const Hong2002TwoLink plant{Hong2002Parameters{18.8, 13.2, 0.0}};
  EXPECT_EQ(plant.G(Vec2(1.0, 2.0)), Vec::Zero(2));
}

}  // namespace
