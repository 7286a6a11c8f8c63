// Tests for the sum-of-sinusoids reference (tsm/reference/sinusoid_reference.h).
#include "tsm/reference/sinusoid_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "support/test_vectors.h"
#include "tsm/common/error.h"

namespace {

using tsm::ReferenceSample;
using tsm::SinusoidReference;
using tsm::SinusoidTerm;
using tsm::Vec;

using tsm::test::Vec2;

// The paper's Section 5 trajectory q_d = [0.6 sin 1.5t, sin 2t].
SinusoidReference PaperReference() {
  return SinusoidReference(Vec::Zero(2), {{Vec2(0.6, 1.0), Vec2(1.5, 2.0), Vec2(0.0, 0.0)}});
}

// Two terms per joint, offsets and phases: exercises the sum.
SinusoidReference TwoTermReference() {
  return SinusoidReference(Vec2(0.3, -1.2), {{Vec2(0.6, 1.0), Vec2(1.5, 2.0), Vec2(0.2, -0.4)},
                                             {Vec2(0.1, 0.25), Vec2(7.0, 0.5), Vec2(1.0, 3.0)}});
}

TEST(SinusoidReferenceTest, PaperTrajectoryClosedForm) {
  // q_d = [0.6 sin 1.5t, sin 2t], q̇_d = [0.9 cos 1.5t, 2 cos 2t],
  // q̈_d = [−1.35 sin 1.5t, −4 sin 2t] (differentiated by hand).
  const SinusoidReference ref = PaperReference();
  EXPECT_EQ(ref.dof(), 2);
  for (double t : {0.0, 0.7, 2.56, 10.0}) {
    const ReferenceSample r = ref.Evaluate(t);
    EXPECT_NEAR(r.q(0), 0.6 * std::sin(1.5 * t), 1e-15);
    EXPECT_NEAR(r.q(1), std::sin(2.0 * t), 1e-15);
    EXPECT_NEAR(r.qdot(0), 0.9 * std::cos(1.5 * t), 1e-15);
    EXPECT_NEAR(r.qdot(1), 2.0 * std::cos(2.0 * t), 1e-15);
    EXPECT_NEAR(r.qddot(0), -1.35 * std::sin(1.5 * t), 1e-14);
    EXPECT_NEAR(r.qddot(1), -4.0 * std::sin(2.0 * t), 1e-14);
  }
  // At t = 0 (the paper's start): q_d = 0, q̇_d = [0.9, 2].
  const ReferenceSample r0 = ref.Evaluate(0.0);
  EXPECT_EQ(r0.q, Vec::Zero(2));
  EXPECT_NEAR(r0.qdot(0), 0.9, 1e-15);
  EXPECT_EQ(r0.qdot(1), 2.0);
}

TEST(SinusoidReferenceTest, SumOfTermsWithOffsetAndPhase) {
  const SinusoidReference ref = TwoTermReference();
  const double t = 1.3;
  const ReferenceSample r = ref.Evaluate(t);
  // Joint 0: 0.3 + 0.6 sin(1.5t + 0.2) + 0.1 sin(7t + 1).
  EXPECT_NEAR(r.q(0), 0.3 + 0.6 * std::sin(1.5 * t + 0.2) + 0.1 * std::sin(7.0 * t + 1.0), 1e-15);
  // Joint 1: −1.2 + sin(2t − 0.4) + 0.25 sin(0.5t + 3).
  EXPECT_NEAR(r.q(1), -1.2 + std::sin(2.0 * t - 0.4) + 0.25 * std::sin(0.5 * t + 3.0), 1e-15);
  EXPECT_NEAR(r.qdot(0), 0.9 * std::cos(1.5 * t + 0.2) + 0.7 * std::cos(7.0 * t + 1.0), 1e-14);
  EXPECT_NEAR(r.qddot(0), -1.35 * std::sin(1.5 * t + 0.2) - 4.9 * std::sin(7.0 * t + 1.0), 1e-14);
}

TEST(SinusoidReferenceTest, DerivativesMatchFiniteDifferences) {
  // Central differences: q̇ ≈ (q(t+h) − q(t−h))/2h, q̈ ≈ (q̇(t+h) − q̇(t−h))/2h and
  // q̈ ≈ (q(t+h) − 2q(t) + q(t−h))/h².
  const SinusoidReference ref = TwoTermReference();
  for (double t = 0.05; t < 6.0; t += 0.37) {
    const double h = 1e-5;
    const ReferenceSample r = ref.Evaluate(t), rp = ref.Evaluate(t + h), rm = ref.Evaluate(t - h);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(r.qdot(i), (rp.q(i) - rm.q(i)) / (2 * h), 1e-8) << "t=" << t;
      EXPECT_NEAR(r.qddot(i), (rp.qdot(i) - rm.qdot(i)) / (2 * h), 1e-7) << "t=" << t;
    }
    const double h2 = 1e-4;
    const ReferenceSample rp2 = ref.Evaluate(t + h2), rm2 = ref.Evaluate(t - h2);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(r.qddot(i), (rp2.q(i) - 2 * r.q(i) + rm2.q(i)) / (h2 * h2), 1e-4) << "t=" << t;
    }
  }
}

TEST(SinusoidReferenceTest, NoTermsIsConstantOffset) {
  const SinusoidReference ref(Vec2(0.5, -0.25), {});
  for (double t : {0.0, 1.0, 100.0}) {
    const ReferenceSample r = ref.Evaluate(t);
    EXPECT_EQ(r.q, Vec2(0.5, -0.25));
    EXPECT_EQ(r.qdot, Vec::Zero(2));
    EXPECT_EQ(r.qddot, Vec::Zero(2));
  }
}

TEST(SinusoidReferenceTest, ZeroFrequencyIsConstant) {
  // ω = 0 is allowed: a sin(φ) is a constant, with zero derivatives.
  const SinusoidReference ref(Vec::Zero(2),
                              {{Vec2(2.0, 1.0), Vec2(0.0, 0.0), Vec2(M_PI / 6, 0.0)}});
  const ReferenceSample r = ref.Evaluate(3.0);
  EXPECT_NEAR(r.q(0), 1.0, 1e-15);  // 2 sin(π/6)
  EXPECT_EQ(r.q(1), 0.0);
  EXPECT_EQ(r.qdot, Vec::Zero(2));
  EXPECT_EQ(r.qddot, Vec::Zero(2));
}

TEST(SinusoidReferenceTest, SizeMismatchThrows) {
  Vec three(3);
  three << 1.0, 2.0, 3.0;
  try {
    SinusoidReference ref(Vec::Zero(2),
                          {{Vec2(1, 1), Vec2(1, 1), Vec2(0, 0)}, {Vec2(1, 1), three, Vec2(0, 0)}});
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const tsm::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "reference.terms[1]");
    EXPECT_NE(std::string(e.what()).find("expected 2 values"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SinusoidReference(Vec::Zero(2), {{three, Vec2(1, 1), Vec2(0, 0)}}),
               tsm::InvalidArgument);
  EXPECT_THROW(SinusoidReference(Vec::Zero(2), {{Vec2(1, 1), Vec2(1, 1), three}}),
               tsm::InvalidArgument);
}

TEST(SinusoidReferenceTest, NegativeFrequencyThrows) {
  try {
    SinusoidReference ref(Vec::Zero(2), {{Vec2(1, 1), Vec2(1.5, -2.0), Vec2(0, 0)}});
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const tsm::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "reference.omega[1]");
    EXPECT_NE(std::string(e.what()).find("-2"), std::string::npos) << e.what();
  }
}

}  // namespace
