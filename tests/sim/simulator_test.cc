// Simulator behaviour (src/tsm/sim/simulator.h): failure statuses, the three
// reaching laws of the paper's Figs. 1–3 (docs/paper.md table), the sampled
// implementation (zero-order hold, measurement noise, torque limit), dopri5's
// step floor, and concurrent runs on one shared ClosedLoop.
#include "tsm/sim/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "paper_example.h"
#include "tsm/common/error.h"
#include "tsm/reference/tabulated_reference.h"
#include "tsm/sim/stage_resolution.h"
#include "tsm/sim/trajectory.h"

namespace tsm {
namespace {

using test::Outcome;
using test::V2;

// ----------------------------------------------------------------- helpers

/// Fails the test on any non-finite value an observer is shown.
class FiniteObserver final : public Observer {
 public:
  void Observe(const StepRecord& r) override {
    ++count;
    last_t = r.t;
    const bool finite = std::isfinite(r.t) && r.q.allFinite() && r.qdot.allFinite() &&
                        r.e.allFinite() && r.edot.allFinite() && r.s.allFinite() &&
                        r.tau_cmd.allFinite() && r.tau.allFinite() && r.disturbance.allFinite() &&
                        r.ref.q.allFinite();
    if (!finite) ++non_finite;
  }
  long count = 0, non_finite = 0;
  double last_t = -1.0;
};

/// A signal that turns NaN (or inf) from t_bad on.
class PoisonSignal final : public DisturbanceSignal {
 public:
  PoisonSignal(double t_bad, double poison) : t_bad_(t_bad), poison_(poison) {}
  int dof() const override { return 2; }
  Vec Evaluate(double t) const override { return Vec::Constant(2, t >= t_bad_ ? poison_ : 0.0); }
  Vec Bound() const override { return Vec::Constant(2, std::numeric_limits<double>::infinity()); }

 private:
  double t_bad_, poison_;
};

/// Keeps the last observation.
class LastRecord final : public Observer {
 public:
  void Observe(const StepRecord& r) override { last = r; }
  StepRecord last;
};

/// a·exp(λ t) per joint: an unbounded disturbance.
class ExponentialSignal final : public DisturbanceSignal {
 public:
  ExponentialSignal(double a, double lambda) : a_(a), lambda_(lambda) {}
  int dof() const override { return 2; }
  Vec Evaluate(double t) const override { return Vec::Constant(2, a_ * std::exp(lambda_ * t)); }
  Vec Bound() const override { return Vec::Constant(2, std::numeric_limits<double>::infinity()); }

 private:
  double a_, lambda_;
};

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// ------------------------------------------------------ (c) failure statuses

// An unbounded torque-level disturbance τ_d = 1e3 e^(10 t) N·m outgrows the
// law's polynomial feedback: |q̇| passes divergence_limit = 1e6 at t ≈ 1.82 s
// (measured). (A constant 1e9 N·m does not diverge: the loop holds a huge
// but bounded error, |q̇| ≈ 5e4 rad/s, until t = 6 s.)
TEST(SimulatorFailureTest, UnboundedTorqueDisturbanceDiverges) {
  ClosedLoop loop = test::Fig4Loop();
  loop.disturbance.level = DisturbanceLevel::kTorque;
  loop.disturbance.signals = {std::make_shared<ExponentialSignal>(1e3, 10.0)};
  FiniteObserver obs;
  const auto start = std::chrono::steady_clock::now();
  const SimulationResult r = Simulate(loop, test::ContinuousOptions(), {&obs});
  EXPECT_LT(Seconds(start), 30.0);  // returns, and promptly
  EXPECT_EQ(r.status, SimulationStatus::kDiverged) << r.message;
  EXPECT_NE(r.message.find("divergence_limit"), std::string::npos) << r.message;
  EXPECT_GT(r.t_end, 1.0);
  EXPECT_LT(r.t_end, 3.0);
  EXPECT_EQ(obs.non_finite, 0);
  EXPECT_DOUBLE_EQ(obs.last_t, r.t_end);
  EXPECT_EQ(ToString(r.status), "diverged");
}

// A huge constant torque disturbance (1e12 N·m) diverges within the first step.
TEST(SimulatorFailureTest, HugeConstantTorqueDisturbanceDivergesAtOnce) {
  ClosedLoop loop = test::Fig4Loop();
  loop.disturbance.level = DisturbanceLevel::kTorque;
  loop.disturbance.signals = {std::make_shared<ConstantDisturbance>(V2(1e12, 1e12))};
  FiniteObserver obs;
  const SimulationResult r = Simulate(loop, test::ContinuousOptions(), {&obs});
  EXPECT_EQ(r.status, SimulationStatus::kDiverged) << r.message;
  EXPECT_DOUBLE_EQ(r.t_end, 0.0);
  EXPECT_EQ(obs.count, 1);
  EXPECT_EQ(obs.non_finite, 0);
}

// A nominal model 100× the plant makes the 1 kHz sampled loop's gain 100×
// too large: the discrete-time loop is unstable (the continuous one is not).
TEST(SimulatorFailureTest, SampledLoopWithNominalModelFarFromPlantDiverges) {
  ClosedLoop loop = test::Fig4Loop();
  std::shared_ptr<const Manipulator> heavy = test::PaperPlant()->WithScaledLinks(V2(100, 100));
  loop.controller =
      std::make_shared<TsmController>(heavy, loop.controller->surface(), test::Fig4Law());
  FiniteObserver obs;
  const SimulationResult r = Simulate(loop, test::SampledOptions(), {&obs});
  EXPECT_EQ(r.status, SimulationStatus::kDiverged) << r.message;
  EXPECT_LT(r.t_end, 0.1);
  EXPECT_GT(obs.count, 0);
  EXPECT_EQ(obs.non_finite, 0);
}

TEST(SimulatorFailureTest, TinyDivergenceLimitStopsAfterTheFirstStep) {
  SimulationOptions o = test::ContinuousOptions();
  o.divergence_limit = 1.0;  // |q0| = 3 already exceeds it
  FiniteObserver obs;
  const SimulationResult r = Simulate(test::Fig4Loop(), o, {&obs});
  EXPECT_EQ(r.status, SimulationStatus::kDiverged);
  EXPECT_EQ(obs.count, 1);  // only t = 0; nothing past the failing step
  EXPECT_DOUBLE_EQ(r.t_end, 0.0);
  EXPECT_FALSE(r.ok());
}

// An observer that is done at a given instant ends the run there.
class DoneAt final : public Observer {
 public:
  explicit DoneAt(double t) : t_(t) {}
  void Observe(const StepRecord& r) override {
    ++count;
    last = r.t;
  }
  bool Done() const override { return last >= t_; }
  int count = 0;
  double last = -1.0;

 private:
  double t_;
};

TEST(SimulatorTest, AnObserverThatIsDoneStopsTheRun) {
  for (const SimulationOptions& o : {test::ContinuousOptions(), test::SampledOptions()}) {
    const Implementation impl = o.implementation;
    DoneAt done(0.25);
    FiniteObserver other;
    const SimulationResult r = Simulate(test::Fig4Loop(), o, {&done, &other});
    EXPECT_EQ(r.status, SimulationStatus::kStopped) << ToString(impl);
    EXPECT_EQ(ToString(r.status), "stopped");
    EXPECT_FALSE(r.ok());
    EXPECT_GE(r.t_end, 0.25);
    EXPECT_LT(r.t_end, 0.25 + o.dt + 1e-12);
    EXPECT_EQ(other.count, done.count);  // every observer saw the last observation
  }
}

TEST(SimulatorFailureTest, NaNDisturbanceEndsNonFiniteWithoutShowingNaN) {
  for (Implementation impl : {Implementation::kContinuous, Implementation::kSampled}) {
    SCOPED_TRACE(ToString(impl));
    ClosedLoop loop = test::Fig4Loop();
    loop.disturbance.signals.push_back(
        std::make_shared<PoisonSignal>(0.5, std::numeric_limits<double>::quiet_NaN()));
    const SimulationOptions o =
        impl == Implementation::kContinuous ? test::ContinuousOptions() : test::SampledOptions();
    FiniteObserver obs;
    MetricsAccumulator acc(test::Fig4Thresholds(), loop.torque_limit, o.horizon);
    const SimulationResult r = Simulate(loop, o, {&obs, &acc});
    EXPECT_EQ(r.status, SimulationStatus::kNonFinite) << r.message;
    EXPECT_EQ(ToString(r.status), "non_finite");
    EXPECT_EQ(obs.non_finite, 0);
    EXPECT_GE(r.t_end, 0.5 - 2e-3);
    EXPECT_LT(r.t_end, 0.5);  // the state at the first poisoned step is not observed
    // The run ended early: no settle times even for bands held until then.
    for (const JointMetrics& m : acc.Finish(r.ok())) EXPECT_FALSE(m.settle_time_q.has_value());
  }
}

TEST(SimulatorFailureTest, InfiniteDisturbanceEndsNonFiniteOrDiverged) {
  ClosedLoop loop = test::Fig4Loop();
  loop.disturbance.signals.push_back(
      std::make_shared<PoisonSignal>(0.2, std::numeric_limits<double>::infinity()));
  FiniteObserver obs;
  const SimulationResult r = Simulate(loop, test::ContinuousOptions(), {&obs});
  EXPECT_TRUE(r.status == SimulationStatus::kNonFinite || r.status == SimulationStatus::kDiverged)
      << ToString(r.status);
  EXPECT_LT(r.t_end, 0.2);
  EXPECT_EQ(obs.non_finite, 0);
}

TEST(SimulatorFailureTest, StepLimit) {
  SimulationOptions o = test::ContinuousOptions();
  o.max_steps = 100;
  const SimulationResult r = Simulate(test::Fig4Loop(), o, {});
  EXPECT_EQ(r.status, SimulationStatus::kStepLimit);
  EXPECT_NEAR(r.t_end, 100 * 1e-4, 1e-12);
}

TEST(SimulatorFailureTest, InvalidOptionsThrow) {
  const ClosedLoop loop = test::Fig4Loop();
  SimulationOptions o = test::ContinuousOptions();
  o.dt = 0.0;
  EXPECT_THROW(Simulate(loop, o, {}), InvalidArgument);
  o = test::ContinuousOptions(1e-4, IntegratorMethod::kDopri5);
  o.min_step = 1e-4;  // must be below dt
  EXPECT_THROW(Simulate(loop, o, {}), InvalidArgument);
  o = test::SampledOptions(0.1);  // no sample within 6 s
  EXPECT_THROW(Simulate(loop, o, {}), InvalidArgument);
}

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
// resume adaptive stepping. (Before the fix in simulator.cc, dopri5 kept the
// FSAL derivative from before the forced step, every later try failed, and
// the run degraded to 7e5 forced steps at the floor.)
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

// --------------------------------------------------- (e) sampled implementation

// 1 kHz with sub-step dt = 2.5e-4: four observations per sample period, and
// the applied τ is the same at all four (zero-order hold).
TEST(SimulatorSampledTest, TorqueIsHeldBetweenSamples) {
  SimulationOptions o = test::SampledOptions(1000.0, 2.5e-4);
  o.horizon = 0.5;
  EXPECT_DOUBLE_EQ(o.ObservationInterval(), 2.5e-4);
  TrajectoryRecorder rec;
  const SimulationResult r = Simulate(test::Fig4Loop(), o, {&rec});
  ASSERT_TRUE(r.ok()) << r.message;
  const auto& rs = rec.records();
  ASSERT_EQ(rs.size(), 2001u);  // 500 periods × 4 + the final instant
  int changes = 0;
  for (size_t k = 0; k + 1 < rs.size(); ++k) {
    EXPECT_NEAR(rs[k].t, 2.5e-4 * k, 1e-12);
    const size_t sample = k / 4 * 4;  // the record at the start of this period
    EXPECT_EQ(rs[k].tau, rs[sample].tau) << "t = " << rs[k].t;
    EXPECT_EQ(rs[k].tau_cmd, rs[sample].tau_cmd) << "t = " << rs[k].t;
    if (k % 4 == 0 && k > 0 && rs[k].tau != rs[k - 1].tau) ++changes;
  }
  EXPECT_GT(changes, 490);  // and it does change at (nearly) every sample
  // The state itself moves within a period (the plant is integrated).
  EXPECT_NE(rs[1].q, rs[0].q);
}

// A one-sample delay in a closed loop: the torque applied over sample k is
// the one the law computed at sample k − 1, and zero over the first sample
// (tests/sim/controller_hardware_test.cc checks the pieces on their own).
TEST(SimulatorSampledTest, OneSampleDelayAppliesTheCommandOneSampleLate) {
  SimulationOptions o = test::SampledOptions(1000.0, 1e-3);
  o.horizon = 0.2;
  o.hardware.delay_samples = 1;
  TrajectoryRecorder rec;
  const SimulationResult r = Simulate(test::Fig4Loop(), o, {&rec});
  ASSERT_TRUE(r.ok()) << r.message;
  const auto& rs = rec.records();
  ASSERT_EQ(rs.size(), 201u);  // one observation per sample and the final instant
  EXPECT_EQ(rs[0].tau, Vec::Zero(2));
  EXPECT_NE(rs[0].tau_cmd, Vec::Zero(2));
  for (size_t k = 1; k < rs.size(); ++k) EXPECT_EQ(rs[k].tau, rs[k - 1].tau_cmd) << k;
}

// Half a sample of delay, with two substeps per sample: the command of
// sample k is applied from the midpoint of its interval, so the first half
// of each interval still holds the previous command.
TEST(SimulatorSampledTest, HalfASampleOfDelaySwitchesTheTorqueAtTheIntervalsMidpoint) {
  SimulationOptions o = test::SampledOptions(1000.0, 5e-4);
  o.horizon = 0.2;
  o.hardware.delay_samples = 0.5;
  TrajectoryRecorder rec;
  ASSERT_TRUE(Simulate(test::Fig4Loop(), o, {&rec}).ok());
  const auto& rs = rec.records();
  ASSERT_EQ(rs.size(), 401u);  // the sample instants, the midpoints and the end
  EXPECT_EQ(rs[0].tau, Vec::Zero(2));
  for (size_t k = 0; k + 1 < rs.size(); k += 2) {
    if (k > 0) {
      EXPECT_EQ(rs[k].tau, rs[k - 2].tau_cmd) << k;
    }
    EXPECT_EQ(rs[k + 1].tau, rs[k].tau_cmd) << k;
  }
}

// The switch inside a substep (one substep per sample) against the switch at
// a substep's end (two): the same torque history, up to RK4's error; and the
// fraction matters, a whole sample more or less moves the state much more.
TEST(SimulatorSampledTest, AFractionalDelaySplitsTheSubstepItFallsIn) {
  const auto final_q = [](double delay, double dt) {
    SimulationOptions o = test::SampledOptions(1000.0, dt);
    o.horizon = 0.3;
    o.hardware.delay_samples = delay;
    TrajectoryRecorder rec;
    EXPECT_TRUE(Simulate(test::Fig4Loop(), o, {&rec}).ok());
    return Vec(rec.records().back().q);
  };
  const Vec split = final_q(0.5, 1e-3), at_end = final_q(0.5, 5e-4);
  const double agree = (split - at_end).norm();
  EXPECT_LT(agree, 1e-6);
  EXPECT_GT((final_q(0.0, 1e-3) - split).norm(), 100.0 * agree);
  EXPECT_GT((final_q(1.0, 1e-3) - split).norm(), 100.0 * agree);
}

// A delay in seconds is that many samples of the rate.
TEST(SimulatorSampledTest, ADelayInSecondsIsThatManySamples) {
  SimulationOptions a = test::SampledOptions(1000.0, 1e-3), b = a;
  a.horizon = b.horizon = 0.1;
  a.hardware.delay_samples = 2.0;
  b.hardware.delay_seconds = 2e-3;
  TrajectoryRecorder ra, rb;
  ASSERT_TRUE(Simulate(test::Fig4Loop(), a, {&ra}).ok());
  ASSERT_TRUE(Simulate(test::Fig4Loop(), b, {&rb}).ok());
  ASSERT_EQ(ra.records().size(), rb.records().size());
  for (size_t k = 0; k < ra.records().size(); ++k)
    EXPECT_EQ(ra.records()[k].tau, rb.records()[k].tau);
}

SimulationOptions NoisyOptions(std::uint64_t seed) {
  SimulationOptions o = test::SampledOptions(1000.0, 1e-3);
  o.noise_sigma_q = V2(1e-4, 1e-4);
  o.noise_sigma_qdot = V2(1e-3, 1e-3);
  o.noise_seed = seed;
  return o;
}

bool SameMetrics(const JointMetrics& a, const JointMetrics& b) {
  return a.settle_time_q == b.settle_time_q && a.settle_time_qdot == b.settle_time_qdot &&
         a.reach_time_s == b.reach_time_s && a.final_abs_q_error == b.final_abs_q_error &&
         a.final_abs_qdot_error == b.final_abs_qdot_error && a.final_abs_s == b.final_abs_s &&
         a.max_abs_q_error == b.max_abs_q_error && a.max_abs_qdot_error == b.max_abs_qdot_error &&
         a.peak_torque == b.peak_torque && a.rms_torque == b.rms_torque &&
         a.chattering_index == b.chattering_index &&
         a.torque_total_variation == b.torque_total_variation && a.tau_hf_rms == b.tau_hf_rms &&
         a.saturation_fraction == b.saturation_fraction;
}

TEST(SimulatorSampledTest, MeasurementNoiseIsReproducibleForASeed) {
  const ClosedLoop loop = test::Fig4Loop();
  TrajectoryRecorder ra(0.5), rb(0.5), rc(0.5), rd(0.5);
  const Outcome a = test::RunWithMetrics(loop, NoisyOptions(1), test::Fig4Thresholds(), {&ra});
  const Outcome b = test::RunWithMetrics(loop, NoisyOptions(1), test::Fig4Thresholds(), {&rb});
  const Outcome c = test::RunWithMetrics(loop, NoisyOptions(2), test::Fig4Thresholds(), {&rc});
  const Outcome d =
      test::RunWithMetrics(loop, test::SampledOptions(), test::Fig4Thresholds(), {&rd});
  for (const Outcome* o : {&a, &b, &c, &d}) ASSERT_TRUE(o->result.ok());
  ASSERT_EQ(ra.records().size(), rb.records().size());
  for (size_t k = 0; k < ra.records().size(); ++k) {
    EXPECT_EQ(ra.records()[k].q, rb.records()[k].q);
    EXPECT_EQ(ra.records()[k].tau, rb.records()[k].tau);
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(SameMetrics(a.metrics[i], b.metrics[i])) << "joint " << i + 1;
    EXPECT_NE(a.metrics[i].tau_hf_rms, c.metrics[i].tau_hf_rms) << "joint " << i + 1;
    EXPECT_NE(a.metrics[i].tau_hf_rms, d.metrics[i].tau_hf_rms) << "joint " << i + 1;
  }
  EXPECT_NE(ra.records().back().q, rc.records().back().q);
  EXPECT_NE(ra.records().back().q, rd.records().back().q);
  // The observations are of the true state: with noise the reported error is
  // still the true one, not the measured one.
  EXPECT_EQ(ra.records()[0].q, loop.q0);
}

TEST(SimulatorSampledTest, TorqueLimitSaturates) {
  ClosedLoop loop = test::Fig4Loop();
  loop.torque_limit = TorqueLimit(V2(300.0, 150.0));
  TrajectoryRecorder rec;
  const Outcome o =
      test::RunWithMetrics(loop, test::SampledOptions(), test::Fig4Thresholds(), {&rec});
  ASSERT_EQ(o.result.status, SimulationStatus::kOk) << o.result.message;
  bool commanded_beyond[2] = {false, false};
  for (const StepRecord& r : rec.records()) {
    for (int i = 0; i < 2; ++i) {
      ASSERT_LE(std::fabs(r.tau(i)), loop.torque_limit.limit()(i)) << "t = " << r.t;
      if (std::fabs(r.tau_cmd(i)) > loop.torque_limit.limit()(i)) commanded_beyond[i] = true;
    }
  }
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    EXPECT_TRUE(commanded_beyond[i]);
    EXPECT_GT(o.metrics[i].saturation_fraction, 0.0);
    EXPECT_LT(o.metrics[i].saturation_fraction, 1.0);
    EXPECT_DOUBLE_EQ(o.metrics[i].peak_torque, loop.torque_limit.limit()(i));
    std::printf("[sampled] torque limit %.0f N·m, joint %d: saturation_fraction %.4f\n",
                loop.torque_limit.limit()(i), i + 1, o.metrics[i].saturation_fraction);
  }
}

// -------------------------------------------------------- (f) thread safety

// One shared, immutable ClosedLoop simulated on two threads at once gives
// bit-identical results to a serial run (each run owns its observers).
TEST(SimulatorThreadTest, ConcurrentRunsOnASharedLoopMatchSerial) {
  const ClosedLoop loop = test::Fig4Loop();
  for (const SimulationOptions& o : {test::ContinuousOptions(1e-4), NoisyOptions(5)}) {
    SCOPED_TRACE(ToString(o.implementation));
    struct Slot {
      Outcome outcome;
      std::vector<StepRecord> records;
    };
    auto run = [&](Slot& slot) {
      TrajectoryRecorder rec(0.01);
      slot.outcome = test::RunWithMetrics(loop, o, test::Fig4Thresholds(), {&rec});
      slot.records = rec.records();
    };
    Slot serial, t1, t2;
    run(serial);
    std::thread a([&] { run(t1); }), b([&] { run(t2); });
    a.join();
    b.join();
    for (const Slot* s : {&t1, &t2}) {
      ASSERT_TRUE(s->outcome.result.ok());
      EXPECT_EQ(s->outcome.result.steps, serial.outcome.result.steps);
      EXPECT_EQ(s->outcome.result.t_end, serial.outcome.result.t_end);
      for (int i = 0; i < 2; ++i) {
        EXPECT_TRUE(SameMetrics(s->outcome.metrics[i], serial.outcome.metrics[i]));
      }
      ASSERT_EQ(s->records.size(), serial.records.size());
      for (size_t k = 0; k < serial.records.size(); ++k) {
        EXPECT_EQ(s->records[k].q, serial.records[k].q);
        EXPECT_EQ(s->records[k].tau, serial.records[k].tau);
      }
    }
  }
}

}  // namespace
}  // namespace tsm

// ------------------------------------------------------- tabulated reference

namespace tsm {
namespace {

// Records the instants at which the reference is evaluated.
class RecordingReference final : public Reference {
 public:
  explicit RecordingReference(std::shared_ptr<const Reference> inner) : inner_(std::move(inner)) {}
  int dof() const override { return inner_->dof(); }
  ReferenceSample Evaluate(double t) const override {
    instants.push_back(t);
    return inner_->Evaluate(t);
  }
  mutable std::vector<double> instants;

 private:
  std::shared_ptr<const Reference> inner_;
};

// Every instant at which a run with `o` asks the reference is listed. The
// law switches (sign), so no continuous step is taken again in halves, which
// ask between the listed instants (a tabulated reference forwards those).
void ExpectReferenceAskedOnlyAtListedInstants(const SimulationOptions& o) {
  ClosedLoop loop = test::PaperLoop(test::Fig1Law());
  auto recording = std::make_shared<RecordingReference>(loop.reference);
  loop.reference = recording;
  Simulate(loop, o, {});
  const TimeGrid grid = ReferenceInstants(o);
  EXPECT_GT(grid.spacing, 0.0);
  ASSERT_FALSE(recording->instants.empty());
  for (double t : recording->instants) {
    EXPECT_NE(std::find(grid.instants.begin(), grid.instants.end(), t), grid.instants.end()) << t;
  }
}

// A sampled run with 3 substeps per sample and a horizon that is not a
// whole number of periods (a shorter last sample).
SimulationOptions AwkwardSampledOptions() {
  SimulationOptions o = test::SampledOptions(250.0, 1.5e-3);
  o.horizon = 1.0023;
  return o;
}

TEST(SimulatorReferenceInstantsTest, ContinuousRk4AsksTheReferenceOnlyAtTheListedInstants) {
  SimulationOptions o = test::ContinuousOptions(6.0 / 4999);  // an awkward step
  o.horizon = 1.0;
  ExpectReferenceAskedOnlyAtListedInstants(o);
}

TEST(SimulatorReferenceInstantsTest, SampledAsksTheReferenceOnlyAtTheListedInstants) {
  SimulationOptions noisy = AwkwardSampledOptions();
  noisy.noise_sigma_q = test::V2(1e-5, 1e-5);
  ExpectReferenceAskedOnlyAtListedInstants(AwkwardSampledOptions());
  ExpectReferenceAskedOnlyAtListedInstants(noisy);
}

TEST(SimulatorReferenceInstantsTest, AdaptiveHasNoListedInstants) {
  EXPECT_TRUE(
      ReferenceInstants(test::ContinuousOptions(1e-4, IntegratorMethod::kDopri5)).instants.empty());
}

// The run against the reference tabulated at ReferenceInstants(o) is bit for
// bit the run against the reference itself.
void ExpectTabulatedReferenceGivesTheSameRun(const SimulationOptions& o) {
  const ClosedLoop loop = test::Fig4Loop();
  ClosedLoop tabulated = loop;
  const TimeGrid grid = ReferenceInstants(o);
  tabulated.reference =
      std::make_shared<TabulatedReference>(loop.reference, grid.instants, grid.spacing);
  TrajectoryRecorder a, b;
  Simulate(loop, o, {&a});
  Simulate(tabulated, o, {&b});
  ASSERT_EQ(a.records().size(), b.records().size());
  for (size_t k = 0; k < a.records().size(); ++k) {
    const StepRecord &x = a.records()[k], &y = b.records()[k];
    ASSERT_EQ(x.t, y.t);
    ASSERT_EQ(x.q, y.q);
    ASSERT_EQ(x.qdot, y.qdot);
    ASSERT_EQ(x.tau, y.tau);
    ASSERT_EQ(x.s, y.s);
  }
}

TEST(SimulatorReferenceInstantsTest, TabulatedReferenceGivesTheSameContinuousRun) {
  ExpectTabulatedReferenceGivesTheSameRun(test::ContinuousOptions(5e-4));
}

TEST(SimulatorReferenceInstantsTest, TabulatedReferenceGivesTheSameSampledRun) {
  ExpectTabulatedReferenceGivesTheSameRun(test::SampledOptions());
  ExpectTabulatedReferenceGivesTheSameRun(AwkwardSampledOptions());
}

}  // namespace
}  // namespace tsm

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
  o.horizon = 0.2;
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
