// The controller's hardware effects against hand-computed cases: encoder
// quantisation of a ramp, the q̇ estimates on polynomials (closed forms),
// a whole-sample delay and the torque-rate limit.
#include "tsm/sim/controller_hardware.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tsm/common/error.h"

namespace tsm {
namespace {

constexpr double kT = 1e-3;  // sample period [s]

Vec One(double v) { return Vec::Constant(1, v); }

// Measures q(t_k) with a measured q̇ of `qdot0` at every sample; returns the
// q̇ the law is given at each of `samples` samples.
template <typename Q>
std::vector<double> Estimates(const ControllerHardwareOptions& o, Q q, double qdot0, int samples) {
  ControllerHardware hw(o, kT, 1);
  std::vector<double> out;
  for (int k = 0; k < samples; ++k) {
    Vec qm = One(q(k * kT)), qdotm = One(qdot0);
    hw.Measure(qm, qdotm);
    out.push_back(qdotm(0));
  }
  return out;
}

TEST(ControllerHardwareTest, QuantisationRoundsARampToTheNearestCount) {
  ControllerHardwareOptions o;
  o.quantization = One(0.01);
  ControllerHardware hw(o, kT, 1);
  // q = 0.0037 k: 0, 0.0037, 0.0074, 0.0111, 0.0148, 0.0185 → 0, 0, 0.01, 0.01, 0.01, 0.02.
  const double expected[] = {0.0, 0.0, 0.01, 0.01, 0.01, 0.02};
  for (int k = 0; k < 6; ++k) {
    Vec q = One(0.0037 * k), qdot = One(0.5);
    hw.Measure(q, qdot);
    EXPECT_NEAR(q(0), expected[k], 1e-15) << k;
    EXPECT_EQ(qdot(0), 0.5);  // measured q̇ untouched
  }
}

TEST(ControllerHardwareTest, BackwardDifferenceOfAQuadraticIsItsSlopeHalfASampleBack) {
  // q = 1 + 2 t + 3 t²: (q(t) − q(t − T)) / T = 2 + 3 (2 t − T) exactly.
  ControllerHardwareOptions o;
  o.velocity_estimate = VelocityEstimate::kBackwardDifference;
  const auto v = Estimates(
      o, [](double t) { return 1.0 + 2.0 * t + 3.0 * t * t; }, 7.0, 50);
  EXPECT_EQ(v[0], 7.0);  // the first sample has no predecessor: the measured q̇
  for (int k = 1; k < 50; ++k) EXPECT_NEAR(v[k], 2.0 + 3.0 * (2.0 * k * kT - kT), 1e-9) << k;
}

TEST(ControllerHardwareTest, FirstOrderFilterApproachesARampsSlopeGeometrically) {
  // On q = 2 t the difference is 2 at every sample; from v0 = 0 the filter
  // gives v_k = 2 (1 − (1 − α)^k), α = 1 − exp(−2π f_c T).
  ControllerHardwareOptions o;
  o.velocity_estimate = VelocityEstimate::kFirstOrder;
  o.cutoff_hz = 20.0;
  const double alpha = 1.0 - std::exp(-2.0 * M_PI * 20.0 * kT);
  const auto v = Estimates(
      o, [](double t) { return 2.0 * t; }, 0.0, 100);
  for (int k = 0; k < 100; ++k) EXPECT_NEAR(v[k], 2.0 * (1.0 - std::pow(1.0 - alpha, k)), 1e-12);
}

TEST(ControllerHardwareTest, LevantDifferentiatorConvergesToASinusoidsDerivative) {
  // q = sin(3 t), |q̈| <= 9 = L. Started from a wrong q̇ estimate (0 against 3),
  // the estimate converges in finite time and then stays within the
  // discretisation's O(L T) band of the true derivative 3 cos(3 t).
  ControllerHardwareOptions o;
  o.velocity_estimate = VelocityEstimate::kLevant;
  o.lipschitz = 9.0;
  const int samples = 3000;  // 3 s
  const auto v = Estimates(
      o, [](double t) { return std::sin(3.0 * t); }, 0.0, samples);
  double worst_late = 0.0;
  for (int k = samples / 2; k < samples; ++k) {
    worst_late = std::max(worst_late, std::fabs(v[k] - 3.0 * std::cos(3.0 * k * kT)));
  }
  EXPECT_LT(worst_late, 0.05);
  EXPECT_GT(std::fabs(v[1] - 3.0), 1.0);  // it did start far off
}

TEST(ControllerHardwareTest, OneSampleDelayShiftsTheAppliedTorquesByOneSample) {
  ControllerHardwareOptions o;
  o.delay_samples = 1;
  ControllerHardware hw(o, kT, 1);
  const TorqueLimit none = TorqueLimit::None(1);
  const double cmd[] = {5.0, -2.0, 7.0, 1.0};
  EXPECT_EQ(hw.Actuate(One(cmd[0]), none)(0), 0.0);  // nothing has arrived yet
  for (int k = 1; k < 4; ++k) EXPECT_EQ(hw.Actuate(One(cmd[k]), none)(0), cmd[k - 1]) << k;
}

TEST(ControllerHardwareTest, AFractionalDelayQueuesTheWholeSamplesAndSwitchesLater) {
  ControllerHardwareOptions o;
  o.delay_seconds = 2.5e-3;  // 2.5 samples at 1 kHz
  ControllerHardware hw(o, kT, 1);
  EXPECT_NEAR(hw.SwitchOffset(), 0.5 * kT, 1e-15);
  const TorqueLimit none = TorqueLimit::None(1);
  const double cmd[] = {5.0, -2.0, 7.0, 1.0};
  for (int k = 0; k < 2; ++k) EXPECT_EQ(hw.Actuate(One(cmd[k]), none)(0), 0.0) << k;
  for (int k = 2; k < 4; ++k) EXPECT_EQ(hw.Actuate(One(cmd[k]), none)(0), cmd[k - 2]) << k;
  o.delay_seconds = 3e-3;  // 3 samples up to rounding: no fraction
  EXPECT_EQ(ControllerHardware(o, kT, 1).SwitchOffset(), 0.0);
  o.delay_seconds = 0.0;
  o.delay_samples = 0.25;
  EXPECT_NEAR(ControllerHardware(o, kT, 1).SwitchOffset(), 0.25 * kT, 1e-15);
}

TEST(ControllerHardwareTest, RateLimitTurnsAStepIntoARampThenSaturates) {
  // 1000 N·m/s at 1 kHz: at most 1 N·m per sample, from 0 towards 3.5; the
  // actuator's ±3 N·m saturation caps the last samples.
  ControllerHardwareOptions o;
  o.torque_rate_limit = One(1000.0);
  ControllerHardware hw(o, kT, 1);
  const TorqueLimit limit(One(3.0));
  const double expected[] = {1.0, 2.0, 3.0, 3.0, 3.0};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(hw.Actuate(One(3.5), limit)(0), expected[k], 1e-12);
  EXPECT_NEAR(hw.Actuate(One(-3.5), limit)(0), 2.0, 1e-12);  // down at the same rate
}

TEST(ControllerHardwareTest, DefaultsAreIdealAndBadFieldsAreNamed) {
  ControllerHardwareOptions o;
  EXPECT_TRUE(o.Ideal());
  o.quantization = Vec::Constant(2, 1e-4);
  EXPECT_THROW(o.Validate(3), InvalidArgument);
  o.quantization = Vec::Constant(3, -1e-4);
  try {
    o.Validate(3);
    FAIL() << "a negative resolution was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.quantization"), std::string::npos) << e.what();
  }
  o.quantization.resize(0);
  o.velocity_estimate = VelocityEstimate::kFirstOrder;  // without a cutoff
  EXPECT_THROW(o.Validate(3), InvalidArgument);
  o.velocity_estimate = VelocityEstimate::kMeasured;
  o.delay_samples = 1.0;
  o.delay_seconds = 1e-3;  // both
  EXPECT_THROW(o.Validate(3), InvalidArgument);
}

}  // namespace
}  // namespace tsm
