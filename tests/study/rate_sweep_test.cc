// The sample-rate sweep (src/tsm/study/rate_sweep.h) on the paper's design
// task (problems/yu2005_fig4_tune.json, Yu et al. 2005, Fig. 4 gains):
// the bracket the bisection ends on, a design that fails in continuous time,
// the deployment's controller effects carried to every rate, interruption.
#include "tsm/study/rate_sweep.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "tsm/common/error.h"
#include "tsm/spec/tuning_spec.h"

namespace tsm {
namespace {

constexpr const char* kTask = "problems/yu2005_fig4_tune.json";

struct Task {
  ProblemSpec spec;
  TuningSetup setup;
  Gains gains;
};

Task Load(const char* path, double horizon = 0.0, double deadline = 0.0) {
  ProblemSpec spec = LoadProblemSpec(path);
  if (horizon > 0.0) {
    spec.simulation.horizon = horizon;
    spec.final_window = 0.25 * horizon;
  }
  if (deadline > 0.0) spec.settle_deadline = deadline;
  TuningSetup setup = MakeTuningSetup(spec, 2);
  const Gains gains = *SpecGains(spec);
  return {std::move(spec), std::move(setup), gains};
}

TEST(RateSweepTest, DefaultRatesAreFivePerDecadeFrom100HzTo10kHz) {
  const std::vector<double> r = DefaultRates();
  ASSERT_EQ(r.size(), 11u);
  for (size_t k = 0; k < r.size(); ++k) {  // 100·10^(k/5), rounded to the hertz
    EXPECT_EQ(r[k], std::round(100.0 * std::pow(10.0, k / 5.0))) << k;
  }
  EXPECT_EQ(r[1], 158.0);
  EXPECT_EQ(r.back(), 10000.0);
}

TEST(RateSweepTest, TheBisectionEndsOnAPassingRateWithin2PercentOfAFailingOne) {
  const Task t = Load(kTask);
  RateSweepOptions o;
  o.rates_hz = {100.0, 400.0, 1000.0};
  o.certify = false;  // the simulated answer only (the certified one: below)
  const RateSweep s = SweepRates(t.setup.problem, t.gains, MakeRateSweepBase(t.spec, {}), o);
  ASSERT_TRUE(s.continuous.meets_specs());
  ASSERT_EQ(s.rates.size(), 3u);
  EXPECT_FALSE(s.rates[0].meets_specs());  // 100 Hz: the law is far from its continuous self
  ASSERT_TRUE(s.min_sample_rate_hz) << s.reason;
  const double min = *s.min_sample_rate_hz;
  EXPECT_GT(min, 100.0);
  EXPECT_LE(min, 400.0);
  // The highest failing rate tried is within the tolerance below the answer.
  double highest_fail = 100.0;
  bool found_min = false;
  for (const RatePoint& p : s.bisection) {
    if (!p.meets_specs() && *p.rate_hz < min) highest_fail = std::max(highest_fail, *p.rate_hz);
    if (*p.rate_hz == min) found_min = p.meets_specs();
  }
  EXPECT_TRUE(found_min || min == 400.0);
  EXPECT_LE(min / highest_fail - 1.0, 0.02 + 1e-12);
  for (const RatePoint& p : s.bisection) {
    EXPECT_EQ(p.meets_specs(), p.violated.empty()) << *p.rate_hz;
  }
}

// At four rates of the Fig. 4 task the certified bound (design/arm_certificate.h)
// is above the simulated final |q̃| and |q̃̇| of every scenario; the lowest
// certified rate lies between 1 and 2 kHz (at 1 kHz the |q̃̇| bound, 0.0135
// rad/s, misses the 0.01 spec: analyze).
TEST(RateSweepTest, TheCertifiedBoundCoversTheSimulatedFinalErrors) {
  const Task t = Load(kTask);
  RateSweepOptions o;
  o.rates_hz = {250.0, 500.0, 1000.0, 2000.0};
  const RateSweep s = SweepRates(t.setup.problem, t.gains, MakeRateSweepBase(t.spec, {}), o);
  ASSERT_EQ(s.rates.size(), 4u);
  EXPECT_FALSE(s.continuous.certificate);
  for (const RatePoint& p : s.rates) {
    ASSERT_TRUE(p.certificate && p.certificate->certified()) << *p.rate_hz;
    for (int j = 0; j < 2; ++j) {
      const JointCertificate& c = p.certificate->joints[j];
      for (const ScenarioOutcome& sc : p.evaluation.scenarios) {
        ASSERT_TRUE(sc.ok);
        EXPECT_GE(c.q_error, sc.joints[j].final_abs_q_error) << *p.rate_hz << " " << sc.scenario;
        EXPECT_GE(c.qdot_error, sc.joints[j].final_abs_qdot_error)
            << *p.rate_hz << " " << sc.scenario;
      }
    }
  }
  ASSERT_TRUE(s.min_certified_rate_hz) << s.certified_reason;
  EXPECT_GT(*s.min_certified_rate_hz, 1000.0);
  EXPECT_LE(*s.min_certified_rate_hz, 2000.0);
}

TEST(RateSweepTest, ADesignFailingInContinuousTimeHasNoRate) {
  // The paper's gains settle in about 2.6 s (README, "Tuning"): a 1 s deadline fails.
  Task t = Load(kTask, 2.0, 1.0);
  RateSweepOptions o;
  o.rates_hz = {1000.0};
  o.certify = false;
  const RateSweep s = SweepRates(t.setup.problem, t.gains, MakeRateSweepBase(t.spec, {}), o);
  EXPECT_FALSE(s.continuous.meets_specs());
  EXPECT_FALSE(s.min_sample_rate_hz);
  EXPECT_NE(s.reason.find("fails even in continuous time"), std::string::npos) << s.reason;
  EXPECT_FALSE(s.continuous.violated.empty());
}

TEST(RateSweepTest, EveryRateKeepsTheDeploymentsControllerAndStep) {
  const Task t = Load("problems/yu2005_fig4_tune_deploy.json");
  ASSERT_TRUE(t.setup.deployment);
  const RateSweepBase base = MakeRateSweepBase(t.spec, t.setup.deployment);
  EXPECT_EQ(base.continuous.implementation, Implementation::kContinuous);
  EXPECT_TRUE(base.continuous.hardware.Ideal());
  const SimulationOptions at = AtRate(base.sampled, 250.0);
  EXPECT_EQ(at.implementation, Implementation::kSampled);
  EXPECT_EQ(at.sample_rate_hz, 250.0);
  EXPECT_EQ(at.dt, t.setup.deployment->dt);
  EXPECT_EQ(at.hardware.delay_samples, 1.0);
  EXPECT_EQ(at.hardware.quantization, t.setup.deployment->hardware.quantization);
}

TEST(RateSweepTest, AStopFlagEndsTheSweepWithoutAnAnswer) {
  const Task t = Load(kTask, 0.5);
  const std::atomic<bool> stop{true};
  RateSweepOptions o;
  o.stop = &stop;
  const RateSweep s = SweepRates(t.setup.problem, t.gains, MakeRateSweepBase(t.spec, {}), o);
  EXPECT_TRUE(s.interrupted);
  EXPECT_FALSE(s.min_sample_rate_hz);
  EXPECT_TRUE(s.rates.empty());
}

TEST(RateSweepTest, ANonPositiveRateIsRefused) {
  const Task t = Load(kTask, 0.5);
  RateSweepOptions o;
  o.rates_hz = {1000.0, -5.0};
  EXPECT_THROW(SweepRates(t.setup.problem, t.gains, MakeRateSweepBase(t.spec, {}), o),
               InvalidArgument);
}

}  // namespace
}  // namespace tsm
