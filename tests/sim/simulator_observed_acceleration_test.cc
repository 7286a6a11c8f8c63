// What a simulation records as q̈ and τ (src/tsm/sim/simulator.h): the
// plant's acceleration under the applied torque, a continuous RK4 step's
// mean torque and its halving where the stages do not resolve the law,
// checked against steps written out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "paper_example.h"
#include "tsm/sim/simulator.h"
#include "tsm/sim/stage_resolution.h"
#include "tsm/sim/trajectory.h"

// ------------------------------------------------------------ observed q̈

namespace tsm {
namespace {

// Each record's q̈ is the plant acceleration at its (t, q, q̇) under its
// applied τ (ClosedLoop::PlantAcceleration, evaluated independently).
void ExpectObservedAccelerationIsThePlants(const SimulationOptions& o) {
  ClosedLoop loop = test::Fig4Loop();
  loop.plant = loop.plant->WithScaledLinks(test::V2(1.1, 0.9));  // M ≠ M0
  TrajectoryRecorder recorder;
  ASSERT_TRUE(Simulate(loop, o, {&recorder}).ok());
  ASSERT_GT(recorder.records().size(), 10u);
  for (const StepRecord& r : recorder.records()) {
    ASSERT_EQ(r.qddot, loop.PlantAcceleration(r.t, r.q, r.qdot, r.tau)) << "t = " << r.t;
  }
}

// One classical RK4 step of h from (t, q, q̇) written out from the loop's
// law and plant: the state after it and the stages' torques weighted 1, 2,
// 2, 1 (their sum and the weights' sum, so that substeps can be pooled).
struct HandStep {
  Vec q, qdot, weighted_tau;
  double weight;
  std::array<Vec, 4> stage_tau;
  double start_scale() const { return stage_tau[0].cwiseAbs().maxCoeff(); }
};
HandStep Rk4ByHand(const ClosedLoop& loop, double t, const Vec& q, const Vec& v, double h) {
  auto applied = [&](double ti, const Vec& qi, const Vec& vi) {
    return loop.torque_limit.Apply(
        loop.controller->Compute(qi, vi, loop.reference->Evaluate(ti)).tau);
  };
  const Vec tau1 = applied(t, q, v), a1 = loop.PlantAcceleration(t, q, v, tau1);
  const Vec q2 = q + 0.5 * h * v, v2 = v + 0.5 * h * a1;
  const Vec tau2 = applied(t + 0.5 * h, q2, v2),
            a2 = loop.PlantAcceleration(t + 0.5 * h, q2, v2, tau2);
  const Vec q3 = q + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
  const Vec tau3 = applied(t + 0.5 * h, q3, v3),
            a3 = loop.PlantAcceleration(t + 0.5 * h, q3, v3, tau3);
  const Vec q4 = q + h * v3, v4 = v + h * a3;
  const Vec tau4 = applied(t + h, q4, v4), a4 = loop.PlantAcceleration(t + h, q4, v4, tau4);
  return {q + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4),
          v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4),
          tau1 + 2.0 * tau2 + 2.0 * tau3 + tau4,
          6.0,
          {tau1, tau2, tau3, tau4}};
}

void ExpectNearVec(const Vec& a, const Vec& b, double rel) {
  for (int i = 0; i < a.size(); ++i) EXPECT_NEAR(a(i), b(i), rel * (1.0 + std::fabs(b(i))));
}

bool Crosses(const StepRecord& a, const StepRecord& b) {
  for (int i = 0; i < a.s.size(); ++i) {
    if (a.s(i) * b.s(i) < 0.0) return true;
  }
  return false;
}

std::vector<StepRecord> RecordedRun(const ClosedLoop& loop, const SimulationOptions& o) {
  TrajectoryRecorder recorder;
  EXPECT_TRUE(Simulate(loop, o, {&recorder}).ok());
  return recorder.records();
}

ClosedLoop HeavierPlantFig4Loop() {
  ClosedLoop loop = test::Fig4Loop();
  loop.plant = loop.plant->WithScaledLinks(test::V2(1.1, 0.9));  // M ≠ M0
  return loop;
}

// The applied torque at each record's state: the start of the step from it,
// one of the torques the run's resolution scale is the largest of.
std::vector<Vec> StartTorques(const ClosedLoop& loop, const std::vector<StepRecord>& rec) {
  std::vector<Vec> out;
  for (const StepRecord& r : rec) {
    out.push_back(loop.torque_limit.Apply(
        loop.controller->Compute(r.q, r.qdot, loop.reference->Evaluate(r.t)).tau));
  }
  return out;
}

// The continuous RK4 path under a continuous law: each record but the last
// carries the torques of the step that follows it averaged with RK4's
// weights, and q̈ = Δq̇/h; the next record's state is that step. Checked on
// the steps whose stages resolve the law against the largest start torque so
// far, a lower bound of the run's scale; the others are taken in halves
// (next test).
TEST(SimulatorObservedAccelerationTest, ContinuousRk4RecordsTheStepsMeanTorque) {
  SimulationOptions o = test::ContinuousOptions(1e-4);
  o.horizon = 0.5;
  const ClosedLoop loop = HeavierPlantFig4Loop();
  const std::vector<StepRecord> rec = RecordedRun(loop, o);
  ASSERT_EQ(rec.size(), 5001u);
  const std::vector<Vec> start = StartTorques(loop, rec);
  int checked = 0;
  double scale = 0.0;
  for (size_t k = 0; k + 1 < rec.size(); ++k) {
    scale = std::max(scale, start[k].cwiseAbs().maxCoeff());
    SCOPED_TRACE("t = " + std::to_string(rec[k].t));
    const HandStep step = Rk4ByHand(loop, rec[k].t, rec[k].q, rec[k].qdot, o.dt);
    if (!StagesResolve(step.stage_tau, scale)) continue;
    ExpectNearVec(rec[k].tau, step.weighted_tau / step.weight, 1e-9);
    ExpectNearVec(rec[k + 1].q, step.q, 1e-9);
    ExpectNearVec(rec[k + 1].qdot, step.qdot, 1e-9);
    ExpectNearVec(rec[k].qddot, (rec[k + 1].qdot - rec[k].qdot) / o.dt, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 300);
  // The last record has no step after it: the law's own torque there.
  const StepRecord& last = rec.back();
  EXPECT_EQ(last.tau, start.back());
  EXPECT_EQ(last.qddot, loop.PlantAcceleration(last.t, last.q, last.qdot, start.back()));
}

// One step from (t, q, v) taken as the simulator documents it: a piece whose
// stages do not resolve the law against `scale` (raised by each piece's start
// torque) is taken again as two halves, down to h/32. Accumulates the pieces'
// RK4-weighted torques times their durations; counts the pieces.
struct HalvedStep {
  Vec q, v, tau_time;
  double scale;
  int pieces = 0;
};
void HalveByHand(const ClosedLoop& loop, double t, double h, int halvings, HalvedStep& s) {
  const HandStep step = Rk4ByHand(loop, t, s.q, s.v, h);
  s.scale = std::max(s.scale, step.start_scale());
  if (halvings == 5 || StagesResolve(step.stage_tau, s.scale)) {
    s.q = step.q;
    s.v = step.qdot;
    s.tau_time += h * step.weighted_tau / step.weight;
    ++s.pieces;
    return;
  }
  HalveByHand(loop, t, h / 2.0, halvings + 1, s);
  HalveByHand(loop, t + h / 2.0, h / 2.0, halvings + 1, s);
}

// The reaching instant: the first step whose stages do not resolve the law
// is the one into s = 0, taken in halves where its stages straddle the
// surface, its record's torque the pieces' mean by duration. The loop: Fig.
// 4's plant and reference, a constant disturbance at the bound (the tuner's
// "constant_minus_bound" scenario) and gains the paper task's tuning found
// (ρ = 0.064: the reaching term is almost a switch). No earlier step was
// halved, so the run's scale there is the largest start torque so far.
TEST(SimulatorObservedAccelerationTest, ContinuousRk4TakesAnUnresolvedStepAgainInHalves) {
  SimulationOptions o = test::ContinuousOptions(5e-4);
  o.horizon = 1.0;
  ClosedLoop loop = test::Fig4Loop();
  loop.disturbance.signals = {std::make_shared<ConstantDisturbance>(test::V2(-3.0, -3.0))};
  loop.controller = std::make_shared<TsmController>(
      test::PaperPlant(), SlidingSurface(test::V2(0.252, 0.252), test::V2(1.118, 1.118)),
      std::make_shared<ContinuousReaching>(ContinuousGains{
          test::V2(1.873, 1.873), test::V2(6.059, 6.059), test::V2(0.0644, 0.0644)}));
  const std::vector<StepRecord> rec = RecordedRun(loop, o);
  const std::vector<Vec> start = StartTorques(loop, rec);
  size_t k = 0;
  double scale = 0.0;
  for (; k + 1 < rec.size(); ++k) {
    scale = std::max(scale, start[k].cwiseAbs().maxCoeff());
    const HandStep step = Rk4ByHand(loop, rec[k].t, rec[k].q, rec[k].qdot, o.dt);
    if (!StagesResolve(step.stage_tau, scale)) break;
  }
  ASSERT_LT(k + 2, rec.size()) << "every step resolves the law";
  EXPECT_TRUE(Crosses(rec[k], rec[k + 1]) || Crosses(rec[k + 1], rec[k + 2])) << rec[k].t;
  HalvedStep halved{rec[k].q, rec[k].qdot, Vec::Zero(2), scale};
  HalveByHand(loop, rec[k].t, o.dt, 0, halved);
  EXPECT_GT(halved.pieces, 2);
  ExpectNearVec(rec[k + 1].q, halved.q, 1e-9);
  ExpectNearVec(rec[k + 1].qdot, halved.v, 1e-9);
  ExpectNearVec(rec[k].tau, halved.tau_time / o.dt, 1e-9);
  // The step taken whole lands elsewhere, by far more than the match above.
  const HandStep whole = Rk4ByHand(loop, rec[k].t, rec[k].q, rec[k].qdot, o.dt);
  EXPECT_GT((whole.qdot - halved.v).norm(), 1e-7);
}

// A switching law (sign) keeps the torque at each step's start: the plant's
// q̈ there under it, as in the sampled path.
TEST(SimulatorObservedAccelerationTest, ContinuousRk4WithSwitchingLawRecordsStepStarts) {
  SimulationOptions o = test::ContinuousOptions(1e-3);
  o.horizon = 0.5;
  ClosedLoop loop = test::PaperLoop(test::Fig1Law());
  loop.plant = loop.plant->WithScaledLinks(test::V2(1.1, 0.9));
  for (const StepRecord& r : RecordedRun(loop, o)) {
    ASSERT_EQ(r.qddot, loop.PlantAcceleration(r.t, r.q, r.qdot, r.tau)) << "t = " << r.t;
  }
}

TEST(SimulatorObservedAccelerationTest, Adaptive) {
  SimulationOptions o = test::ContinuousOptions(1e-3, IntegratorMethod::kDopri5);
  o.horizon = 0.086;  // 1.7e5 steps: from about 0.08 s on the law is stiff and the steps collapse
  ExpectObservedAccelerationIsThePlants(o);
}

TEST(SimulatorObservedAccelerationTest, SampledWithSubsteps) {
  SimulationOptions o = test::SampledOptions(250.0, 1.5e-3);
  o.horizon = 0.5023;
  o.noise_sigma_q = test::V2(1e-5, 1e-5);
  ExpectObservedAccelerationIsThePlants(o);
}

}  // namespace
}  // namespace tsm
