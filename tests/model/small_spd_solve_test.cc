// Tests for the small SPD solve (tsm/model/small_spd_solve.h): the closed forms for
// n = 1, 2 must equal Eigen's LLT bit for bit, including zero right-hand
// sides, signed zeros, non-positive-definite and non-finite matrices.
#include "tsm/model/small_spd_solve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "support/random_spd.h"
#include "tsm/common/random.h"

namespace {

using tsm::Mat;
using tsm::Rng;
using tsm::SolveSmallSpd;
using tsm::Vec;

using tsm::test::LltSolve;
using tsm::test::RandomSpd;
using tsm::test::RandomVec;
using tsm::test::SameBits;

TEST(SmallSpdSolveTest, MatchesEigenLltBitForBitOnRandomSystems) {
  Rng rng(2024);
  for (int n = 1; n <= tsm::kMaxDof; ++n) {
    for (int trial = 0; trial < 20000; ++trial) {
      const Mat a = RandomSpd(rng, n);
      const Vec b = RandomVec(rng, n);
      ASSERT_TRUE(SameBits(SolveSmallSpd(a, b), LltSolve(a, b))) << "n = " << n << "\n" << a;
    }
  }
}

TEST(SmallSpdSolveTest, MatchesEigenLltOnDiagonalMatrices) {
  // The paper's plant (docs/paper.md, Section 5): M = diag(m1 + m2, m2).
  Mat a = Mat::Zero(2, 2);
  a(0, 0) = 18.8 + 13.2;
  a(1, 1) = 13.2;
  Rng rng(7);
  for (int trial = 0; trial < 10000; ++trial) {
    const Vec b = RandomVec(rng, 2);
    ASSERT_TRUE(SameBits(SolveSmallSpd(a, b), LltSolve(a, b)));
  }
}

TEST(SmallSpdSolveTest, ZeroAndSignedZeroRightHandSides) {
  Rng rng(11);
  const double z = 0.0, mz = -0.0;
  for (int n = 1; n <= 2; ++n) {
    for (int trial = 0; trial < 200; ++trial) {
      const Mat a = RandomSpd(rng, n);
      for (double b0 : {z, mz, 1.5, -2.25}) {
        for (double b1 : {z, mz, 0.75}) {
          Vec b(n);
          b(0) = b0;
          if (n == 2) b(1) = b1;
          ASSERT_TRUE(SameBits(SolveSmallSpd(a, b), LltSolve(a, b))) << a << "\n" << b;
        }
      }
    }
  }
}

TEST(SmallSpdSolveTest, NonPositiveDefiniteAndNonFiniteFallBackToLlt) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Vec b(2);
  b << 1.0, -2.0;
  const std::vector<std::vector<double>> cases = {
      {0.0, 0.0, 0.0, 1.0}, {-1.0, 0.0, 0.0, 1.0}, {1.0, 2.0, 2.0, 1.0},      {1.0, 1.0, 1.0, 1.0},
      {nan, 0.0, 0.0, 1.0}, {1.0, nan, nan, 1.0},  {1.0, 0.0, 0.0, nan},      {inf, 0.0, 0.0, 1.0},
      {1.0, 0.0, 0.0, inf}, {1.0, inf, inf, 1.0},  {1e-300, 0.0, 0.0, 1e-300}};
  for (const auto& c : cases) {
    Mat a(2, 2);
    a << c[0], c[1], c[2], c[3];
    EXPECT_TRUE(SameBits(SolveSmallSpd(a, b), LltSolve(a, b))) << a;
    Mat a1(1, 1);
    a1 << c[0];
    Vec b1(1);
    b1 << b(0);
    EXPECT_TRUE(SameBits(SolveSmallSpd(a1, b1), LltSolve(a1, b1))) << a1;
  }
}

TEST(SmallSpdSolveTest, ReadsOnlyTheLowerTriangle) {
  Mat a(2, 2);
  a << 4.0, 123.0, 1.0, 3.0;  // the upper entry is ignored, as by Eigen's LLT
  Vec b(2);
  b << 1.0, 2.0;
  EXPECT_TRUE(SameBits(SolveSmallSpd(a, b), LltSolve(a, b)));
  const Vec x = SolveSmallSpd(a, b);  // solves the symmetric system [4 1; 1 3] x = b
  EXPECT_NEAR(4.0 * x(0) + x(1), b(0), 1e-15);
  EXPECT_NEAR(x(0) + 3.0 * x(1), b(1), 1e-15);
}

// Moved from the removed SpdSolver (which cached the last factor): the
// closed forms on the cases that cache was tested with.
TEST(SmallSpdSolveTest, RandomPoolOfSizesOneToThreeMatchesEigenLlt) {
  Rng rng(99);
  std::vector<Mat> pool;
  for (int n = 1; n <= 3; ++n)
    for (int k = 0; k < 4; ++k) pool.push_back(RandomSpd(rng, n));
  for (int trial = 0; trial < 20000; ++trial) {
    const Mat& a = pool[static_cast<size_t>(rng.Uniform(0.0, 1.0) * pool.size()) % pool.size()];
    const Vec b = RandomVec(rng, static_cast<int>(a.rows()));
    ASSERT_TRUE(SameBits(SolveSmallSpd(a, b), LltSolve(a, b))) << a;
  }
}

TEST(SmallSpdSolveTest, SignedZeroOffDiagonal) {
  Mat plus(2, 2), minus(2, 2);
  plus << 4.0, 0.0, 0.0, 3.0;
  minus << 4.0, 0.0, -0.0, 3.0;
  for (double b1 : {0.0, -0.0, 2.0}) {
    Vec b(2);
    b << -1.0, b1;
    EXPECT_TRUE(SameBits(SolveSmallSpd(plus, b), LltSolve(plus, b)));
    EXPECT_TRUE(SameBits(SolveSmallSpd(minus, b), LltSolve(minus, b)));
  }
}

TEST(SmallSpdSolveTest, NonPositiveDefiniteFallsBackToLlt) {
  Mat a(2, 2);
  a << 1.0, 2.0, 2.0, 1.0;
  Vec b(2);
  b << 1.0, -2.0;
  EXPECT_TRUE(SameBits(SolveSmallSpd(a, b), LltSolve(a, b)));
  a << 4.0, 1.0, 1.0, 3.0;  // then a positive definite one
  EXPECT_TRUE(SameBits(SolveSmallSpd(a, b), LltSolve(a, b)));
}

}  // namespace
