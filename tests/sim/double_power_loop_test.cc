// The double-power reaching law (control/reaching_laws/double_power.h) in
// the closed loop of the paper's Section 5 plant (docs/paper.md):
// - on the Fig. 3 task (no disturbance, β = 0.5, γ = 1.5) s reaches small
//   bands in finite time;
// - on the Fig. 4 task (d = 3 sin t, Fig. 4 gains, α = 1.5) s stays within
//   Δ2 = 0.00032 of eq. (35) (eq. 47): the α term has the sign of s, so
//   s r(s) ≥ k2 |s|^(1+ρ) and the argument of eq. (35) carries over, although
//   the descriptor does not claim the paper's bounds for this law.
#include <gtest/gtest.h>

#include <string>

#include "paper_example.h"
#include "tsm/control/reaching_laws/double_power.h"

namespace tsm {
namespace {

using test::V2;

std::shared_ptr<const ReachingLaw> DoublePowerLaw(double k1, double k2) {
  return std::make_shared<DoublePowerReaching>(
      DoublePowerGains{V2(k1, k1), V2(1.5, 1.5), V2(k2, k2), V2(0.2, 0.2)});
}

// The instant after which |s| stays below `band` on each joint (RK4, dt = 1e-5).
std::vector<std::optional<double>> ReachTimes(const ClosedLoop& loop, double band, double horizon) {
  MetricThresholds th = test::Fig4Thresholds();
  th.s_band = V2(band, band);
  SimulationOptions o = test::ContinuousOptions(1e-5);
  o.horizon = horizon;
  const test::Outcome out = test::RunWithMetrics(loop, o, th);
  EXPECT_TRUE(out.result.ok()) << out.result.message;
  return {out.metrics[0].reach_time_s, out.metrics[1].reach_time_s};
}

TEST(DoublePowerLoopTest, ReachesSmallBandsInFiniteTime) {
  // Fig. 3 gains k1 = 10, k2 = 30, ρ = 0.2 with α = 1.5 (problems/yu2005_double_power.json).
  const ClosedLoop loop = test::PaperLoop(DoublePowerLaw(10.0, 30.0), 1.5, false);
  const auto coarse = ReachTimes(loop, 1e-2, 3.0);
  const auto fine = ReachTimes(loop, 1e-4, 3.0);
  for (int j = 0; j < 2; ++j) {
    SCOPED_TRACE("joint " + std::to_string(j + 1));
    ASSERT_TRUE(coarse[j] && fine[j]);
    // Finite time: from 1e-2 to 1e-4 within a few milliseconds, where an
    // exponential approach takes as long again as to 1e-2 (the paper
    // report's finite-time table for (44)).
    EXPECT_LT(*fine[j] - *coarse[j], 0.005);
    EXPECT_LT(*fine[j], 0.5);
  }
}

TEST(DoublePowerLoopTest, StaysWithinDelta2UnderTheFig4Disturbance) {
  // Fig. 4 gains k1 = k2 = 16, ρ = 0.2 with α = 1.5, γ = 1.48; Δ2 = 0.00032 (eq. 47).
  const auto t = ReachTimes(test::PaperLoop(DoublePowerLaw(16.0, 16.0)), 0.00032, 6.0);
  for (int j = 0; j < 2; ++j) {
    ASSERT_TRUE(t[j]) << "joint " << j + 1;
    EXPECT_LT(*t[j], 1.0) << "joint " << j + 1;
  }
}

}  // namespace
}  // namespace tsm
