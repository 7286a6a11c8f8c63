// Tests for the planar two-link arm (tsm/model/planar_2r.h).
//
// Reference values come from independent computations done here: central
// finite differences, an RK4 integration of the free motion, and M, V built
// from the link kinematics (M = Σ m_i J_viᵀ J_vi + I_i J_ωiᵀ J_ωi,
// V = Σ m_i g y_ci; Spong, Hutchinson & Vidyasagar, §7.4).
#include "tsm/model/planar_2r.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "support/expect_invalid.h"
#include "support/test_vectors.h"
#include "tsm/common/error.h"
#include "tsm/common/random.h"

namespace {

using tsm::Mat;
using tsm::Planar2R;
using tsm::Planar2RParameters;
using tsm::Vec;

using tsm::test::Vec2;

// A random configuration: angles anywhere on the circle, velocities of a few rad/s.
void RandomState(tsm::Rng& rng, Vec& q, Vec& qdot) {
  q = Vec2(rng.Uniform(-M_PI, M_PI), rng.Uniform(-M_PI, M_PI));
  qdot = Vec2(rng.Uniform(-3.0, 3.0), rng.Uniform(-3.0, 3.0));
}

// Inertia matrix from the link Jacobians of the centres of mass (independent
// of the closed form in planar_2r.cc).
Mat InertiaFromJacobians(const Planar2RParameters& p, const Vec& q) {
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
  const double s12 = std::sin(q(0) + q(1)), c12 = std::cos(q(0) + q(1));
  Mat jv1(2, 2), jv2(2, 2);
  jv1 << -p.lc1 * s1, 0.0, p.lc1 * c1, 0.0;
  jv2 << -p.l1 * s1 - p.lc2 * s12, -p.lc2 * s12, p.l1 * c1 + p.lc2 * c12, p.lc2 * c12;
  Eigen::RowVector2d jw1(1.0, 0.0), jw2(1.0, 1.0);
  Mat m = p.m1 * jv1.transpose() * jv1 + p.m2 * jv2.transpose() * jv2;
  m += p.I1 * jw1.transpose() * jw1 + p.I2 * jw2.transpose() * jw2;
  return m;
}

// Potential energy m1 g y_c1 + m2 g y_c2 with y measured upwards.
double PotentialFromHeights(const Planar2RParameters& p, const Vec& q) {
  const double y1 = p.lc1 * std::sin(q(0));
  const double y2 = p.l1 * std::sin(q(0)) + p.lc2 * std::sin(q(0) + q(1));
  return p.m1 * p.g * y1 + p.m2 * p.g * y2;
}

TEST(Planar2RTest, NameAndDof) {
  const Planar2R arm{Planar2RParameters{}};
  EXPECT_EQ(arm.dof(), 2);
  EXPECT_EQ(arm.name(), "planar_2r");
}

TEST(Planar2RTest, InertiaMatchesJacobianConstruction) {
  const Planar2RParameters p;
  const Planar2R arm(p);
  tsm::Rng rng(11);
  for (int k = 0; k < 50; ++k) {
    Vec q, qdot;
    RandomState(rng, q, qdot);
    const Mat expected = InertiaFromJacobians(p, q);
    const Mat m = arm.M(q);
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR(m(i, j), expected(i, j), 1e-12) << "q=" << q.transpose();
    }
  }
}

TEST(Planar2RTest, InertiaAtStretchedConfiguration) {
  // q2 = 0 (arm stretched), default parameters, by hand:
  // m11 = m1 lc1² + I1 + m2 (l1 + lc2)² + I2 = 2.5 + 0.83 + 11.76 + 0.32 = 15.41
  // m12 = m2 (lc2² + l1 lc2) + I2 = 3.36 + 0.32 = 3.68,  m22 = m2 lc2² + I2 = 1.28.
  const Planar2R arm{Planar2RParameters{}};
  const Mat m = arm.M(Vec2(0.4, 0.0));
  EXPECT_NEAR(m(0, 0), 15.41, 1e-12);
  EXPECT_NEAR(m(0, 1), 3.68, 1e-12);
  EXPECT_NEAR(m(1, 0), 3.68, 1e-12);
  EXPECT_NEAR(m(1, 1), 1.28, 1e-12);
}

TEST(Planar2RTest, InertiaSymmetricPositiveDefinite) {
  const Planar2R arm{Planar2RParameters{}};
  tsm::Rng rng(12);
  for (int k = 0; k < 500; ++k) {
    Vec q, qdot;
    RandomState(rng, q, qdot);
    const Mat m = arm.M(q);
    EXPECT_EQ(m(0, 1), m(1, 0)) << "q=" << q.transpose();
    const Eigen::SelfAdjointEigenSolver<Mat> eig(m);
    ASSERT_EQ(eig.info(), Eigen::Success);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "q=" << q.transpose();
    // The quadratic form is positive for a random non-zero vector as well.
    EXPECT_GT(qdot.dot(m * qdot), 0.0);
  }
}

TEST(Planar2RTest, MdotMinusTwoCIsSkewSymmetric) {
  // Ṁ = dM/dt along q̇, by central finite differences: (M(q + h q̇) − M(q − h q̇)) / 2h.
  const Planar2R arm{Planar2RParameters{}};
  tsm::Rng rng(13);
  const double h = 1e-6;
  for (int k = 0; k < 50; ++k) {
    Vec q, qdot;
    RandomState(rng, q, qdot);
    const Mat mdot = (arm.M(q + h * qdot) - arm.M(q - h * qdot)) / (2.0 * h);
    const Mat n = mdot - 2.0 * arm.CoriolisMatrix(q, qdot).value();
    const Mat sym = n + n.transpose();
    EXPECT_LT(sym.cwiseAbs().maxCoeff(), 1e-7)
        << "q=" << q.transpose() << " qdot=" << qdot.transpose();
    // Skew-symmetry implies xᵀ (Ṁ − 2C) x = 0 for every x.
    EXPECT_NEAR(qdot.dot(n * qdot), 0.0, 1e-7);
  }
}

TEST(Planar2RTest, CoriolisTorqueMatchesLagrangian) {
  // Euler–Lagrange: C(q, q̇) q̇ = Ṁ q̇ − ½ ∂(q̇ᵀ M(q) q̇)/∂q, both by central differences.
  const Planar2R arm{Planar2RParameters{}};
  tsm::Rng rng(14);
  const double h = 1e-6;
  for (int k = 0; k < 50; ++k) {
    Vec q, qdot;
    RandomState(rng, q, qdot);
    const Mat mdot = (arm.M(q + h * qdot) - arm.M(q - h * qdot)) / (2.0 * h);
    Vec grad(2);
    for (int i = 0; i < 2; ++i) {
      Vec dq = Vec::Zero(2);
      dq(i) = h;
      grad(i) = 0.5 * (qdot.dot(arm.M(q + dq) * qdot) - qdot.dot(arm.M(q - dq) * qdot)) / (2.0 * h);
    }
    const Vec expected = mdot * qdot - grad;
    const Vec c_qdot = arm.CoriolisTorque(q, qdot);
    EXPECT_LT((c_qdot - expected).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((arm.CoriolisMatrix(q, qdot).value() * qdot - c_qdot).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Planar2RTest, PotentialEnergyMatchesLinkHeights) {
  const Planar2RParameters p;
  const Planar2R arm(p);
  tsm::Rng rng(15);
  for (int k = 0; k < 50; ++k) {
    Vec q, qdot;
    RandomState(rng, q, qdot);
    EXPECT_NEAR(arm.PotentialEnergy(q).value(), PotentialFromHeights(p, q), 1e-11);
  }
}

TEST(Planar2RTest, GravityIsGradientOfPotentialEnergy) {
  // G_i = ∂V/∂q_i, by central finite differences (error O(h²) ≈ 1e-10 here).
  const Planar2R arm{Planar2RParameters{}};
  tsm::Rng rng(16);
  const double h = 1e-5;
  for (int k = 0; k < 100; ++k) {
    Vec q, qdot;
    RandomState(rng, q, qdot);
    const Vec g = arm.G(q);
    for (int i = 0; i < 2; ++i) {
      Vec dq = Vec::Zero(2);
      dq(i) = h;
      const double fd =
          (arm.PotentialEnergy(q + dq).value() - arm.PotentialEnergy(q - dq).value()) / (2.0 * h);
      EXPECT_NEAR(g(i), fd, 1e-7) << "i=" << i << " q=" << q.transpose();
    }
  }
}

TEST(Planar2RTest, GravityAtHorizontalStretchedPose) {
  // q = 0: both links horizontal, full lever arms (closed form of ∂V/∂q at q = 0):
  // G1 = (m1 lc1 + m2 l1 + m2 lc2) g = (5 + 6 + 2.4) 9.81, G2 = m2 lc2 g = 2.4 · 9.81.
  const Planar2R arm{Planar2RParameters{}};
  const Vec g = arm.G(Vec2(0.0, 0.0));
  EXPECT_NEAR(g(0), 13.4 * 9.81, 1e-12);
  EXPECT_NEAR(g(1), 2.4 * 9.81, 1e-12);
  // Hanging straight down (q1 = −π/2, q2 = 0) is an equilibrium: G = 0.
  const Vec g_down = arm.G(Vec2(-M_PI / 2, 0.0));
  EXPECT_NEAR(g_down(0), 0.0, 1e-12);
  EXPECT_NEAR(g_down(1), 0.0, 1e-12);
}

TEST(Planar2RTest, ForwardDynamicsSolvesEquationOfMotion) {
  // eq. (10): M q̈ + C q̇ + G = τ must hold for the returned q̈.
  const Planar2R arm{Planar2RParameters{}};
  tsm::Rng rng(17);
  for (int k = 0; k < 50; ++k) {
    Vec q, qdot;
    RandomState(rng, q, qdot);
    const Vec tau = Vec2(rng.Uniform(-100, 100), rng.Uniform(-50, 50));
    const Vec qddot = arm.ForwardDynamics(q, qdot, tau);
    const Vec residual =
        arm.M(q) * qddot + arm.CoriolisMatrix(q, qdot).value() * qdot + arm.G(q) - tau;
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(Planar2RTest, KineticEnergyIsHalfQdotMQdot) {
  const Planar2R arm{Planar2RParameters{}};
  // q2 = 0 uses the hand-computed M of InertiaAtStretchedConfiguration:
  // ½ [1 2] M [1 2]ᵀ = ½ (15.41 + 4 · 3.68 + 4 · 1.28) = ½ · 35.25.
  EXPECT_NEAR(arm.KineticEnergy(Vec2(1.0, 0.0), Vec2(1.0, 2.0)), 17.625, 1e-12);
}

TEST(Planar2RTest, WithScaledLinksScalesMassAndInertiaPerLink) {
  const Planar2RParameters p;
  const Planar2R arm(p);
  const auto scaled = arm.WithScaledLinks(Vec2(2.0, 0.5));
  ASSERT_NE(scaled, nullptr);
  EXPECT_EQ(scaled->name(), "planar_2r");
  Planar2RParameters ps = p;
  ps.m1 *= 2.0;
  ps.I1 *= 2.0;
  ps.m2 *= 0.5;
  ps.I2 *= 0.5;
  tsm::Rng rng(18);
  for (int k = 0; k < 20; ++k) {
    Vec q, qdot;
    RandomState(rng, q, qdot);
    const Mat expected = InertiaFromJacobians(ps, q);
    EXPECT_LT((scaled->M(q) - expected).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(scaled->PotentialEnergy(q).value(), PotentialFromHeights(ps, q), 1e-11);
    // The original is unchanged.
    EXPECT_LT((arm.M(q) - InertiaFromJacobians(p, q)).cwiseAbs().maxCoeff(), 1e-12);
  }
  // Unit factors reproduce the model.
  const auto same = arm.WithScaledLinks(Vec2(1.0, 1.0));
  const Vec q = Vec2(0.2, 1.1), qdot = Vec2(-0.3, 0.8);
  EXPECT_EQ(same->M(q), arm.M(q));
  EXPECT_EQ(same->CoriolisMatrix(q, qdot).value(), arm.CoriolisMatrix(q, qdot).value());
  EXPECT_EQ(same->G(q), arm.G(q));
}

TEST(Planar2RTest, WithScaledLinksRejectsNonPositiveFactor) {
  const Planar2R arm{Planar2RParameters{}};
  EXPECT_THROW(arm.WithScaledLinks(Vec2(1.0, 0.0)), tsm::InvalidArgument);
  EXPECT_THROW(arm.WithScaledLinks(Vec2(-1.0, 1.0)), tsm::InvalidArgument);
}

// Constructs with one field changed and checks the error names the field and the value.
void ExpectInvalid(void (*mutate)(Planar2RParameters&), const std::string& field,
                   const std::string& value_text) {
  Planar2RParameters p;
  mutate(p);
  tsm::test::ExpectInvalid([&] { Planar2R arm(p); }, field, value_text,
                           tsm::test::Message::kStartsWithFieldHas);
}

TEST(Planar2RTest, InvalidParametersThrowNamingFieldAndValue) {
  ExpectInvalid([](Planar2RParameters& p) { p.l1 = 0.0; }, "l1", "0");
  ExpectInvalid([](Planar2RParameters& p) { p.l2 = -0.8; }, "l2", "-0.8");
  ExpectInvalid([](Planar2RParameters& p) { p.m1 = -10.0; }, "m1", "-10");
  ExpectInvalid([](Planar2RParameters& p) { p.m2 = 0.0; }, "m2", "0");
  ExpectInvalid([](Planar2RParameters& p) { p.I1 = -0.83; }, "I1", "-0.83");
  ExpectInvalid([](Planar2RParameters& p) { p.I2 = 0.0; }, "I2", "0");
  ExpectInvalid([](Planar2RParameters& p) { p.g = -9.81; }, "g", "-9.81");
  ExpectInvalid([](Planar2RParameters& p) { p.lc1 = -0.1; }, "lc1", "-0.1");
  ExpectInvalid([](Planar2RParameters& p) { p.lc1 = 1.5; }, "lc1", "1.5");
  ExpectInvalid([](Planar2RParameters& p) { p.lc2 = 0.9; }, "lc2", "0.9");
  ExpectInvalid([](Planar2RParameters& p) { p.m1 = std::numeric_limits<double>::quiet_NaN(); },
                "m1", "NaN");
  ExpectInvalid([](Planar2RParameters& p) { p.g = std::numeric_limits<double>::infinity(); }, "g",
                "inf");
}

TEST(Planar2RTest, BoundaryParametersAccepted) {
  Planar2RParameters p;
  p.g = 0.0;     // no gravity (horizontal plane)
  p.lc1 = p.l1;  // centre of mass at the tip
  p.lc2 = 0.0;   // centre of mass on the joint axis
  const Planar2R arm(p);
  EXPECT_EQ(arm.G(Vec2(0.3, 0.4)), Vec::Zero(2));
  EXPECT_EQ(arm.parameters().lc1, p.l1);
}

}  // namespace
