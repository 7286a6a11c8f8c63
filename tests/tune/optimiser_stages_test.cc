// Each optimiser stage on a problem whose optimum is known in closed form:
// minimise f(x) = (x0 − 0.3)² + (x1 − 0.7)² on [0, 1]², optionally subject
// to x0 + x1 <= 0.8, whose optimum is the projection (0.2, 0.6), f* = 0.02.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

#include "tsm/tune/ceres_stage.h"
#include "tsm/tune/evolution_stage.h"
#include "tsm/tune/nlopt_stages.h"

namespace tsm {
namespace {

class Quadratic final : public Evaluator {
 public:
  Quadratic(double constraint_rhs, int budget)
      : Evaluator(2, 1, budget, 60.0), rhs_(constraint_rhs) {}

 protected:
  Evaluation Compute(const std::vector<double>& x, bool, bool& counted) override {
    counted = true;
    Evaluation e;
    e.terms = {x[0] - 0.3, x[1] - 0.7};
    e.objective = e.terms[0] * e.terms[0] + e.terms[1] * e.terms[1];
    e.constraints = {x[0] + x[1] - rhs_};
    e.feasible = e.constraints[0] <= 0.0;
    return e;
  }

 private:
  double rhs_;
};

TEST(OptimiserStagesTest, IsresFindsTheConstrainedOptimum) {
  Quadratic q(0.8, 4000);
  std::vector<double> x = {0.5, 0.1};
  const StageReport r = RunNloptGlobal(q, x, 3000, /*seed=*/7);
  ASSERT_TRUE(r.found_feasible) << r.termination;
  EXPECT_NEAR(r.objective, 0.02, 2e-3);
  EXPECT_EQ(r.algorithm, "GN_ISRES");
}

TEST(OptimiserStagesTest, EvolutionStrategiesFindTheConstrainedOptimum) {
  for (EvolutionStrategy es : {EvolutionStrategy::kCmaes, EvolutionStrategy::kXnes}) {
    Quadratic q(0.8, 4000);
    std::vector<double> x = {0.5, 0.1};
    const StageReport r = RunEvolutionStage(q, x, 1500, /*seed=*/7, es);
    ASSERT_TRUE(r.found_feasible) << ToString(es) << ": " << r.termination;
    EXPECT_NEAR(r.objective, 0.02, 1e-4) << ToString(es);
    EXPECT_LE(r.evaluations, 1500) << ToString(es);
    EXPECT_NE(r.termination.find("budget spent in run"), std::string::npos) << r.termination;
  }
}

TEST(OptimiserStagesTest, EvolutionStageIsDeterministicForASeed) {
  auto run = [](std::uint64_t seed) {
    Quadratic q(0.8, 600);
    std::vector<double> x = {0.5, 0.1};
    RunEvolutionStage(q, x, 300, seed, EvolutionStrategy::kCmaes);
    return x;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

// Deb's rules: feasible (by objective) < simulated infeasible (by violation)
// < analytically infeasible (unsimulated).
TEST(OptimiserStagesTest, RankValueOrdersByFeasibilityThenViolation) {
  Evaluation feasible_a, feasible_b, cut_loser, sim_small, sim_large, analytic;
  feasible_a.feasible = feasible_b.feasible = true;
  feasible_a.simulated = feasible_b.simulated = cut_loser.simulated = true;
  feasible_a.objective = 3.0;
  feasible_b.objective = 5.0;
  feasible_a.constraints = feasible_b.constraints = {-0.1};
  cut_loser.cut_off = true;  // stopped because it must exceed the best objective
  cut_loser.objective = 4.0;
  cut_loser.constraints = {-0.5};
  sim_small.simulated = sim_large.simulated = true;
  sim_small.objective = sim_large.objective = 1.0;
  sim_small.constraints = {0.1};
  sim_large.constraints = {2.0};
  analytic.constraints = {0.01};
  EXPECT_LT(RankValue(feasible_a), RankValue(cut_loser));
  EXPECT_LT(RankValue(cut_loser), RankValue(feasible_b));
  EXPECT_LT(RankValue(feasible_b), RankValue(sim_small));
  EXPECT_LT(RankValue(sim_small), RankValue(sim_large));
  EXPECT_LT(RankValue(sim_large), RankValue(analytic));
}

TEST(OptimiserStagesTest, CobylaPolishesToTheProjection) {
  Quadratic q(0.8, 1000);
  std::vector<double> x = {0.1, 0.1};
  q.Evaluate(x);  // a feasible start point
  const StageReport r = RunNloptLocal(q, x, 500);
  ASSERT_TRUE(r.found_feasible);
  EXPECT_NEAR(x[0], 0.2, 1e-3);
  EXPECT_NEAR(x[1], 0.6, 1e-3);
  EXPECT_NEAR(r.objective, 0.02, 1e-4);
  EXPECT_TRUE(r.improved);
}

// min over [0, 1]² of max(1 + x0 + x1, 3 − 2·x0 + x1): x1 = 0 and the two
// pieces equal at x0 = 2/3, f* = 5/3 (closed form). The objective's kink
// runs through the optimum; the epigraph form models each piece.
class Minimax final : public Evaluator {
 public:
  explicit Minimax(bool parts) : Evaluator(2, 1, 1000, 60.0), parts_(parts) {}

 protected:
  Evaluation Compute(const std::vector<double>& x, bool, bool& counted) override {
    counted = true;
    Evaluation e;
    const double a = 1.0 + x[0] + x[1], b = 3.0 - 2.0 * x[0] + x[1];
    e.objective = std::max(a, b);
    if (parts_) e.objective_parts = {a, b};
    e.constraints = {x[0] - 0.9};
    e.feasible = e.constraints[0] <= 0.0;
    return e;
  }

 private:
  bool parts_;
};

TEST(OptimiserStagesTest, CobylaUsesTheEpigraphOfAMinimaxObjective) {
  Minimax q(/*parts=*/true);
  std::vector<double> x = {0.2, 0.8};
  const StageReport r = RunNloptLocal(q, x, 200);
  EXPECT_EQ(r.algorithm, "LN_COBYLA (epigraph)");
  ASSERT_TRUE(r.found_feasible) << r.termination;
  EXPECT_NEAR(x[0], 2.0 / 3.0, 1e-4);
  EXPECT_NEAR(x[1], 0.0, 1e-4);
  EXPECT_NEAR(r.objective, 5.0 / 3.0, 1e-4);

  Minimax plain(/*parts=*/false);
  std::vector<double> y = {0.2, 0.8};
  EXPECT_EQ(RunNloptLocal(plain, y, 200).algorithm, "LN_COBYLA");
}

TEST(OptimiserStagesTest, CeresFindsTheUnconstrainedMinimum) {
  Quadratic q(1.5, 1000);  // constraint inactive at (0.3, 0.7)
  std::vector<double> x = {0.9, 0.1};
  q.Evaluate(x);
  const StageReport r = RunCeresStage(q, x, 20);
  ASSERT_TRUE(r.found_feasible) << r.termination;
  EXPECT_NEAR(x[0], 0.3, 1e-4);
  EXPECT_NEAR(x[1], 0.7, 1e-4);
  EXPECT_LT(r.objective, 1e-7);
}

TEST(OptimiserStagesTest, BudgetExhaustionIsAForcedStopMessageNotAnException) {
  Quadratic q(0.8, 5);
  std::vector<double> x = {0.1, 0.1};
  const StageReport r = RunNloptGlobal(q, x, 1000, 1);
  EXPECT_NE(r.termination.find("budget"), std::string::npos) << r.termination;
  EXPECT_LE(r.evaluations, 6);
}

TEST(OptimiserStagesTest, NoFeasiblePointIsReported) {
  Quadratic q(-1.0, 400);  // x0 + x1 <= -1 is impossible on [0, 1]²
  std::vector<double> x = {0.5, 0.5};
  const StageReport global = RunNloptGlobal(q, x, 300, 3);
  EXPECT_FALSE(global.found_feasible);
  EXPECT_TRUE(q.best().empty());
  const StageReport local = RunNloptLocal(q, x, 50);
  EXPECT_FALSE(local.found_feasible);
}

// An evaluation that NLopt reports as roundoff-limited ends the stage with
// that message (NLopt's C++ wrapper turns the exception into a stop and
// rethrows it from optimize()).
class RoundoffLimited final : public Evaluator {
 public:
  RoundoffLimited() : Evaluator(2, 1, 100, 60.0) {}

 protected:
  Evaluation Compute(const std::vector<double>&, bool, bool&) override {
    throw nlopt::roundoff_limited();
  }
};

TEST(OptimiserStagesTest, RoundoffLimitedBecomesAMessage) {
  RoundoffLimited ev;
  std::vector<double> x = {0.5, 0.5};
  const StageReport r = RunNloptLocal(ev, x, 10);
  EXPECT_NE(r.termination.find("roundoff-limited"), std::string::npos) << r.termination;
  EXPECT_FALSE(r.found_feasible);
}

TEST(OptimiserStagesTest, CeresFailureBecomesAMessage) {
  Quadratic q(1.5, 1);  // one evaluation in all: Ceres cannot evaluate its first step
  std::vector<double> x = {0.9, 0.1};
  q.Evaluate(x);
  const StageReport r = RunCeresStage(q, x, 5);
  EXPECT_NE(r.termination.find("FAILURE"), std::string::npos) << r.termination;
  EXPECT_FALSE(r.improved);
}

TEST(OptimiserStagesTest, SameSeedSameResult) {
  Quadratic a(0.8, 600), b(0.8, 600);
  std::vector<double> xa = {0.5, 0.1}, xb = {0.5, 0.1};
  RunNloptGlobal(a, xa, 500, 42);
  RunNloptGlobal(b, xb, 500, 42);
  EXPECT_EQ(xa, xb);
}

}  // namespace
}  // namespace tsm
