#include "tsm/study/convergence_check.h"

#include <gtest/gtest.h>

namespace tsm {
namespace {

MetricConvergence Find(const ConvergenceCheck& c, const std::string& metric, int joint) {
  for (const MetricConvergence& m : c.metrics) {
    if (m.metric == metric && m.joint == joint) return m;
  }
  ADD_FAILURE() << "no metric " << metric;
  return {};
}

TEST(ConvergenceCheckTest, Fig4SettleTimesConvergeUnderStepHalving) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4.json");
  const SpecSimulation coarse = SimulateSpec(spec, "", false);
  const ConvergenceCheck c = CheckConvergence(spec, coarse);
  EXPECT_DOUBLE_EQ(c.dt_half, c.dt / 2.0);
  for (int j = 0; j < 2; ++j) {
    for (const char* m :
         {"settle_time_q", "settle_time_qdot", "reach_time_s", "final_abs_q_error"}) {
      EXPECT_TRUE(Find(c, m, j).converged) << m << " joint " << j;
    }
  }
}

TEST(ConvergenceCheckTest, DiscontinuousLawChatteringIsFlaggedAsNotConverged) {
  // Law (43) in continuous time switches every integration step, so its total
  // variation doubles when the step halves (docs/paper.md, "What the paper does not say").
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig1.json");
  spec.simulation.horizon = 4.0;
  spec.final_window = 1.0;
  const ConvergenceCheck c = CheckConvergence(spec, SimulateSpec(spec, "", false));
  EXPECT_FALSE(Find(c, "chattering_index", 0).converged);
  EXPECT_FALSE(c.all_converged());
}

}  // namespace
}  // namespace tsm
