// Simulator failures (src/tsm/sim/simulator.h): the statuses a run ends
// with (diverged, non-finite, step limit, stopped by an observer), nothing
// non-finite shown to an observer, and invalid options refused.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "paper_example.h"
#include "tsm/common/error.h"
#include "tsm/sim/simulator.h"

namespace tsm {
namespace {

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
  Vec Bound() const override { return Vec::Constant(2, std::numeric_limits<double>::infinity()); }

 protected:
  void DoEvaluate(double t, double* out) const override {
    out[0] = out[1] = t >= t_bad_ ? poison_ : 0.0;
  }

 private:
  double t_bad_, poison_;
};

/// a·exp(λ t) per joint: an unbounded disturbance.
class ExponentialSignal final : public DisturbanceSignal {
 public:
  ExponentialSignal(double a, double lambda) : a_(a), lambda_(lambda) {}
  int dof() const override { return 2; }
  Vec Bound() const override { return Vec::Constant(2, std::numeric_limits<double>::infinity()); }

 protected:
  void DoEvaluate(double t, double* out) const override {
    out[0] = out[1] = a_ * std::exp(lambda_ * t);
  }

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

}  // namespace
}  // namespace tsm
