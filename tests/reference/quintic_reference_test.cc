// Tests for the quintic point-to-point reference (tsm/reference/quintic_reference.h):
// q_d = q0 + (q1 − q0) p(u), p(u) = 10u³ − 15u⁴ + 6u⁵, u = (t − t_start)/T.
#include "tsm/reference/quintic_reference.h"

#include <gtest/gtest.h>

#include <string>

#include "support/test_vectors.h"
#include "tsm/common/error.h"

namespace {

using tsm::QuinticReference;
using tsm::ReferenceSample;
using tsm::Vec;

using tsm::test::Vec2;

const Vec kStart = Vec2(0.0, 1.0);
const Vec kEnd = Vec2(1.0, -2.0);
constexpr double kT0 = 0.5;
constexpr double kDuration = 2.0;

QuinticReference MakeReference() { return QuinticReference(kStart, kEnd, kT0, kDuration); }

void ExpectSample(const ReferenceSample& r, const Vec& q, const Vec& qdot, const Vec& qddot,
                  double tol) {
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(r.q(i), q(i), tol);
    EXPECT_NEAR(r.qdot(i), qdot(i), tol);
    EXPECT_NEAR(r.qddot(i), qddot(i), tol);
  }
}

TEST(QuinticReferenceTest, EndpointsHaveZeroVelocityAndAcceleration) {
  const QuinticReference ref = MakeReference();
  EXPECT_EQ(ref.dof(), 2);
  const Vec zero = Vec::Zero(2);
  ExpectSample(ref.Evaluate(kT0), kStart, zero, zero, 1e-15);
  ExpectSample(ref.Evaluate(kT0 + kDuration), kEnd, zero, zero, 1e-15);
  // Just inside the motion the derivatives are already small (p' ~ 30u², p'' ~ 60u).
  const ReferenceSample early = ref.Evaluate(kT0 + 1e-6);
  EXPECT_LT(early.qdot.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(early.qddot.cwiseAbs().maxCoeff(), 1e-4);
  const ReferenceSample late = ref.Evaluate(kT0 + kDuration - 1e-6);
  EXPECT_LT(late.qdot.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(late.qddot.cwiseAbs().maxCoeff(), 1e-4);
}

TEST(QuinticReferenceTest, ConstantOutsideTheMotion) {
  const QuinticReference ref = MakeReference();
  const Vec zero = Vec::Zero(2);
  for (double t : {0.0, 0.25, kT0 - 1e-9}) ExpectSample(ref.Evaluate(t), kStart, zero, zero, 1e-15);
  for (double t : {kT0 + kDuration + 1e-9, 3.0, 100.0}) {
    ExpectSample(ref.Evaluate(t), kEnd, zero, zero, 1e-15);
  }
}

TEST(QuinticReferenceTest, MidpointClosedForm) {
  // u = ½: p = 10/8 − 15/16 + 6/32 = ½, p' = 30 u²(1−u)²/T = 15/(8T), p'' = 0.
  const QuinticReference ref = MakeReference();
  const Vec delta = kEnd - kStart;
  ExpectSample(ref.Evaluate(kT0 + 0.5 * kDuration), kStart + 0.5 * delta,
               15.0 / (8.0 * kDuration) * delta, Vec::Zero(2), 1e-14);
}

TEST(QuinticReferenceTest, QuarterPointClosedForm) {
  // u = ¼: p = 10/64 − 15/256 + 6/1024 = 53/512, p' = 30 (1/16)(9/16)/T = 135/(128 T),
  // p'' = 60 (1/4)(3/4)(1/2)/T² = 45/(8 T²).
  const QuinticReference ref = MakeReference();
  const Vec delta = kEnd - kStart;
  ExpectSample(ref.Evaluate(kT0 + 0.25 * kDuration), kStart + 53.0 / 512.0 * delta,
               135.0 / (128.0 * kDuration) * delta, 45.0 / (8.0 * kDuration * kDuration) * delta,
               1e-14);
}

TEST(QuinticReferenceTest, DerivativesMatchFiniteDifferences) {
  const QuinticReference ref = MakeReference();
  const double h = 1e-5;
  for (double t = kT0 + 0.01; t < kT0 + kDuration - 0.01; t += 0.093) {
    const ReferenceSample r = ref.Evaluate(t), rp = ref.Evaluate(t + h), rm = ref.Evaluate(t - h);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(r.qdot(i), (rp.q(i) - rm.q(i)) / (2 * h), 1e-8) << "t=" << t;
      EXPECT_NEAR(r.qddot(i), (rp.qdot(i) - rm.qdot(i)) / (2 * h), 1e-7) << "t=" << t;
    }
  }
}

TEST(QuinticReferenceTest, MonotoneBetweenEndpoints) {
  // p'(u) = 30u²(1−u)² >= 0: each joint moves monotonically towards q_end.
  const QuinticReference ref = MakeReference();
  Vec previous = ref.Evaluate(kT0).q;
  for (double t = kT0; t <= kT0 + kDuration; t += 0.01) {
    const Vec q = ref.Evaluate(t).q;
    EXPECT_GE(q(0), previous(0) - 1e-15);
    EXPECT_LE(q(1), previous(1) + 1e-15);
    previous = q;
  }
}

TEST(QuinticReferenceTest, InvalidArgumentsThrow) {
  Vec three(3);
  three << 1.0, 2.0, 3.0;
  try {
    QuinticReference ref(kStart, three, 0.0, 1.0);
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const tsm::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "reference.q_end");
    EXPECT_NE(std::string(e.what()).find("expected 2 values, got 3"), std::string::npos);
  }
  for (double duration : {0.0, -1.0}) {
    try {
      QuinticReference ref(kStart, kEnd, 0.0, duration);
      ADD_FAILURE() << "expected InvalidArgument";
    } catch (const tsm::InvalidArgument& e) {
      EXPECT_EQ(e.field(), "reference.duration");
    }
  }
  try {
    QuinticReference ref(kStart, kEnd, -0.5, 1.0);
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const tsm::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "reference.t_start");
    EXPECT_NE(std::string(e.what()).find("-0.5"), std::string::npos);
  }
}

}  // namespace
