// Tests for the lumped acceleration-level disturbance bound
// (tsm/design/disturbance_bound.h): d̄_i = max_t Σ_j |M0⁻¹(q_d(t))|_ij (D_j + ω_j)
// (eq. 28 with misprint 2: M_i is the i-th row of M0⁻¹).
#include "tsm/design/disturbance_bound.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "support/test_vectors.h"
#include "tsm/model/hong2002_two_link.h"
#include "tsm/model/planar_2r.h"
#include "tsm/reference/quintic_reference.h"
#include "tsm/reference/setpoint_reference.h"
#include "tsm/reference/sinusoid_reference.h"

namespace {

using tsm::AccelerationBoundFromTorque;
using tsm::Mat;
using tsm::Vec;

using tsm::test::Vec2;

tsm::SinusoidReference PaperReference() {
  return tsm::SinusoidReference(Vec::Zero(2), {{Vec2(0.6, 1.0), Vec2(1.5, 2.0), Vec2(0.0, 0.0)}});
}

// Σ_j |M⁻¹|_ij b_j with the 2×2 inverse written out: M⁻¹ = [m22 −m12; −m12 m11]/det.
Vec RowAbsBound(const Mat& m, const Vec& b) {
  const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  return Vec2((std::fabs(m(1, 1)) * b(0) + std::fabs(m(0, 1)) * b(1)) / det,
              (std::fabs(m(1, 0)) * b(0) + std::fabs(m(0, 0)) * b(1)) / det);
}

TEST(DisturbanceBoundTest, Hong2002IsDOverDiagonalInertia) {
  // M0 = diag(m1 + m2, m2) is constant, so M0⁻¹ = diag(1/32, 1/13.2) and
  // d̄_i = (D_i + ω_i) / M_ii exactly, whatever the reference.
  const tsm::Hong2002TwoLink plant{tsm::Hong2002Parameters{}};
  const Vec d_bar =
      AccelerationBoundFromTorque(plant, PaperReference(), 10.0, Vec2(5.0, 2.0), Vec2(1.0, 0.5));
  ASSERT_EQ(d_bar.size(), 2);
  EXPECT_NEAR(d_bar(0), 6.0 / 32.0, 1e-15);
  EXPECT_NEAR(d_bar(1), 2.5 / 13.2, 1e-15);
}

TEST(DisturbanceBoundTest, Hong2002ReproducesThePapersDBar3) {
  // Eq. (46): M0⁻¹(τ_d − F) <= 3 on both joints ⇔ |τ_d − F| <= 3 M_ii = [96, 39.6] N·m.
  const tsm::Hong2002TwoLink plant{tsm::Hong2002Parameters{}};
  const Vec d_bar = AccelerationBoundFromTorque(plant, PaperReference(), 10.0,
                                                Vec2(3.0 * 32.0, 3.0 * 13.2), Vec::Zero(2), 50);
  EXPECT_NEAR(d_bar(0), 3.0, 1e-14);
  EXPECT_NEAR(d_bar(1), 3.0, 1e-14);
  // Only D + ω matters: splitting the bound between D and ω gives the same d̄.
  const Vec split = AccelerationBoundFromTorque(plant, PaperReference(), 10.0, Vec2(50.0, 20.0),
                                                Vec2(46.0, 19.6), 50);
  EXPECT_NEAR(split(0), 3.0, 1e-14);
  EXPECT_NEAR(split(1), 3.0, 1e-14);
}

TEST(DisturbanceBoundTest, Planar2RSetpointUsesRowsOfTheInverse) {
  // A set-point keeps q_d fixed: d̄ = |M0(q*)⁻¹| (D + ω), rows of the inverse
  // (misprint 2), with the 2×2 inverse written out independently.
  const tsm::Planar2R arm{tsm::Planar2RParameters{}};
  const Vec q_star = Vec2(0.3, 1.1);
  const Vec torque = Vec2(20.0, 5.0), omega = Vec2(2.0, 1.0);
  const Vec d_bar =
      AccelerationBoundFromTorque(arm, tsm::SetpointReference(q_star), 5.0, torque, omega, 10);
  const Vec expected = RowAbsBound(arm.M(q_star), torque + omega);
  EXPECT_NEAR(d_bar(0), expected(0), 1e-12 * expected(0));
  EXPECT_NEAR(d_bar(1), expected(1), 1e-12 * expected(1));
  // The off-diagonal coupling makes it larger than the diagonal-only estimate.
  const Mat m_inv = arm.M(q_star).inverse();
  EXPECT_GT(d_bar(0), m_inv(0, 0) * (torque + omega)(0));
}

TEST(DisturbanceBoundTest, Planar2RMaximumOverTheHorizon) {
  // Quintic move of q2 from π/2 to 0 over [0, 2] s. The bound must dominate the
  // pointwise bound at every instant and equal it at the worst grid instant.
  const tsm::Planar2R arm{tsm::Planar2RParameters{}};
  const tsm::QuinticReference ref(Vec2(0.2, M_PI / 2), Vec2(0.2, 0.0), 0.0, 2.0);
  const Vec b = Vec2(10.0, 4.0);
  const int samples = 200;
  const Vec d_bar = AccelerationBoundFromTorque(arm, ref, 2.0, b, Vec::Zero(2), samples);
  Vec worst = Vec::Zero(2);
  for (int k = 0; k <= samples; ++k) {
    const Vec pointwise = RowAbsBound(arm.M(ref.Evaluate(2.0 * k / samples).q), b);
    EXPECT_LE(pointwise(0), d_bar(0) * (1 + 1e-12));
    EXPECT_LE(pointwise(1), d_bar(1) * (1 + 1e-12));
    worst = worst.cwiseMax(pointwise);
  }
  EXPECT_NEAR(d_bar(0), worst(0), 1e-12 * worst(0));
  EXPECT_NEAR(d_bar(1), worst(1), 1e-12 * worst(1));
  // det M = m11 m22 − m12² = AD − D² − B² cos² q2 (A, B, D the constant parts of the
  // closed form) shrinks towards q2 = 0, so the end of the move is worse than its start:
  // the bound is not just the value at t = 0.
  const Vec at_start = RowAbsBound(arm.M(ref.Evaluate(0.0).q), b);
  const Vec at_end = RowAbsBound(arm.M(ref.Evaluate(2.0).q), b);
  EXPECT_GT(d_bar(0), 1.1 * at_start(0));
  EXPECT_NEAR(d_bar(0), at_end(0), 1e-12 * at_end(0));
}

TEST(DisturbanceBoundTest, ZeroTorqueBoundGivesZero) {
  const tsm::Planar2R arm{tsm::Planar2RParameters{}};
  const Vec d_bar =
      AccelerationBoundFromTorque(arm, PaperReference(), 3.0, Vec::Zero(2), Vec::Zero(2), 30);
  EXPECT_EQ(d_bar, Vec::Zero(2));
}

}  // namespace
