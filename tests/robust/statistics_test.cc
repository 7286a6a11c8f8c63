// Summary statistics of a robustness study (tsm/robust/statistics.h): the
// Wilson score interval against published values and the type-7 quantile
// against NumPy's.
#include "tsm/robust/statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tsm/common/error.h"
#include "tsm/common/random.h"

namespace tsm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct PublishedInterval {
  std::int64_t k, n;
  double low, high;
};

// Newcombe (1998), "Two-sided confidence intervals for the single proportion:
// comparison of seven methods", Statistics in Medicine 17:857–872, Table I,
// method 3 (Wilson score interval without continuity correction), 95 %.
// The table gives 4 decimals, so the closed form agrees to 5e-5.
constexpr PublishedInterval kNewcombeTableI[] = {
    {81, 263, 0.2553, 0.3662},
    {15, 148, 0.0624, 0.1605},
    {0, 20, 0.0, 0.1611},
    {1, 29, 0.0061, 0.1718},
};

TEST(WilsonIntervalTest, MatchesNewcombe1998TableIMethod3) {
  for (const PublishedInterval& c : kNewcombeTableI) {
    const ProportionInterval p = WilsonInterval(c.k, c.n);
    EXPECT_DOUBLE_EQ(p.estimate, static_cast<double>(c.k) / static_cast<double>(c.n));
    EXPECT_NEAR(p.low, c.low, 1e-4) << c.k << "/" << c.n;
    EXPECT_NEAR(p.high, c.high, 1e-4) << c.k << "/" << c.n;
  }
}

TEST(WilsonIntervalTest, ContainsTheEstimateAndStaysInTheUnitInterval) {
  for (std::int64_t n : {1, 2, 7, 100, 10000}) {
    for (std::int64_t k = 0; k <= n; k += std::max<std::int64_t>(1, n / 7)) {
      const ProportionInterval p = WilsonInterval(k, n);
      // (Rounding at k = 0 and k = n: see ZeroAndAllSuccessesGiveExactEndpoints.)
      EXPECT_LE(0.0, p.low);
      EXPECT_LE(p.low, p.estimate + 1e-15) << k << "/" << n;
      EXPECT_LE(p.estimate, p.high + 1e-15) << k << "/" << n;
      EXPECT_LE(p.high, 1.0);
    }
  }
  // All successes: the mirror image of 0/20 (the interval is symmetric in k ↔ n − k).
  const ProportionInterval all = WilsonInterval(20, 20);
  EXPECT_NEAR(all.low, 1.0 - 0.1611, 1e-4);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
}

TEST(WilsonIntervalTest, ZeroAndAllSuccessesGiveExactEndpoints) {
  // For k = 0 the closed form's lower end is (z²/2n − z·√(z²/4n²))/(1 + z²/n) = 0
  // exactly, and for k = n the upper end is 1: the interval must contain the
  // estimate 0 (or 1). Rounding gives e.g. 5.6e-17 for 0/7 and 1 − 1.1e-16 for
  // 263/263 (so a study where every sample passes reports an interval that
  // excludes its own rate).
  for (std::int64_t n : {1, 2, 7, 20, 100, 263, 10000}) {
    EXPECT_EQ(WilsonInterval(0, n).low, 0.0)
        << "BUG (src/tsm/robust/statistics.cc, WilsonInterval): lower end of 0/" << n
        << " is not exactly 0, so the interval excludes the estimate 0";
    EXPECT_EQ(WilsonInterval(n, n).high, 1.0)
        << "BUG (src/tsm/robust/statistics.cc, WilsonInterval): upper end of " << n << "/" << n
        << " is not exactly 1, so the interval excludes the estimate 1";
  }
}

TEST(WilsonIntervalTest, NarrowsWithMoreSamples) {
  const ProportionInterval small = WilsonInterval(9, 10), large = WilsonInterval(900, 1000);
  EXPECT_LT(large.high - large.low, small.high - small.low);
}

TEST(WilsonIntervalTest, ZSetsTheLevel) {
  // z = 0 collapses the interval to the estimate.
  const ProportionInterval p = WilsonInterval(3, 10, 0.0);
  EXPECT_DOUBLE_EQ(p.low, 0.3);
  EXPECT_DOUBLE_EQ(p.high, 0.3);
  // A larger z (99 %: 2.5758) gives a wider interval than the 95 % default.
  const ProportionInterval p95 = WilsonInterval(3, 10), p99 = WilsonInterval(3, 10, 2.5758293);
  EXPECT_LT(p99.low, p95.low);
  EXPECT_GT(p99.high, p95.high);
}

TEST(WilsonIntervalTest, BadCountsThrow) {
  EXPECT_THROW(WilsonInterval(0, 0), InvalidArgument);
  EXPECT_THROW(WilsonInterval(1, 0), InvalidArgument);
  EXPECT_THROW(WilsonInterval(-1, 10), InvalidArgument);
  EXPECT_THROW(WilsonInterval(11, 10), InvalidArgument);
  EXPECT_THROW(WilsonInterval(0, -5), InvalidArgument);
  try {
    WilsonInterval(11, 10);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("k = 11"), std::string::npos) << e.what();
  }
}

// Reference values of numpy.quantile (default method "linear", Hyndman & Fan
// type 7): numpy.quantile([1, 2, 3, 4], 0.25) = 1.75; the NumPy documentation
// example a = [[10, 7, 4], [3, 2, 1]], numpy.quantile(a, 0.5) = 3.5; and
// h = (n − 1) p, x[⌊h⌋] + (h − ⌊h⌋)(x[⌊h⌋+1] − x[⌊h⌋]) computed by hand below.
TEST(QuantileTest, MatchesNumPyLinear) {
  const std::vector<double> four = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(Quantile(four, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Quantile(four, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile(four, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile(four, 1.0), 4.0);
  EXPECT_NEAR(Quantile(four, 0.95), 3.85, 1e-12);  // h = 2.85: 3 + 0.85 · 1
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4, 7, 10}, 0.5), 3.5);
  const std::vector<double> five = {1, 3, 7, 15, 31};
  EXPECT_NEAR(Quantile(five, 0.1), 1.8, 1e-12);     // h = 0.4: 1 + 0.4 · 2
  EXPECT_NEAR(Quantile(five, 0.37), 4.92, 1e-12);   // h = 1.48: 3 + 0.48 · 4
  EXPECT_NEAR(Quantile(five, 0.99), 30.36, 1e-12);  // h = 3.96: 15 + 0.96 · 16
}

TEST(QuantileTest, SingleValueIsEveryQuantile) {
  for (double p : {0.0, 0.05, 0.5, 0.99, 1.0}) EXPECT_DOUBLE_EQ(Quantile({10.0}, p), 10.0);
}

TEST(QuantileTest, InfinityOnlyWhereTheQuantileTouchesIt) {
  // A settle time not held counts as +inf (robust_summary.h).
  const std::vector<double> v = {1.0, 2.0, kInf};
  EXPECT_DOUBLE_EQ(Quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.25), 1.5);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.5), 2.0);  // exactly on an order statistic: finite
  EXPECT_EQ(Quantile(v, 0.75), kInf);
  EXPECT_EQ(Quantile(v, 1.0), kInf);
  // All +inf: +inf, not NaN (inf − inf).
  const std::vector<double> all = {kInf, kInf};
  EXPECT_EQ(Quantile(all, 0.5), kInf);
  EXPECT_EQ(Quantile(all, 0.0), kInf);
  EXPECT_FALSE(std::isnan(Quantile(all, 0.3)));
}

TEST(QuantileTest, BadInputThrows) {
  EXPECT_THROW(Quantile({}, 0.5), InvalidArgument);
  EXPECT_THROW(Quantile({1.0, 2.0}, -0.01), InvalidArgument);
  EXPECT_THROW(Quantile({1.0, 2.0}, 1.01), InvalidArgument);
  EXPECT_THROW(Quantile({1.0, 2.0}, std::nan("")), InvalidArgument);
}

// Selection gives what a sort gives, bit for bit: random sizes, many ties
// (the envelopes are quantized), +inf values, levels on and between order
// statistics, repeated levels.
TEST(QuantilesTest, SelectionEqualsQuantileOfTheSortedValues) {
  Rng rng(11);
  const std::vector<double> ps = {0.0, 0.05, 0.05, 0.5, 0.95, 0.99, 1.0};
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng.Uniform() * (trial < 50 ? 5 : 2000));
    std::vector<double> values(n);
    for (double& x : values) {
      const double u = rng.Uniform();
      x = u < 0.02 ? kInf : std::floor(rng.Uniform(-300.0, 100.0) * (u < 0.5 ? 1.0 : 37.3));
    }
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    const std::vector<double> q = Quantiles(values, ps);
    ASSERT_EQ(q.size(), ps.size());
    for (size_t k = 0; k < ps.size(); ++k) {
      const double expected = Quantile(sorted, ps[k]);
      ASSERT_TRUE(q[k] == expected || (std::isnan(q[k]) && std::isnan(expected)))
          << "n " << n << " p " << ps[k] << ": " << q[k] << " vs " << expected;
    }
  }
}

TEST(QuantilesTest, RejectsDescendingLevelsAndNoValues) {
  std::vector<double> v = {3.0, 1.0, 2.0}, none;
  EXPECT_THROW(Quantiles(v, {0.5, 0.25}), InvalidArgument);
  EXPECT_THROW(Quantiles(none, {0.5}), InvalidArgument);
}

}  // namespace
}  // namespace tsm
