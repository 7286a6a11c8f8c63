// Tests for the zero-phase Butterworth low-pass and the derivative on
// non-uniform times (tsm/identify/zero_phase_filter.h).
//
// Reference values: a Butterworth low-pass of order N has the squared
// magnitude 1 / (1 + (Ω/Ω_c)^(2N)), and the bilinear transform maps the
// digital frequency f to Ω ∝ tan(π f / f_s) (Oppenheim & Schafer,
// Discrete-Time Signal Processing, 3rd ed., ch. 7: Butterworth filters, the
// bilinear transformation and its prewarping), so the digital filter's exact
// response is the closed form in tan(π f / f_s) / tan(π f_c / f_s). Run
// forward and backward, the response is H(e^{jω}) H(e^{-jω}) = |H|²: a
// sinusoid comes out scaled by |H|², with zero phase (Gustafsson,
// "Determining the initial states in forward-backward filtering", IEEE Trans.
// Signal Processing 44(4), 1996).
#include "tsm/identify/zero_phase_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/expect_invalid.h"

namespace tsm {
namespace {

using test::ExpectInvalid;
using test::Message;

/// |H(f)|² of the digital Butterworth filter: the closed form at prewarped
/// frequencies.
double ButterworthGainSquared(double f, double fc, double fs, int order) {
  const double ratio = std::tan(M_PI * f / fs) / std::tan(M_PI * fc / fs);
  return 1.0 / (1.0 + std::pow(ratio, 2 * order));
}

struct SineCase {
  int order;
  double fc, f;  // [Hz]
};

class ZeroPhaseSine : public ::testing::TestWithParam<SineCase> {};

// Amplitude and phase of sin(2π f t) after filtering, by projection on sin
// and cos over whole periods from 2 s to 18 s of a 20 s signal (the ends'
// transients have decayed there).
TEST_P(ZeroPhaseSine, ScalesBySquaredMagnitudeWithZeroPhase) {
  const SineCase c = GetParam();
  const double fs = 1000.0;
  const int n = 20000;
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x(i) = std::sin(2.0 * M_PI * c.f * i / fs);
  const Eigen::VectorXd y = ZeroPhaseLowPass(x, fs, c.fc, c.order);
  double in_phase = 0.0, quadrature = 0.0;
  const int first = 2000, last = 18000;  // 16 s: whole periods for integer f [Hz]
  for (int i = first; i < last; ++i) {
    const double w = 2.0 * M_PI * c.f * i / fs;
    in_phase += y(i) * std::sin(w);
    quadrature += y(i) * std::cos(w);
  }
  in_phase *= 2.0 / (last - first);
  quadrature *= 2.0 / (last - first);
  const double expected = ButterworthGainSquared(c.f, c.fc, fs, c.order);
  EXPECT_NEAR(std::hypot(in_phase, quadrature), expected, 1e-3);
  EXPECT_NEAR(std::atan2(quadrature, in_phase), 0.0, 1e-3);
  // And sample by sample: the output is the input scaled, not shifted.
  for (int i = first; i < last; ++i) ASSERT_NEAR(y(i), expected * x(i), 1e-3) << i;
}

INSTANTIATE_TEST_SUITE_P(TwoOrdersTwoCutoffs, ZeroPhaseSine,
                         ::testing::Values(SineCase{2, 40.0, 20.0}, SineCase{2, 40.0, 40.0},
                                           SineCase{2, 40.0, 80.0}, SineCase{5, 100.0, 50.0},
                                           SineCase{5, 100.0, 100.0}, SineCase{5, 100.0, 125.0}));

TEST(ZeroPhaseLowPass, HalfPowerAtTheCutoff) {
  // At f = f_c the closed form gives 1/2 for every order.
  EXPECT_DOUBLE_EQ(ButterworthGainSquared(40.0, 40.0, 1000.0, 2), 0.5);
}

struct LineCase {
  int order;
  double fc;  // [Hz]
  int n;
};

class ZeroPhaseLine : public ::testing::TestWithParam<LineCase> {};

// A constant and a ramp pass unchanged, ends included: the padding continues
// them and each pass starts in their steady state.
TEST_P(ZeroPhaseLine, ConstantAndRampPassUnchanged) {
  const LineCase c = GetParam();
  const double fs = 1000.0;
  Eigen::VectorXd constant = Eigen::VectorXd::Constant(c.n, -0.7), ramp(c.n);
  for (int i = 0; i < c.n; ++i) ramp(i) = 0.3 + 1.5 * i / fs;
  const Eigen::VectorXd yc = ZeroPhaseLowPass(constant, fs, c.fc, c.order);
  const Eigen::VectorXd yr = ZeroPhaseLowPass(ramp, fs, c.fc, c.order);
  for (int i = 0; i < c.n; ++i) {
    ASSERT_NEAR(yc(i), constant(i), 1e-9) << "constant, sample " << i;
    ASSERT_NEAR(yr(i), ramp(i), 1e-9) << "ramp, sample " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(OrdersCutoffsLengths, ZeroPhaseLine,
                         ::testing::Values(LineCase{1, 10.0, 2000}, LineCase{2, 5.0, 3000},
                                           LineCase{4, 20.0, 2000}, LineCase{5, 100.0, 500},
                                           LineCase{8, 5.0, 3000}, LineCase{8, 50.0, 2000},
                                           // Shorter than the padding: pad n - 1 samples.
                                           LineCase{8, 50.0, 10}, LineCase{3, 200.0, 2}));

TEST(ZeroPhaseLowPass, KeepsTheSignalLength) {
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(37, 0.0, 1.0).array().square();
  EXPECT_EQ(ZeroPhaseLowPass(x, 100.0, 10.0, 3).size(), 37);
}

TEST(ZeroPhaseLowPass, CutoffJustBelowNyquist) {
  // f_c / f_s rounds to 0.5 in single precision, which liquid-dsp rejects.
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(50, 2.0);
  const Eigen::VectorXd y = ZeroPhaseLowPass(x, 1000.0, 499.99999999, 4);
  EXPECT_LT((y - x).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ZeroPhaseLowPass, RejectsBadCutoffs) {
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(100);
  for (double fc : {0.0, -1.0, 500.0, 600.0, std::numeric_limits<double>::quiet_NaN()}) {
    ExpectInvalid([&] { ZeroPhaseLowPass(x, 1000.0, fc, 2); }, "filter.cutoff_hz",
                  "below the Nyquist frequency fs/2 = 500 Hz", Message::kStartsWithFieldHas);
  }
  ExpectInvalid([&] { ZeroPhaseLowPass(x, 1000.0, 0.5, 2); }, "filter.cutoff_hz",
                "0.5 Hz is below fs/1000 = 1 Hz", Message::kStartsWithFieldHas);
}

TEST(ZeroPhaseLowPass, RejectsBadOrders) {
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(100);
  for (int order : {0, -1, 9}) {
    ExpectInvalid([&] { ZeroPhaseLowPass(x, 1000.0, 10.0, order); }, "filter.order",
                  "filter.order: expected 1..8, got " + std::to_string(order));
  }
}

TEST(ZeroPhaseLowPass, RejectsBadRatesAndSignals) {
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(100);
  ExpectInvalid([&] { ZeroPhaseLowPass(x, 0.0, 10.0, 2); }, "filter.fs_hz",
                "must be finite and > 0", Message::kStartsWithFieldHas);
  ExpectInvalid([&] { ZeroPhaseLowPass(Eigen::VectorXd::Zero(1), 1000.0, 10.0, 2); }, "x",
                "x: expected at least 2 samples, got 1");
  Eigen::VectorXd bad = x;
  bad(7) = std::numeric_limits<double>::infinity();
  ExpectInvalid([&] { ZeroPhaseLowPass(bad, 1000.0, 10.0, 2); }, "x[7]", "x[7]: inf is not finite");
}

// x = a + b t + c t² on unequal steps: the three-point formula is exact
// inside, x'(t) = b + 2 c t; the one-sided ends give the secant slope
// b + c (t_0 + t_1), off by c h (first order).
TEST(CentralDifference, ExactOnAQuadraticInsideFirstOrderAtTheEnds) {
  const double a = 0.4, b = -1.3, c = 2.7;
  Eigen::VectorXd t(7);
  t << 0.0, 0.1, 0.13, 0.3, 0.31, 0.5, 0.9;
  const Eigen::VectorXd x = (a + b * t.array() + c * t.array().square()).matrix();
  const Eigen::VectorXd d = CentralDifference(t, x);
  ASSERT_EQ(d.size(), 7);
  for (int i = 1; i < 6; ++i) EXPECT_NEAR(d(i), b + 2.0 * c * t(i), 1e-12) << i;
  EXPECT_NEAR(d(0), b + c * (t(0) + t(1)), 1e-12);
  EXPECT_NEAR(d(6), b + c * (t(5) + t(6)), 1e-12);
  EXPECT_NEAR(d(0) - (b + 2.0 * c * t(0)), c * (t(1) - t(0)), 1e-12);
  EXPECT_NEAR(d(6) - (b + 2.0 * c * t(6)), -c * (t(6) - t(5)), 1e-12);
}

TEST(CentralDifference, TwoSamplesGiveTheSecant) {
  Eigen::VectorXd t(2), x(2);
  t << 1.0, 1.5;
  x << 2.0, 3.0;
  const Eigen::VectorXd d = CentralDifference(t, x);
  EXPECT_DOUBLE_EQ(d(0), 2.0);
  EXPECT_DOUBLE_EQ(d(1), 2.0);
}

TEST(CentralDifference, RejectsBadTimes) {
  Eigen::VectorXd t(3), x(3);
  t << 0.0, 0.2, 0.2;
  x << 1.0, 2.0, 3.0;
  ExpectInvalid([&] { CentralDifference(t, x); }, "t[2]",
                "t[2]: 0.2 s must be greater than t[1] = 0.2 s");
  ExpectInvalid([&] { CentralDifference(t, Eigen::VectorXd::Zero(2)); }, "x",
                "x: expected as many samples as t (3), got 2");
  ExpectInvalid([&] { CentralDifference(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)); }, "t",
                "t: expected at least 2 samples, got 1");
}

}  // namespace
}  // namespace tsm
