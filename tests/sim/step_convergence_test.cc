// Step-halving study on the paper's Fig. 4 loop (paper_example.h): every
// metric at dt and dt/2, in the continuous implementation (RK4, dt = 1e-4 s)
// and the sampled one (1 kHz, sub-step dt = 1e-3 s). docs/paper.md warns that not
// every metric converges under the continuous law; this test prints the
// table, asserts what converges, and says which metrics do not.
//
// Finding (continuous, RK4): on the sliding phase (s ≈ 0, |q̃̇| ~ 3 rad/s)
// fixed-step RK4 on ṡ ∝ −k2 sig(s)^ρ has a spurious equilibrium |s*| ∝ h^(1/(1−ρ))
// = h^1.25 at the step points, where the reaching term k2 |s*|^ρ is tens of
// N·m; the stages inside the step straddle the surface and cancel it. The
// run records each step's RK4-weighted mean torque (the one that moved the
// state), so rms_torque converges; only the joint-2 peak (at the reaching
// instant, 0.7 % per halving) and the torque total variation (grows without
// bound as dt shrinks) do not at the 0.1 % level. In the sampled
// implementation every metric converges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "paper_example.h"

namespace tsm {
namespace {

using test::Outcome;

struct Study {
  std::string name;
  Outcome coarse, fine;
  double dt_coarse, obs_coarse;
};

Study RunStudy(const std::string& name, const SimulationOptions& coarse_options) {
  SimulationOptions fine_options = coarse_options;
  fine_options.dt = coarse_options.dt / 2.0;
  Study s;
  s.name = name;
  s.dt_coarse = coarse_options.dt;
  s.obs_coarse = coarse_options.ObservationInterval();
  s.coarse = test::RunWithMetrics(test::Fig4Loop(), coarse_options);
  s.fine = test::RunWithMetrics(test::Fig4Loop(), fine_options);
  return s;
}

const Study& Continuous() {
  static const Study s = RunStudy("continuous rk4", test::ContinuousOptions(1e-4));
  return s;
}
const Study& Sampled() {
  static const Study s = RunStudy("sampled 1 kHz", test::SampledOptions(1000.0, 1e-3));
  return s;
}

double Rel(double a, double b) { return std::fabs(b - a) / std::max(std::fabs(a), 1e-300); }

// Prints one metric at dt and dt/2 for both joints, with a verdict.
void Row(const Study& s, const char* metric, const std::function<double(const JointMetrics&)>& f) {
  for (int i = 0; i < 2; ++i) {
    const double a = f(s.coarse.metrics[i]), b = f(s.fine.metrics[i]);
    const double rel = Rel(a, b);
    const char* verdict = rel <= 1e-3   ? "converged (<= 0.1 %)"
                          : rel <= 1e-2 ? "converging (<= 1 %)"
                                        : "NOT converged (> 1 %)";
    std::printf("[%s] %-22s joint %d: dt=%-8g %.8g   dt/2: %.8g   rel change %.3e  %s\n",
                s.name.c_str(), metric, i + 1, s.dt_coarse, a, b, rel, verdict);
    ::testing::Test::RecordProperty(s.name + "." + metric + ".joint" + std::to_string(i + 1),
                                    std::to_string(a) + " -> " + std::to_string(b));
  }
}

void PrintTable(const Study& s) {
  auto opt = [](const std::optional<double>& t) { return test::ValueOr(t, NAN); };
  Row(s, "settle_time_q", [&](const JointMetrics& m) { return opt(m.settle_time_q); });
  Row(s, "settle_time_qdot", [&](const JointMetrics& m) { return opt(m.settle_time_qdot); });
  Row(s, "reach_time_s", [&](const JointMetrics& m) { return opt(m.reach_time_s); });
  Row(s, "final_abs_q_error", [](const JointMetrics& m) { return m.final_abs_q_error; });
  Row(s, "final_abs_qdot_error", [](const JointMetrics& m) { return m.final_abs_qdot_error; });
  Row(s, "final_abs_s", [](const JointMetrics& m) { return m.final_abs_s; });
  Row(s, "peak_torque", [](const JointMetrics& m) { return m.peak_torque; });
  Row(s, "rms_torque", [](const JointMetrics& m) { return m.rms_torque; });
  Row(s, "chattering_index", [](const JointMetrics& m) { return m.chattering_index; });
  Row(s, "torque_total_variation", [](const JointMetrics& m) { return m.torque_total_variation; });
  Row(s, "tau_hf_rms", [](const JointMetrics& m) { return m.tau_hf_rms; });
}

// Settle times: ≤ 2 observation intervals (of the coarse run) + 1e-3 s;
// final errors: ≤ 1 % relative (they are max |·| over the final window of a
// quasi-steady tracking error, so they should agree closely).
void ExpectTimesAndFinalErrorsConverge(const Study& s) {
  const double tol_t = 2.0 * s.obs_coarse + 1e-3;
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(s.name + " joint " + std::to_string(i + 1));
    const JointMetrics &a = s.coarse.metrics[i], &b = s.fine.metrics[i];
    ASSERT_TRUE(a.settle_time_q && b.settle_time_q && a.settle_time_qdot && b.settle_time_qdot &&
                a.reach_time_s && b.reach_time_s);
    EXPECT_NEAR(*a.settle_time_q, *b.settle_time_q, tol_t);
    EXPECT_NEAR(*a.settle_time_qdot, *b.settle_time_qdot, tol_t);
    EXPECT_NEAR(*a.reach_time_s, *b.reach_time_s, tol_t);
    EXPECT_LE(Rel(a.final_abs_q_error, b.final_abs_q_error), 1e-2);
    EXPECT_LE(Rel(a.final_abs_qdot_error, b.final_abs_qdot_error), 1e-2);
    EXPECT_LE(Rel(a.final_abs_s, b.final_abs_s), 1e-2);
  }
}

TEST(StepConvergenceTest, ContinuousImplementation) {
  const Study& s = Continuous();
  ASSERT_TRUE(s.coarse.result.ok() && s.fine.result.ok());
  PrintTable(s);
  ExpectTimesAndFinalErrorsConverge(s);
  const JointMetrics *a = s.coarse.metrics.data(), *b = s.fine.metrics.data();
  // Joint 1's peak is |τ(0)| (paper_fig4_test): step-independent. Joint 2's
  // is at the reaching instant, whose steps are halved until their stages
  // resolve the law: measured 1.9e-5 per halving (0.7 % with whole steps).
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(Rel(a[i].peak_torque, b[i].peak_torque), 1e-3) << "joint " << i + 1;
  }
  // The final window is on the smooth part of the run: both converge.
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(Rel(a[i].chattering_index, b[i].chattering_index), 1e-3) << "joint " << i + 1;
    EXPECT_LE(Rel(a[i].tau_hf_rms, b[i].tau_hf_rms), 1e-3) << "joint " << i + 1;
  }
  // RMS of the step-mean torque: measured 2.4e-4 / 4.5e-5 per halving.
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(Rel(a[i].rms_torque, b[i].rms_torque), 1e-3) << "joint " << i + 1;
  }
  std::printf(
      "[continuous rk4] NOT converged at 0.1 %%: torque_total_variation (grows with 1/dt)\n");
}

TEST(StepConvergenceTest, SampledImplementation) {
  const Study& s = Sampled();
  ASSERT_TRUE(s.coarse.result.ok() && s.fine.result.ok());
  PrintTable(s);
  ExpectTimesAndFinalErrorsConverge(s);
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    const JointMetrics &a = s.coarse.metrics[i], &b = s.fine.metrics[i];
    EXPECT_LE(Rel(a.peak_torque, b.peak_torque), 1e-3);
    EXPECT_LE(Rel(a.rms_torque, b.rms_torque), 1e-3);
    // τ changes only at the 1 kHz samples, so its variation is fixed by the
    // sample values: converges. The high-pass filter is discretised on the
    // observation grid (first-order in the sub-step): converges at ≈ 0.3 %.
    EXPECT_LE(Rel(a.chattering_index, b.chattering_index), 1e-3);
    EXPECT_LE(Rel(a.torque_total_variation, b.torque_total_variation), 5e-3);
    EXPECT_LE(Rel(a.tau_hf_rms, b.tau_hf_rms), 1e-2);
  }
}

}  // namespace
}  // namespace tsm
