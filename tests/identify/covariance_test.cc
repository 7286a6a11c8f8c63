// The identification's standard deviations against a known truth: the
// Newey–West accumulator against its definition, and the σ of the link scales
// of a Panda identified from torques whose noise went through the
// identification's low-pass filter (as a logged τ does), so that neighbouring
// residuals are correlated (docs/identification.md, "Uncertainty").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "support/fourier_motion.h"
#include "support/random_chain.h"
#include "tsm/common/random.h"
#include "tsm/identify/identification.h"
#include "tsm/identify/newey_west.h"
#include "tsm/identify/zero_phase_filter.h"
#include "tsm/model/rigid_body_dynamics.h"

namespace tsm {
namespace {

TEST(NeweyWestCovarianceTest, IsTheBartlettWeightedSumOfLaggedProducts) {
  Rng rng(3);
  constexpr int kSize = 3, kLag = 4;
  constexpr long kScores = 700, kRestart = 400;  // more than one block; two sequences
  Eigen::MatrixXd u(kSize, kScores);
  for (long t = 0; t < kScores; ++t) {
    for (int i = 0; i < kSize; ++i) u(i, t) = rng.Normal() + (t > 0 ? 0.5 * u(i, t - 1) : 0.0);
  }
  NeweyWestCovariance accumulated(kSize, kLag);
  for (long t = 0; t < kScores; ++t) {
    if (t == kRestart) accumulated.Restart();
    accumulated.Add(u.col(t));
  }
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(kSize, kSize);
  for (long t = 0; t < kScores; ++t) {
    for (long s = std::max(0L, t - kLag); s <= std::min(kScores - 1, t + kLag); ++s) {
      if ((t < kRestart) != (s < kRestart)) continue;
      const double k = 1.0 - std::abs(static_cast<double>(t - s)) / (kLag + 1);
      expected += k * u.col(t) * u.col(s).transpose();
    }
  }
  EXPECT_EQ(accumulated.count(), kScores);
  EXPECT_TRUE(accumulated.Covariance().isApprox(expected, 1e-12));
}

constexpr double kRate = 500.0, kCutoff = 20.0;  // [Hz]: the CLI test's log, the default filter
constexpr int kOrder = 4;
constexpr double kNoise = 0.05;  // [N·m] before the filter

// The variance factor of white noise through the filter that a Newey–West
// estimate with Bartlett weights at `lag` finds: Σ_{|l| ≤ L} k_l ρ_l, ρ the
// autocorrelation of the filter's impulse response h. Without the weights'
// truncation it would be 1 / Σ h² (h sums to 1).
double PredictedVarianceFactor(int lag, double* untruncated) {
  constexpr long kLength = 4001;
  Eigen::VectorXd impulse = Eigen::VectorXd::Zero(kLength);
  impulse(kLength / 2) = 1.0;
  const Eigen::VectorXd h = ZeroPhaseLowPass(impulse, kRate, kCutoff, kOrder);
  const double energy = h.squaredNorm();
  *untruncated = 1.0 / energy;
  double factor = 1.0;
  for (int l = 1; l <= lag; ++l) {
    const double rho = h.head(kLength - l).dot(h.tail(kLength - l)) / energy;
    factor += 2.0 * (1.0 - static_cast<double>(l) / (lag + 1)) * rho;
  }
  return factor;
}

// τ of `truth` with viscous friction along a Fourier motion, plus white noise
// low-passed as the identification filters a logged τ.
MotionSamples FilteredLog(const RigidBodyChain& truth, const Friction& friction, Rng& rng) {
  MotionSamples s = test::FourierMotion(rng, truth.n, 30.0, kRate, 5);
  RigidBodyWorkspace<double> ws;
  Vec tau;
  Eigen::MatrixXd noise(s.size(), truth.n);
  for (long k = 0; k < s.size(); ++k) {
    for (int j = 0; j < truth.n; ++j) noise(k, j) = kNoise * rng.Normal();
  }
  for (int j = 0; j < truth.n; ++j) {
    noise.col(j) = ZeroPhaseLowPass(noise.col(j), kRate, kCutoff, kOrder);
  }
  for (long k = 0; k < s.size(); ++k) {
    const Vec q = s.q.row(k).transpose(), qd = s.qdot.row(k).transpose();
    Rnea(truth, q, qd, Vec(s.qddot.row(k).transpose()), ws, tau);
    s.tau.row(k) = (tau + friction.Torque(qd)).transpose() + noise.row(k);
  }
  return s;
}

struct Scaled {
  RigidBodyChain prior, truth;
  Friction friction;
  Eigen::VectorXd psi;  ///< the true ψ: the scales on the URDF, viscous and Coulomb coefficients
  /// The true ψ when the prior is the truth: scales 1.
  Eigen::VectorXd PsiOnTruth() const {
    Eigen::VectorXd out = psi;
    out.head(prior.n).setOnes();
    return out;
  }
};

// The Panda with its links scaled (mass and inertia about the centre of mass),
// viscous friction.
Scaled ScaledPanda() {
  Scaled out;
  out.prior = test::PandaChain();
  out.truth = out.prior;
  const int n = out.prior.n;
  const double scales[] = {1.2, 0.85, 1.1, 0.9, 1.15, 0.8, 1.05};
  out.friction = Friction::None(n);
  out.psi.resize(3 * n);  // scales, then viscous and Coulomb per joint
  for (int i = 0; i < n; ++i) {
    out.truth.mass[i] *= scales[i];
    out.truth.inertia_com[i] *= scales[i];
    out.friction.viscous(i) = 1.0 + 0.1 * i;
    out.psi(i) = scales[i];
    out.psi(n + 2 * i) = out.friction.viscous(i);
    out.psi(n + 2 * i + 1) = 0.0;  // Coulomb
  }
  return out;
}

// The log of the scaled Panda, made once for the tests that share it.
const MotionSamples& ScaledPandaLog() {
  static const MotionSamples log = [] {
    Rng rng(17);
    const Scaled arm = ScaledPanda();
    return FilteredLog(arm.truth, arm.friction, rng);
  }();
  return log;
}

IdentificationResult IdentifyScales(const RigidBodyChain& prior, const Friction& prior_friction,
                                    int lag, bool refine = true, double prior_torque = 1.0,
                                    const MotionSamples& log = ScaledPandaLog()) {
  IdentificationOptions options;
  options.parameters = EstimatedParameters::kLinkScale;
  options.correlation_lag = lag;
  options.refine = refine;
  options.prior_torque = prior_torque;
  return Identify(prior, prior_friction, log, options);
}

// |estimate − truth| / σ per parameter, printed.
std::vector<double> Z(const IdentificationResult& r, const Eigen::VectorXd& truth) {
  std::vector<double> z;
  for (size_t c = 0; c < r.parameters.size(); ++c) {
    const ParameterEstimate& p = r.parameters[c];
    const double t = truth(static_cast<long>(c));
    z.push_back(std::fabs(p.estimate - t) / p.std_dev);
    std::printf("  %-16s true %8.5f estimate %8.5f ± %.5f (z %5.2f), prior share %.3f\n",
                p.name.c_str(), t, p.estimate, p.std_dev, z.back(), p.prior_share);
  }
  return z;
}

double Max(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

// The prior is the truth (friction included) and there is no refinement: the
// error is the noise's alone. Counted as independent, the samples give a σ that the error exceeds
// several times; with the filter's lag σ grows by the factor the filter predicts.
TEST(IdentificationCovarianceTest, FilteredNoiseGrowsSigmaAsTheFilterPredicts) {
  const Scaled arm = ScaledPanda();
  const int lag = CorrelationLag(kRate, kCutoff);
  std::printf("samples counted as independent:\n");
  const IdentificationResult independent = IdentifyScales(arm.truth, arm.friction, 0, false);
  const std::vector<double> z_independent = Z(independent, arm.PsiOnTruth());
  std::printf("lag %d:\n", lag);
  const IdentificationResult correlated = IdentifyScales(arm.truth, arm.friction, lag, false);
  const std::vector<double> z_correlated = Z(correlated, arm.PsiOnTruth());
  ASSERT_EQ(correlated.rank, static_cast<int>(correlated.parameters.size()));

  double untruncated = 0.0;
  const double predicted = std::sqrt(PredictedVarianceFactor(lag, &untruncated));
  std::vector<double> ratios;
  for (size_t c = 0; c < correlated.parameters.size(); ++c) {
    EXPECT_EQ(correlated.parameters[c].estimate, independent.parameters[c].estimate);
    ratios.push_back(correlated.parameters[c].std_dev / independent.parameters[c].std_dev);
  }
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  const double median = ratios[ratios.size() / 2];
  std::printf("σ with lag %d / independent: median %.3f; predicted %.3f (untruncated %.3f)\n", lag,
              median, predicted, std::sqrt(untruncated));
  EXPECT_NEAR(median, predicted, 0.1 * predicted);
  EXPECT_GT(Max(z_independent), 5.0);
  EXPECT_LT(Max(z_correlated), 4.0);
}

// With the default prior the URDF (scales 1, no friction), wrong by 5–20 %,
// moves no estimate: the data see every scale and friction coefficient, so
// each estimate is the one with the truth as the prior, within a fraction of
// its σ, and within a few σ of the truth.
TEST(IdentificationCovarianceTest, TheDefaultPriorLeavesWhatTheDataSeeToTheData) {
  const Scaled arm = ScaledPanda();
  const int lag = CorrelationLag(kRate, kCutoff);
  std::printf("prior the truth:\n");
  const IdentificationResult truth = IdentifyScales(arm.truth, arm.friction, lag);
  std::printf("prior the URDF:\n");
  const IdentificationResult urdf = IdentifyScales(arm.prior, Friction::None(arm.prior.n), lag);
  const std::vector<double> z = Z(urdf, arm.psi);
  for (size_t c = 0; c < urdf.parameters.size(); ++c) {
    const ParameterEstimate& p = urdf.parameters[c];
    const double on_urdf =
        c < static_cast<size_t>(arm.prior.n) ? arm.psi(static_cast<long>(c)) : 1.0;
    EXPECT_NEAR(p.estimate, truth.parameters[c].estimate * on_urdf, 0.1 * p.std_dev) << p.name;
    EXPECT_LT(p.prior_share, 0.01) << p.name;
  }
  EXPECT_LT(Max(z), 4.0);
}

// A strong prior (prior_torque 4 mN·m) pulls the light wrist's scales
// (bodies 5–7) toward the URDF's 1 by several times their noise's σ (the σ
// with the truth as the prior), and the σ of the estimate covers that too.
TEST(IdentificationCovarianceTest, SigmaCoversWhatAStrongPriorMovesTheEstimate) {
  constexpr double kStrong = 0.004;  // [N·m]
  const Scaled arm = ScaledPanda();
  const int lag = CorrelationLag(kRate, kCutoff);
  std::printf("prior the truth (the noise alone):\n");
  const IdentificationResult noise = IdentifyScales(arm.truth, arm.friction, lag, true, kStrong);
  Z(noise, arm.PsiOnTruth());
  std::printf("prior the URDF:\n");
  const IdentificationResult urdf =
      IdentifyScales(arm.prior, Friction::None(arm.prior.n), lag, true, kStrong);
  const std::vector<double> z = Z(urdf, arm.psi);
  int beyond_noise = 0;
  for (size_t c = 0; c < urdf.parameters.size(); ++c) {
    const double error = std::fabs(urdf.parameters[c].estimate - arm.psi(static_cast<long>(c)));
    // The noise's σ of a scale on the truth, as a scale on the URDF.
    const double noise_sigma =
        noise.parameters[c].std_dev *
        (c < static_cast<size_t>(arm.prior.n) ? arm.psi(static_cast<long>(c)) : 1.0);
    if (error > 4.0 * noise_sigma) ++beyond_noise;
  }
  EXPECT_GE(beyond_noise, 3);  // a σ of the noise alone would not cover them
  EXPECT_LT(Max(z), 4.0);
}

// The prior's precision does not grow with the log. The log twice over
// doubles H (the data's precision), which halves the prior's share exactly as
// a prior half as precise, prior_torque × √2, on the log once does:
// λ [(2H + λ)⁻²]_cc / [(2H + λ)⁻¹]_cc = (λ/2) [(H + λ/2)⁻²]_cc / [(H + λ/2)⁻¹]_cc.
// A prior scaled with the data's energy (λ ∝ N) would keep the share instead.
TEST(IdentificationCovarianceTest, TwiceTheLogIsAPriorHalfAsPrecise) {
  constexpr double kStrong = 0.007;  // [N·m]: shares up to 8 % on 10 s
  const Scaled arm = ScaledPanda();
  const Friction none = Friction::None(arm.prior.n);
  // The log's first 10 s (the equivalence holds for any log).
  const MotionSamples& whole = ScaledPandaLog();
  const long rows = static_cast<long>(10.0 * kRate);
  const MotionSamples once{whole.q.topRows(rows), whole.qdot.topRows(rows),
                           whole.qddot.topRows(rows), whole.tau.topRows(rows)};
  const auto twice = [](const Eigen::MatrixXd& m) {
    Eigen::MatrixXd out(2 * m.rows(), m.cols());
    out << m, m;
    return out;
  };
  const MotionSamples doubled{twice(once.q), twice(once.qdot), twice(once.qddot), twice(once.tau)};
  const IdentificationResult weaker =
      IdentifyScales(arm.prior, none, 0, false, kStrong * std::sqrt(2.0), once);
  const IdentificationResult longer = IdentifyScales(arm.prior, none, 0, false, kStrong, doubled);
  const IdentificationResult shorter = IdentifyScales(arm.prior, none, 0, false, kStrong, once);
  int moved = 0;
  for (size_t c = 0; c < longer.parameters.size(); ++c) {
    const double share = longer.parameters[c].prior_share;
    std::printf("  %-16s prior share %.4f on the log, %.4f on it twice over\n",
                longer.parameters[c].name.c_str(), shorter.parameters[c].prior_share, share);
    EXPECT_NEAR(share, weaker.parameters[c].prior_share, 1e-3 * share + 1e-9)
        << longer.parameters[c].name;
    // (σ_j's degrees of freedom, N − q/n, differ by 10⁻⁴.)
    EXPECT_NEAR(longer.parameters[c].estimate, weaker.parameters[c].estimate, 2e-5)
        << longer.parameters[c].name;
    // A small share is ≈ λ [H⁻²]_cc / [H⁻¹]_cc, which halves with H doubled;
    // λ ∝ N would give the same share on the log twice over.
    const double once_share = shorter.parameters[c].prior_share;
    if (once_share < 1e-4 || once_share > 0.2) continue;
    ++moved;
    EXPECT_NEAR(share / once_share, 0.5, 0.05) << longer.parameters[c].name;
  }
  EXPECT_GE(moved, 10);
}

}  // namespace
}  // namespace tsm
