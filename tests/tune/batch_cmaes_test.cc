// The batched CMA-ES (src/tsm/tune/batch_cmaes.h): on the sphere and on a
// shifted Rosenbrock valley (closed-form minima) it gets close to the
// minimum within its budget; it never exceeds the budget; and the same seed
// gives bit for bit the same points whatever order a batch is evaluated in.
#include "tsm/tune/batch_cmaes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace tsm {
namespace {

// Σ (x_i − 0.3)², minimum 0 at x = 0.3.
double Sphere(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += (v - 0.3) * (v - 0.3);
  return s;
}

BatchObjective Batch(double (*f)(const std::vector<double>&), bool reversed = false) {
  return [f, reversed](const std::vector<std::vector<double>>& xs) {
    std::vector<double> out(xs.size());
    for (std::size_t k = 0; k < xs.size(); ++k) {
      const std::size_t i = reversed ? xs.size() - 1 - k : k;
      out[i] = f(xs[i]);
    }
    return out;
  };
}

TEST(BatchCmaesTest, FindsTheMinimumOfTheSphere) {
  BatchSearchOptions o;
  o.budget = 1500;
  o.warm_start = 50;
  const BatchSearchResult r = MinimizeWithCmaes(6, Batch(Sphere), o);
  EXPECT_EQ(r.values.size(), 1500u);
  EXPECT_LT(r.values[r.best()], 1e-6);
  // A uniform sample of 50 points in 6-D gets nowhere near that.
  const double warm = *std::min_element(r.values.begin(), r.values.begin() + 50);
  EXPECT_GT(warm, 1e-3);
}

// Rosenbrock in u = 4x − 2 (the unit box maps to [−2, 2]), minimum 0 at u = 1.
double Rosenbrock(const std::vector<double>& x) {
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = 4 * x[i] - 2, b = 4 * x[i + 1] - 2;
    s += 100 * (b - a * a) * (b - a * a) + (1 - a) * (1 - a);
  }
  return s;
}

TEST(BatchCmaesTest, FollowsTheRosenbrockValley) {
  BatchSearchOptions o;
  o.budget = 4000;
  const BatchSearchResult r = MinimizeWithCmaes(4, Batch(Rosenbrock), o);
  EXPECT_LT(r.values[r.best()], 1e-4);
}

TEST(BatchCmaesTest, TheSameSeedGivesTheSamePointsWhateverTheEvaluationOrder) {
  BatchSearchOptions o;
  o.budget = 300;
  o.seed = 11;
  const BatchSearchResult a = MinimizeWithCmaes(5, Batch(Sphere), o);
  const BatchSearchResult b = MinimizeWithCmaes(5, Batch(Sphere, true), o);
  ASSERT_EQ(a.xs.size(), b.xs.size());
  for (std::size_t i = 0; i < a.xs.size(); ++i) EXPECT_EQ(a.xs[i], b.xs[i]) << i;
  o.seed = 12;
  const BatchSearchResult c = MinimizeWithCmaes(5, Batch(Sphere), o);
  EXPECT_NE(a.xs.back(), c.xs.back());
}

TEST(BatchCmaesTest, RestartsWhenARunConvergesAndStopsWhenAsked) {
  // A flat function converges at once (f tolerance): the budget goes to restarts.
  BatchSearchOptions o;
  o.budget = 200;
  const BatchSearchResult flat =
      MinimizeWithCmaes(3, Batch([](const std::vector<double>&) { return 1.0; }), o);
  EXPECT_EQ(flat.values.size(), 200u);
  EXPECT_GE(flat.restarts, 2);

  std::atomic<bool> stop{false};
  o.stop = &stop;
  int batches = 0;
  o.progress = [&](int, int) {
    if (++batches == 3) stop = true;
  };
  const BatchSearchResult stopped = MinimizeWithCmaes(3, Batch(Sphere), o);
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_LT(stopped.values.size(), 200u);
  EXPECT_EQ(batches, 3);
}

}  // namespace
}  // namespace tsm
