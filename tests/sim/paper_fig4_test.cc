// The paper's Fig. 4 (Section 5; docs/paper.md "The paper's Section 5 example")
// in the continuous implementation, RK4, dt = 1e-4 s.
//
// Paper, Section 5 text: "the control objectives for the angular position
// tracking q̃ and the angular velocity tracking q̃̇ are achieved at t = 2.56 s
// and t = 2.6 s respectively"; "the region Δ in (47) is reached at
// t = 0.385 s". The paper does not say which γ ≤ 1.48 it used (docs/paper.md), so
// γ ∈ {1.40, 1.45, 1.48} is swept and the best match is reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "paper_example.h"
#include "tsm/sim/trajectory.h"

namespace tsm {
namespace {

using test::Outcome;

constexpr double kPaperSettleQ = 2.56;      // [s], paper Section 5
constexpr double kPaperSettleQdot = 2.6;    // [s], paper Section 5
constexpr double kPaperReachDelta = 0.385;  // [s], paper Section 5 (not asserted, see below)

const Outcome& Fig4Run(double gamma) {
  static std::map<double, Outcome> cache;
  auto it = cache.find(gamma);
  if (it == cache.end()) {
    it =
        cache.emplace(gamma, test::RunWithMetrics(test::Fig4Loop(gamma), test::ContinuousOptions()))
            .first;
  }
  return it->second;
}

double RelErr(const std::optional<double>& t, double paper) {
  return t ? std::fabs(*t - paper) / paper : INFINITY;
}

// Largest relative deviation from the paper over both joints and both times.
double WorstRelErr(const Outcome& o) {
  double worst = 0.0;
  for (const JointMetrics& m : o.metrics) {
    worst = std::max({worst, RelErr(m.settle_time_q, kPaperSettleQ),
                      RelErr(m.settle_time_qdot, kPaperSettleQdot)});
  }
  return worst;
}

TEST(PaperFig4Test, SettleTimesMatchThePaperWithinOnePercent) {
  const Outcome& o = Fig4Run(1.48);
  ASSERT_TRUE(o.result.ok()) << o.result.message;
  ASSERT_EQ(o.metrics.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    const JointMetrics& m = o.metrics[i];
    ASSERT_TRUE(m.settle_time_q && m.settle_time_qdot && m.reach_time_s);
    EXPECT_NEAR(*m.settle_time_q, kPaperSettleQ, 0.01 * kPaperSettleQ);
    EXPECT_NEAR(*m.settle_time_qdot, kPaperSettleQdot, 0.01 * kPaperSettleQdot);
    // The paper's order of events: |s| ≤ Δ first, then |q̃| ≤ 0.001, then |q̃̇| ≤ 0.01.
    EXPECT_LT(*m.reach_time_s, *m.settle_time_q);
    EXPECT_LT(*m.settle_time_q, *m.settle_time_qdot);
    // The design targets hold over the final window (misprint 3 reading, eq. 47).
    EXPECT_LE(m.final_abs_q_error, 0.001);
    EXPECT_LE(m.final_abs_qdot_error, 0.01);
    EXPECT_LE(m.final_abs_s, 0.00032);
    std::printf(
        "[fig4 γ=1.48 joint %d] settle_q = %.5f s (paper 2.56), settle_qdot = %.5f s "
        "(paper 2.6), reach |s|<=Δ = %.5f s (paper %.3f)\n",
        i + 1, *m.settle_time_q, *m.settle_time_qdot, *m.reach_time_s, kPaperReachDelta);
  }
  // Measured: reach |s| ≤ Δ held from 0.080 s (joint 1) and 0.0585 s (joint 2),
  // far earlier than the paper's 0.385 s. Not asserted: the paper does not say
  // how it defined or measured that instant.
  RecordProperty("reach_time_s_joint1", std::to_string(*o.metrics[0].reach_time_s));
  RecordProperty("reach_time_s_joint2", std::to_string(*o.metrics[1].reach_time_s));
}

TEST(PaperFig4Test, GammaSweepReportsBestMatch) {
  double best_gamma = 0.0, best_err = INFINITY;
  for (double gamma : {1.40, 1.45, 1.48}) {
    const Outcome& o = Fig4Run(gamma);
    ASSERT_TRUE(o.result.ok()) << o.result.message;
    const double err = WorstRelErr(o);
    std::printf(
        "[fig4 sweep] γ = %.2f: settle_q = %.4f / %.4f s, settle_qdot = %.4f / %.4f s, "
        "worst deviation from paper = %.2f %%\n",
        gamma, test::ValueOr(o.metrics[0].settle_time_q), test::ValueOr(o.metrics[1].settle_time_q),
        test::ValueOr(o.metrics[0].settle_time_qdot), test::ValueOr(o.metrics[1].settle_time_qdot),
        100.0 * err);
    char key[32];
    std::snprintf(key, sizeof key, "worst_rel_err_gamma_%.2f", gamma);
    RecordProperty(key, std::to_string(err));
    if (err < best_err) {
      best_err = err;
      best_gamma = gamma;
    }
  }
  std::printf("[fig4 sweep] best γ = %.2f (worst deviation %.2f %%)\n", best_gamma,
              100.0 * best_err);
  RecordProperty("best_gamma", std::to_string(best_gamma));
  // The paper's design bound is γ ≤ 1.48 (eq. 41); its times are matched best
  // at the bound itself, and within 1 % only there.
  EXPECT_DOUBLE_EQ(best_gamma, 1.48);
  EXPECT_LE(WorstRelErr(Fig4Run(1.48)), 0.01);
  EXPECT_GT(WorstRelErr(Fig4Run(1.40)), 0.01);
}

// The torque at t = 0 by hand from eq. (24) with the signed power (misprint 1):
// e = [3, 3], ė = −q̇_d(0) = −[0.9, 2], q̈_d(0) = 0,
// s = e + β sig(ė)^γ, v = −(k1 s + k2 sig(s)^ρ) − sig(ė)^(2−γ)/(βγ),
// τ = M0 v + G0 with M0 = diag(32, 13.2), G0 = [0, 9.8·13.2·3].
// docs/paper.md: "the paper's gains ask for close to 2 kN·m on joint 1 at t = 0",
// and that is the run's peak.
TEST(PaperFig4Test, InitialTorqueIsThePeakAndMatchesEq24ByHand) {
  const double beta = 0.5, gamma = 1.48, k = 16.0, rho = 0.2;
  auto tau0 = [&](double edot0, double m, double gravity) {
    const double s = 3.0 - beta * std::pow(-edot0, gamma);  // ė < 0
    const double v =
        -(k * s + k * std::pow(s, rho)) + std::pow(-edot0, 2.0 - gamma) / (beta * gamma);
    return m * v + gravity;
  };
  const double tau1 = tau0(-0.9, 18.8 + 13.2, 0.0);
  const double tau2 = tau0(-2.0, 13.2, 9.8 * 13.2 * 3.0);

  const ClosedLoop loop = test::Fig4Loop();
  const Vec tau = loop.controller->Compute(loop.q0, loop.qdot0, loop.reference->Evaluate(0.0)).tau;
  EXPECT_NEAR(tau(0), tau1, 1e-9 * std::fabs(tau1));
  EXPECT_NEAR(tau(1), tau2, 1e-9 * std::fabs(tau2));
  EXPECT_GT(std::fabs(tau1), 1800.0);
  EXPECT_LT(std::fabs(tau1), 2000.0);
  // The run records each step's mean torque: the peak is the first step's,
  // within what τ falls in 1e-4 s (≈ 13 kN·m/s, the next records' slope).
  const Outcome o = test::RunWithMetrics(loop, test::ContinuousOptions(), test::Fig4Thresholds());
  ASSERT_TRUE(o.result.ok());
  EXPECT_LE(o.metrics[0].peak_torque, std::fabs(tau1));
  EXPECT_NEAR(o.metrics[0].peak_torque, std::fabs(tau1), 1e-3 * std::fabs(tau1));
}

}  // namespace
}  // namespace tsm
