#include "tsm/tune/feasibility.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tsm/spec/tuning_spec.h"

namespace tsm {
namespace {

TEST(FeasibilityTest, PaperTaskIsFeasibleAndTheBoxShrinksByEq35) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_tune.json");
  const TuningSetup setup = MakeTuningSetup(spec, 1);
  const FeasibilityReport r = CheckAnalyticFeasibility(setup.problem, setup.options.box);
  ASSERT_TRUE(r.feasible);
  // Δ1 = 3/(k1 − 1) >= 3/59 at k1 <= 60 cannot reach Δ_required ≈ 4.4e-4, so
  // Δ2 must (eq. 35): k2 >= η2 + d̄/Δ^ρ at the smallest ρ of the box.
  EXPECT_FALSE(r.shrunk.empty());
  EXPECT_GT(r.box.at("k2").lo, setup.options.box.at("k2").lo);
  const double beta = setup.options.box.at("beta").hi, eta3 = 0.1;
  const double delta_q = 0.001 / (beta / (beta - eta3) + 1.0);  // eq. (42)
  const double delta_v =
      (beta - eta3) * std::pow(0.01, setup.options.box.at("gamma").lo);  // eq. (41)
  const double k2_min =
      1.0 + 3.0 / std::pow(std::min(delta_q, delta_v), setup.options.box.at("rho").lo);
  EXPECT_NEAR(r.box.at("k2").lo, k2_min, 1e-9 * k2_min);
}

TEST(FeasibilityTest, InfeasibleTaskSaysWhichBoundFailsAndByHowMuch) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_infeasible.json");
  const TuningSetup setup = MakeTuningSetup(spec, 1);
  const FeasibilityReport r = CheckAnalyticFeasibility(setup.problem, setup.options.box);
  ASSERT_FALSE(r.feasible);
  ASSERT_FALSE(r.failures.empty());
  EXPECT_NE(r.failures[0].find("eq. (42)"), std::string::npos) << r.failures[0];
  EXPECT_NE(r.failures[0].find("% over"), std::string::npos) << r.failures[0];
  EXPECT_NE(r.failures[0].find("k2 = 20"), std::string::npos) << r.failures[0];
}

TEST(FeasibilityTest, ASpecBelowTheSimulationsResolutionIsInfeasible) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_tune.json");
  spec.q_error(0) = 1e-15;  // below ε × 3 rad × √N for any step
  const TuningSetup setup = MakeTuningSetup(spec, 1);
  const FeasibilityReport r =
      FeasibleBox(setup.problem, setup.options.box, setup.options.verify_fine);
  ASSERT_FALSE(r.feasible);
  EXPECT_EQ(r.reason, "the accuracy specs are tighter than the simulation can resolve");
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_NE(r.failures[0].find("specs.q_error[0] = 1e-15 rad"), std::string::npos) << r.failures[0];
  EXPECT_NE(r.failures[0].find("machine epsilon"), std::string::npos) << r.failures[0];
  // The committed task is far above it: the analytic check decides.
  const TuningSetup ok = MakeTuningSetup(LoadProblemSpec("problems/yu2005_fig4_tune.json"), 1);
  EXPECT_TRUE(UnresolvableSpecs(ok.problem, ok.options.verify_fine).empty());
  EXPECT_TRUE(FeasibleBox(ok.problem, ok.options.box, ok.options.verify_fine).feasible);
}

}  // namespace
}  // namespace tsm
