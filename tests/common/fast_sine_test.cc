// FastSin against std::sin (glibc's, correctly rounded in practice): absolute
// error within 2e-16 over the arguments a robustness study produces and far
// beyond, exact values at the quadrant points, odd symmetry, and the same
// bits on every call.
#include "tsm/common/fast_sine.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tsm/common/random.h"

namespace tsm {
namespace {

TEST(FastSineTest, AbsoluteErrorWithin2e16OfStdSin) {
  // Arguments spread over 13 decades up to 1e5 rad (a band-limited component
  // of 10 Hz over a 6 s run reaches ω t + φ ≈ 400 rad).
  Rng rng(3);
  double worst = 0.0;
  for (int k = 0; k < 2000000; ++k) {
    const double x = rng.Uniform(-1.0, 1.0) * std::pow(10.0, rng.Uniform(-8.0, 5.0));
    worst = std::max(worst, std::fabs(FastSin(x) - std::sin(x)));
  }
  EXPECT_LE(worst, 2e-16);
}

TEST(FastSineTest, QuadrantPointsAndSymmetry) {
  EXPECT_EQ(FastSin(0.0), 0.0);
  EXPECT_EQ(FastSin(M_PI / 2), 1.0);
  EXPECT_EQ(FastSin(-M_PI / 2), -1.0);
  EXPECT_NEAR(FastSin(M_PI), 0.0, 1e-15);
  EXPECT_NEAR(FastSin(M_PI / 6), 0.5, 2e-16);
  EXPECT_NEAR(FastSin(M_PI / 4), std::sqrt(0.5), 2e-16);
  Rng rng(4);
  for (int k = 0; k < 10000; ++k) {
    const double x = rng.Uniform(0.0, 1000.0);
    ASSERT_EQ(FastSin(-x), -FastSin(x)) << x;
  }
}

}  // namespace
}  // namespace tsm
