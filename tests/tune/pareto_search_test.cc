// NSGA-II through the project's interface (src/tsm/tune/pareto_search.h)
// against pagmo's own NSGA-II on ZDT1 and ZDT2 (Zitzler, Deb and Thiele
// 2000; pagmo::zdt and its p_distance, the mean distance to the true front):
// the integration loses nothing. Also: the penalty keeps infeasible points
// off the front, the front is the same on 1 and 2 threads, and the
// non-dominated filter on a hand-made set.
#include "tsm/tune/pareto_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/zdt.hpp>

#include "tsm/common/error.h"

namespace tsm {
namespace {

class Zdt final : public MultiObjectiveProblem {
 public:
  explicit Zdt(unsigned id) : zdt_(id, 30u) {}
  int dimension() const override { return 30; }
  int num_objectives() const override { return 2; }
  ObjectiveValues Evaluate(const std::vector<double>& x) const override {
    return {zdt_.fitness(x), 0.0};
  }
  const pagmo::zdt& zdt() const { return zdt_; }

 private:
  pagmo::zdt zdt_;
};

constexpr int kPopulation = 64, kGenerations = 150;

// Mean p_distance of our front and of pagmo's own NSGA-II's population, on
// the same budget and seed.
std::pair<double, double> Distances(unsigned id, unsigned seed) {
  const Zdt problem(id);
  ParetoOptions o;
  o.population = kPopulation;
  o.generations = kGenerations;
  o.seed = seed;
  const ParetoResult ours = RunNsga2(problem, o);
  EXPECT_EQ(ours.evaluations, kPopulation * (kGenerations + 1));
  double d = 0.0;
  for (const ParetoPoint& p : ours.front) d += problem.zdt().p_distance(p.x);
  d /= static_cast<double>(ours.front.size());
  pagmo::population pop(pagmo::problem(pagmo::zdt(id, 30u)), kPopulation, seed);
  pop = pagmo::nsga2(kGenerations, 0.95, 10.0, 1.0 / 30.0, 50.0, seed).evolve(pop);
  return {d, pagmo::zdt(id, 30u).p_distance(pop)};
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Single runs scatter by a factor of 3 either way (different random streams:
// ours evolves one generation per call, in batches), so the medians of seven
// seeds are compared. Measured: ZDT1 0.021 against 0.024, ZDT2 0.015 against 0.012.
TEST(ParetoSearchTest, Zdt1AndZdt2ReachTheDistanceOfPagmosOwnNsga2) {
  for (unsigned id : {1u, 2u}) {
    std::vector<double> ours, theirs;
    for (unsigned seed = 1; seed <= 7; ++seed) {
      const auto [a, b] = Distances(id, seed);
      ours.push_back(a);
      theirs.push_back(b);
    }
    EXPECT_LE(Median(ours), 1.5 * Median(theirs)) << "ZDT" << id;
    EXPECT_LT(Median(ours), 0.05) << "ZDT" << id;  // a random population's is about 5
  }
}

// min (x0, 1 − x0 + x1) subject to x0 ≥ 0.5: the front is x0 in [0.5, 1], x1 = 0.
class Constrained final : public MultiObjectiveProblem {
 public:
  int dimension() const override { return 2; }
  int num_objectives() const override { return 2; }
  ObjectiveValues Evaluate(const std::vector<double>& x) const override {
    return {{x[0], 1.0 - x[0] + x[1]}, std::max(0.0, 0.5 - x[0])};
  }
};

TEST(ParetoSearchTest, ThePenaltyKeepsInfeasiblePointsOffTheFront) {
  ParetoOptions o;
  o.population = 32;
  o.generations = 40;
  const ParetoResult r = RunNsga2(Constrained(), o);
  ASSERT_GE(r.front.size(), 5u);
  for (const ParetoPoint& p : r.front) {
    EXPECT_GE(p.x[0], 0.5);
    EXPECT_LT(p.x[1], 0.05);
  }
}

TEST(ParetoSearchTest, TheFrontIsTheSameOnOneAndTwoThreads) {
  const Zdt problem(1);
  ParetoOptions o;
  o.population = 32;
  o.generations = 20;
  o.seed = 5;
  const ParetoResult one = RunNsga2(problem, o);
  o.pool = std::make_shared<ThreadPool>(2);
  const ParetoResult two = RunNsga2(problem, o);
  ASSERT_EQ(one.front.size(), two.front.size());
  for (size_t i = 0; i < one.front.size(); ++i) EXPECT_EQ(one.front[i].x, two.front[i].x);
}

TEST(ParetoSearchTest, NonDominatedKeepsTheFirstOfEqualsAndDropsTheDominated) {
  const std::vector<std::vector<double>> f = {{1, 3}, {2, 2}, {2, 2}, {3, 3}, {3, 1}, {0.5, 4}};
  EXPECT_EQ(NonDominated(f), (std::vector<size_t>{0, 1, 4, 5}));
}

TEST(ParetoSearchTest, APopulationNotAMultipleOfFourIsRefused) {
  ParetoOptions o;
  o.population = 30;
  EXPECT_THROW(RunNsga2(Zdt(1), o), InvalidArgument);
}

}  // namespace
}  // namespace tsm
