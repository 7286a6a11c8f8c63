// Simulator runs of the three reaching laws of the paper's Figs. 1–3
// (docs/paper.md table) under fixed-step RK4 and adaptive dopri5: chattering,
// finite-time against asymptotic reaching, disturbance attenuation, and
// dopri5's step floor (forced steps, recovery after one).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "paper_example.h"
#include "tsm/sim/simulator.h"

namespace tsm {
namespace {

using test::Outcome;
using test::V2;

// ----------------------------------------------------------------- helpers

/// Keeps the last observation.
class LastRecord final : public Observer {
 public:
  void Observe(const StepRecord& r) override { last = r; }
  StepRecord last;
};

// ----------------------------------------------------- (d) the three laws

/// |s| at the last observation and the first instants |s| ≤ 1e-1, 1e-2, 1e-3.
class SurfaceProbe final : public Observer {
 public:
  void Observe(const StepRecord& r) override {
    for (int i = 0; i < 2; ++i) {
      last_abs_s[i] = std::fabs(r.s(i));
      for (int b = 0; b < 3; ++b) {
        if (first_entry[i][b] < 0.0 && last_abs_s[i] <= kBands[b]) first_entry[i][b] = r.t;
      }
    }
  }
  static constexpr double kBands[3] = {1e-1, 1e-2, 1e-3};
  double last_abs_s[2] = {0, 0};
  double first_entry[2][3] = {{-1, -1, -1}, {-1, -1, -1}};
};

struct LawRun {
  Outcome outcome;
  SurfaceProbe probe;
};

LawRun RunLaw(std::shared_ptr<const ReachingLaw> law, const SimulationOptions& o,
              bool disturbed = false) {
  LawRun run;
  run.outcome = test::RunWithMetrics(test::PaperLoop(std::move(law), 1.5, disturbed), o,
                                     test::Fig4Thresholds(), {&run.probe});
  return run;
}

// Fig. 1 (eq. 43, k = 10) vs Fig. 3 (eq. 45, k1 = 10, k2 = 30, ρ = 0.2), no
// disturbance, β = 0.5, γ = 1.5: the paper claims intense chattering for the
// first and none for the second. Measured (dt = 1e-4): 6.4e6 / 2.6e6 N·m/s
// vs 54.6 / 105 N·m/s — the latter is the smooth variation of τ itself (the
// step means a continuous law's run records; the sign law's keep each step
// start's torque, its switching).
TEST(SimulatorLawsTest, DiscontinuousLawChattersContinuousLawDoesNot) {
  const LawRun sign = RunLaw(test::Fig1Law(), test::ContinuousOptions());
  const LawRun cont = RunLaw(test::Fig3Law(), test::ContinuousOptions());
  ASSERT_TRUE(sign.outcome.result.ok() && cont.outcome.result.ok());
  EXPECT_EQ(sign.outcome.result.forced_steps, 0);  // rk4 has no step floor
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    const JointMetrics &a = sign.outcome.metrics[i], &b = cont.outcome.metrics[i];
    std::printf(
        "[laws] joint %d chattering_index: discontinuous %.4g, continuous %.4g N·m/s "
        "(ratio %.3g); tau_hf_rms %.4g vs %.4g N·m\n",
        i + 1, a.chattering_index, b.chattering_index, a.chattering_index / b.chattering_index,
        a.tau_hf_rms, b.tau_hf_rms);
    EXPECT_GT(a.chattering_index, 1000.0 * b.chattering_index);
    EXPECT_GT(a.tau_hf_rms, 100.0 * b.tau_hf_rms);
    // Both reach q̃ = 0 in finite time (Figs. 1 and 3): the 0.001 band is held.
    EXPECT_TRUE(a.settle_time_q.has_value());
    EXPECT_TRUE(b.settle_time_q.has_value());
  }
}

// The discontinuous law with adaptive dopri5 and a step floor of 1e-7 s:
// once joint 2 slides (|s| ≤ Δ from 0.133 s) no step meets the tolerance,
// so every step is forced at the floor: forced ≈ (H − t_reach)/min_step.
// The horizon is short to keep the test fast (≈ 1.7e5 forced steps).
TEST(SimulatorLawsTest, DiscontinuousLawWithDopri5TerminatesAndCountsForcedSteps) {
  SimulationOptions o = test::ContinuousOptions(1e-4, IntegratorMethod::kDopri5);
  o.horizon = 0.15;
  o.min_step = 1e-7;
  const LawRun run = RunLaw(test::Fig1Law(), o);
  const SimulationResult& r = run.outcome.result;
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_DOUBLE_EQ(r.t_end, 0.15);
  ASSERT_TRUE(run.outcome.metrics[1].reach_time_s.has_value());
  const double sliding = 0.15 - *run.outcome.metrics[1].reach_time_s;
  std::printf("[laws] dopri5 discontinuous: steps %lld, forced %lld, joint 2 slides %.4f s\n",
              static_cast<long long>(r.steps), static_cast<long long>(r.forced_steps), sliding);
  EXPECT_GT(r.forced_steps, 0);
  EXPECT_GT(r.forced_steps, 0.5 * sliding / o.min_step);
  EXPECT_LT(r.forced_steps, 1.5 * sliding / o.min_step);
  EXPECT_LE(r.forced_steps, r.steps);
  // The same run with rk4 has no forced steps and agrees on the reaching instant.
  const LawRun rk4 = RunLaw(test::Fig1Law(), [&] {
    SimulationOptions f = test::ContinuousOptions();
    f.horizon = 0.15;
    return f;
  }());
  ASSERT_TRUE(rk4.outcome.result.ok());
  EXPECT_EQ(rk4.outcome.result.forced_steps, 0);
  EXPECT_NEAR(*rk4.outcome.metrics[1].reach_time_s, *run.outcome.metrics[1].reach_time_s, 1e-3);
}

// Fig. 2 (eq. 44, ε = 1) "approaching to the TSM is asymptotic" vs Fig. 3's
// finite-time reaching. Signature: the time to go from |s| = b to b/10.
// Finite time (ṡ ∝ −sig(s)^ρ): each decade takes 10^(1−ρ) ≈ 6.3× less than
// the one before. Exponential (ṡ ∝ −s inside the layer): decades take about
// equally long. Measured (dt = 1e-4), first entry into 1e-1, 1e-2, 1e-3:
// Fig. 3 joint 1 0.0551, 0.0591, 0.0598 s; Fig. 2 joint 1 0.3575, 0.5526, 0.7647 s.
//
// |s| at t = 6 s: the boundary layer leaves 2.3e-8 / 1.2e-8, the same at
// dt/2 (a property of the law: as q̃̇ → 0 the approach slows to ṡ ≈ −56 s²).
// The continuous law leaves 4.5e-8 at dt = 1e-4 and 1.0e-8 at dt/2: a
// discretisation residue of a law whose exact |s| is 0 after finite time.
// So at a fixed dt = 1e-4 |s(6)| alone does NOT separate the two laws.
TEST(SimulatorLawsTest, BoundaryLayerApproachIsAsymptoticContinuousIsFiniteTime) {
  SimulationOptions o = test::ContinuousOptions(1e-4), half = test::ContinuousOptions(5e-5);
  const LawRun bl = RunLaw(test::Fig2Law(), o), bl_half = RunLaw(test::Fig2Law(), half);
  const LawRun ct = RunLaw(test::Fig3Law(), o), ct_half = RunLaw(test::Fig3Law(), half);
  for (const LawRun* r : {&bl, &bl_half, &ct, &ct_half}) ASSERT_TRUE(r->outcome.result.ok());
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    const double* tb = bl.probe.first_entry[i];
    const double* tc = ct.probe.first_entry[i];
    for (int b = 0; b < 3; ++b) {
      ASSERT_GE(tb[b], 0.0);
      ASSERT_GE(tc[b], 0.0);
    }
    const double ratio_bl = (tb[2] - tb[1]) / (tb[1] - tb[0]);
    const double ratio_ct = (tc[2] - tc[1]) / (tc[1] - tc[0]);
    std::printf(
        "[laws] joint %d decade ratio: boundary layer %.3f, continuous %.3f "
        "(finite-time theory 10^-(1-ρ) = %.3f); |s(6)| bl %.3e -> %.3e, cont %.3e -> "
        "%.3e (dt -> dt/2)\n",
        i + 1, ratio_bl, ratio_ct, std::pow(10.0, -0.8), bl.probe.last_abs_s[i],
        bl_half.probe.last_abs_s[i], ct.probe.last_abs_s[i], ct_half.probe.last_abs_s[i]);
    EXPECT_LT(ratio_ct, 0.3);
    EXPECT_GT(ratio_bl, 0.8);
    EXPECT_GT(tb[2], 5.0 * tc[2]);  // the boundary layer is slower to reach |s| ≤ 1e-3
    // Boundary layer: |s(6)| is not below 1e-9 and does not depend on the step.
    EXPECT_GT(bl.probe.last_abs_s[i], 1e-9);
    EXPECT_NEAR(bl_half.probe.last_abs_s[i], bl.probe.last_abs_s[i], 0.05 * bl.probe.last_abs_s[i]);
    // Continuous law: the residue shrinks (more than 2×) with the step.
    EXPECT_LT(ct_half.probe.last_abs_s[i], 0.5 * ct.probe.last_abs_s[i]);
  }
}

// Remark 6 / eqs. (33)–(35) with the Fig. 4 disturbance d = 3 sin t and the
// same gain 16: the boundary layer (r = 16 s inside the layer, ε = 1) keeps
// |s| up to Δ1 = 3/(16 − 1) = 0.2; the fractional power keeps it within
// Δ2 = (3/15)^(1/0.2) = 0.00032.
TEST(SimulatorLawsTest, FractionalPowerAttenuatesTheDisturbanceFarBetterThanTheLayer) {
  auto layer = std::make_shared<BoundaryLayerReaching>(V2(16.0, 16.0), V2(1.0, 1.0));
  const Outcome bl = test::RunWithMetrics(test::PaperLoop(layer, 1.48), test::ContinuousOptions());
  const Outcome ct = test::RunWithMetrics(test::Fig4Loop(), test::ContinuousOptions());
  ASSERT_TRUE(bl.result.ok() && ct.result.ok());
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    std::printf(
        "[laws] joint %d final |s| with d = 3 sin t: boundary layer %.4g (Δ1 = 0.2), "
        "continuous %.4g (Δ2 = 0.00032)\n",
        i + 1, bl.metrics[i].final_abs_s, ct.metrics[i].final_abs_s);
    EXPECT_LE(bl.metrics[i].final_abs_s, 0.2);
    EXPECT_GT(bl.metrics[i].final_abs_s, 0.1);  // 3/16 = 0.1875 at the peak of d
    EXPECT_LE(ct.metrics[i].final_abs_s, 0.00032);
    EXPECT_FALSE(bl.metrics[i].settle_time_q.has_value());  // 0.001 is out of its reach
  }
}

// ----------------------------------------------- dopri5 after a forced step

// The boundary-layer law is Lipschitz; a step disturbance at t = 0.3 s is the
// only discontinuity. dopri5 must force a step or two across it and then
// resume adaptive stepping. (Before the fix in the adaptive driver, dopri5
// kept the FSAL derivative from before the forced step, every later try
// failed, and the run degraded to 7e5 forced steps at the floor.)
TEST(SimulatorDopri5Test, RecoversAfterAForcedStep) {
  ClosedLoop loop = test::PaperLoop(test::Fig2Law(), 1.5, /*disturbed=*/false);
  loop.disturbance.signals.push_back(std::make_shared<StepDisturbance>(V2(2.0, 2.0), 0.3));
  SimulationOptions o = test::ContinuousOptions(1e-3, IntegratorMethod::kDopri5);
  o.horizon = 1.0;
  o.min_step = 1e-6;
  LastRecord dop_end, fine_end;
  const SimulationResult r = Simulate(loop, o, {&dop_end});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_GE(r.forced_steps, 1);
  EXPECT_LE(r.forced_steps, 10);
  EXPECT_LT(r.steps, 20000);
  std::printf("[dopri5] step disturbance: steps %lld, forced %lld\n",
              static_cast<long long>(r.steps), static_cast<long long>(r.forced_steps));
  // Same answer as fine RK4.
  SimulationOptions fine = test::ContinuousOptions(1e-5);
  fine.horizon = 1.0;
  ASSERT_TRUE(Simulate(loop, fine, {&fine_end}).ok());
  const StepRecord &a = dop_end.last, &b = fine_end.last;
  ASSERT_DOUBLE_EQ(a.t, 1.0);
  ASSERT_DOUBLE_EQ(b.t, 1.0);
  std::printf("[dopri5] |q - q_rk4(1e-5)| = %.3e, |qdot - qdot_rk4| = %.3e\n",
              (a.q - b.q).cwiseAbs().maxCoeff(), (a.qdot - b.qdot).cwiseAbs().maxCoeff());
  EXPECT_LT((a.q - b.q).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((a.qdot - b.qdot).cwiseAbs().maxCoeff(), 1e-5);
}

}  // namespace
}  // namespace tsm
