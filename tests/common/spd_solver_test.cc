// Tests for SpdSolver (tsm/common/spd_solver.h): reusing the factor of a
// repeated matrix must give SolveSpd's (= Eigen's LLT) result bit for bit,
// whatever sequence of matrices and right-hand sides it sees.
#include "tsm/common/spd_solver.h"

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
using tsm::SpdSolver;
using tsm::Vec;

using tsm::test::LltSolve;
using tsm::test::RandomSpd;
using tsm::test::RandomVec;
using tsm::test::SameBits;

TEST(SpdSolverTest, RepeatedAndChangingMatricesMatchEigenLlt) {
  Rng rng(99);
  SpdSolver solver;
  std::vector<Mat> pool;
  for (int n = 1; n <= 3; ++n)
    for (int k = 0; k < 4; ++k) pool.push_back(RandomSpd(rng, n));
  for (int trial = 0; trial < 20000; ++trial) {
    const Mat& a = pool[static_cast<size_t>(rng.Uniform(0.0, 1.0) * pool.size()) % pool.size()];
    const Vec b = RandomVec(rng, static_cast<int>(a.rows()));
    ASSERT_TRUE(SameBits(solver.Solve(a, b), LltSolve(a, b))) << a;
  }
}

TEST(SpdSolverTest, DiagonalMatrixWithSpecialRightHandSides) {
  // The paper's plant: M = diag(m1 + m2, m2), factored once and reused.
  Mat a = Mat::Zero(2, 2);
  a(0, 0) = 18.8 + 13.2;
  a(1, 1) = 13.2;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> values = {0.0, -0.0, 1.5, -2.25, 1e-310, 1e308, inf, -inf, nan};
  SpdSolver solver;
  for (double b0 : values) {
    for (double b1 : values) {
      Vec b(2);
      b << b0, b1;
      EXPECT_TRUE(SameBits(solver.Solve(a, b), LltSolve(a, b))) << b.transpose();
    }
  }
}

TEST(SpdSolverTest, SignedZeroOffDiagonalIsADifferentMatrix) {
  Mat plus(2, 2), minus(2, 2);
  plus << 4.0, 0.0, 0.0, 3.0;
  minus << 4.0, 0.0, -0.0, 3.0;
  SpdSolver solver;
  for (double b1 : {0.0, -0.0, 2.0}) {
    Vec b(2);
    b << -1.0, b1;
    EXPECT_TRUE(SameBits(solver.Solve(plus, b), LltSolve(plus, b)));
    EXPECT_TRUE(SameBits(solver.Solve(minus, b), LltSolve(minus, b)));
  }
}

TEST(SpdSolverTest, NonPositiveDefiniteFallsBackToLltEveryTime) {
  Mat a(2, 2);
  a << 1.0, 2.0, 2.0, 1.0;
  SpdSolver solver;
  Vec b(2);
  b << 1.0, -2.0;
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(SameBits(solver.Solve(a, b), LltSolve(a, b)));
  a << 4.0, 1.0, 1.0, 3.0;  // then a positive definite one
  EXPECT_TRUE(SameBits(solver.Solve(a, b), LltSolve(a, b)));
}

}  // namespace
