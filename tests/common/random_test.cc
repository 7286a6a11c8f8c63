// Tests for the portable seeded generator (tsm/common/random.h): SplitMix64
// seeding a xoshiro256** engine, Box–Muller normals.
#include "tsm/common/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>

namespace {

using tsm::Rng;

// Reference implementations written from the published algorithms (Steele, Lea &
// Flood 2014; Blackman & Vigna 2018, xoshiro256starstar.c) for the seeding scheme
// documented in random.cc: state = 4 SplitMix64 outputs of seed ^ SplitMix64(stream).
std::uint64_t RefSplitMix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

TEST(RngTest, SplitMix64KnownAnswer) {
  // Published SplitMix64 test vector for seed 1234567 (e.g. Rosetta Code "Splitmix64").
  std::uint64_t x = 1234567;
  EXPECT_EQ(RefSplitMix64(x), 6457827717110365317ULL);
  EXPECT_EQ(RefSplitMix64(x), 3203168211198807973ULL);
  EXPECT_EQ(RefSplitMix64(x), 9817491932198370423ULL);
}

TEST(RngTest, MatchesReferenceXoshiro256StarStar) {
  auto rotl = [](std::uint64_t v, int k) { return (v << k) | (v >> (64 - k)); };
  for (std::uint64_t stream : {0ULL, 1ULL, 0x6e6f697365ULL}) {
    std::uint64_t s_stream = stream;
    std::uint64_t x = 42ULL ^ RefSplitMix64(s_stream);
    std::uint64_t s[4];
    for (auto& w : s) w = RefSplitMix64(x);
    Rng rng(42, stream);
    for (int k = 0; k < 100; ++k) {
      const std::uint64_t expected = rotl(s[1] * 5, 7) * 9;
      const std::uint64_t t = s[1] << 17;
      s[2] ^= s[0];
      s[3] ^= s[1];
      s[1] ^= s[2];
      s[0] ^= s[3];
      s[2] ^= t;
      s[3] = rotl(s[3], 45);
      ASSERT_EQ(rng.NextU64(), expected) << "stream " << stream << " draw " << k;
    }
  }
}

TEST(RngTest, SameSeedSameStream) {
  Rng a(7, 3), b(7, 3);
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(a.NextU64(), b.NextU64());
  Rng c(7, 3), d(7, 3);
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(c.Normal(), d.Normal());
}

TEST(RngTest, DifferentSeedsOrStreamsDiffer) {
  std::set<std::uint64_t> first;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    for (std::uint64_t stream = 0; stream < 10; ++stream) first.insert(Rng(seed, stream).NextU64());
  }
  EXPECT_EQ(first.size(), 100u);
}

TEST(RngTest, UniformRangeAndMoments) {
  // U[0, 1): mean ½, variance 1/12; with n = 10⁶ the standard errors are 2.9e-4
  // and 3e-4, so 5σ tolerances are 1.5e-3.
  Rng rng(123);
  const int n = 1000000;
  double sum = 0, sum2 = 0, lo = 1, hi = 0;
  for (int k = 0; k < n; ++k) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 1.5e-3);
  EXPECT_NEAR(var, 1.0 / 12.0, 1.5e-3);
  EXPECT_LT(lo, 1e-4);
  EXPECT_GT(hi, 1 - 1e-4);
  for (int k = 0; k < 1000; ++k) {
    const double v = rng.Uniform(-3.0, 2.0);
    ASSERT_GE(v, -3.0);
    ASSERT_LT(v, 2.0);
  }
}

TEST(RngTest, NormalMoments) {
  // N(0, 1): mean 0, variance 1, fourth moment 3; n = 10⁶ gives standard errors
  // 1e-3, 1.4e-3 and ~1e-2: tolerances of about 5σ.
  Rng rng(321);
  const int n = 1000000;
  double m1 = 0, m2 = 0, m4 = 0;
  int beyond3 = 0;
  for (int k = 0; k < n; ++k) {
    const double z = rng.Normal();
    ASSERT_TRUE(std::isfinite(z));
    m1 += z;
    m2 += z * z;
    m4 += z * z * z * z;
    if (std::fabs(z) > 3.0) ++beyond3;
  }
  EXPECT_NEAR(m1 / n, 0.0, 5e-3);
  EXPECT_NEAR(m2 / n, 1.0, 7e-3);
  EXPECT_NEAR(m4 / n, 3.0, 5e-2);
  // P(|Z| > 3) = 0.0026998 (erfc(3/√2)); binomial sd ≈ 52 at n = 10⁶.
  EXPECT_NEAR(beyond3, 2699.8, 260.0);
}

}  // namespace
