// The certified bound of a spec's sampled law (src/tsm/study/spec_certificate.h)
// against simulations of the spec itself: the paper's Fig. 4 task at 1 kHz
// (acceleration-level disturbance, measurement noise), the PUMA 560 track
// (torque-level disturbance, a nominal model 10 % light) and the Panda track
// with the gains tuned for its certified deployment, each driven by
// disturbances at the declared bound that a random study rarely draws:
// constants of either sign and square waves switching every 1 to 250
// samples. After the run has entered the set, no recorded state (at and
// between samples) exceeds the certified bounds; and the worst of them comes
// within a small factor of the bound (it is tight).
#include "tsm/study/spec_certificate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "tsm/control/law_registry.h"
#include "tsm/spec/design_spec.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/study/spec_simulation.h"

namespace tsm {
namespace {

// a sign(sin(π t / half_period)) per joint, or the constant a when half_period = 0.
class SquareWave final : public DisturbanceSignal {
 public:
  SquareWave(Vec amplitude, double half_period)
      : amplitude_(std::move(amplitude)), half_period_(half_period) {}
  int dof() const override { return static_cast<int>(amplitude_.size()); }
  Vec Bound() const override { return amplitude_.cwiseAbs(); }

 protected:
  void DoEvaluate(double t, double* out) const override {
    const double sign =
        half_period_ == 0.0 || static_cast<long>(std::floor(t / half_period_)) % 2 == 0 ? 1.0
                                                                                        : -1.0;
    for (int i = 0; i < dof(); ++i) out[i] = sign * amplitude_(i);
  }

 private:
  Vec amplitude_;
  double half_period_;
};

// The largest |q̃_i| / bound_i and |q̃̇_i| / bound_i from `from` on, over
// every run.
struct Ratio {
  double q = 0.0, qdot = 0.0;
  double rate = 0.0;  ///< the largest |τ_k − τ_(k−1)| / T of the command over its bound
  double last_outside = 0.0;  ///< the last recorded instant with a ratio above 1 [s]
  /// The last recorded instant at which the applied torque was not the
  /// command (a torque limit or torque-rate limit acting) [s].
  double last_held = 0.0;
};

// Per joint bounds on |q̃| and |q̃̇|: of the invariant set S, or of the set E entered.
struct Bounds {
  Vec q, qdot;
  Vec rate;  ///< of the command [N·m/s]; empty: not checked
};

// Of c.joints (S) or of entry.joints (E): each has q_error and qdot_error.
template <class Joint>
Bounds BoundsOf(const std::vector<Joint>& joints) {
  Bounds b{Vec(joints.size()), Vec(joints.size()), Vec()};
  for (size_t i = 0; i < joints.size(); ++i) {
    b.q(i) = joints[i].q_error;
    b.qdot(i) = joints[i].qdot_error;
  }
  return b;
}

// The worst of the runs (constants and square waves at the disturbance
// bound, recorded at and between samples) over each bound, from its time on.
std::vector<Ratio> WorstOverRuns(const ProblemSpec& base,
                                 const std::vector<std::pair<Bounds, double>>& bounds) {
  const double t = 1.0 / base.simulation.sample_rate_hz;
  std::vector<Ratio> worst(bounds.size());
  for (double sign : {1.0, -1.0}) {
    for (double half_period : {0.0, t, 3 * t, 10 * t, 37 * t, 250 * t}) {
      if (sign < 0 && half_period > 0) continue;  // a square wave has both signs
      ProblemSpec spec = base;
      spec.record_interval = t / 2;  // at and between samples
      spec.disturbance.disturbance.signals = {
          std::make_shared<SquareWave>(sign * spec.disturbance.bound, half_period)};
      const SpecSimulation run = SimulateSpec(spec, "", true);
      EXPECT_TRUE(run.result.ok()) << run.result.message;
      for (size_t b = 0; b < bounds.size(); ++b) {
        const auto& [bound, from] = bounds[b];
        const StepRecord* last = nullptr;  // the record before (the command changes at samples)
        for (const StepRecord& r : run.trajectory) {
          const StepRecord* before = std::exchange(last, &r);
          if ((r.tau - r.tau_cmd).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + r.tau_cmd.norm()))
            worst[b].last_held = std::max(worst[b].last_held, r.t);
          if (r.t < from) continue;
          for (int i = 0; i < bound.rate.size() && before; ++i)
            worst[b].rate = std::max(
                worst[b].rate, std::fabs(r.tau_cmd(i) - before->tau_cmd(i)) / t / bound.rate(i));
          for (int i = 0; i < spec.dof; ++i) {
            if (std::fabs(r.e(i)) > bound.q(i) || std::fabs(r.edot(i)) > bound.qdot(i))
              worst[b].last_outside = std::max(worst[b].last_outside, r.t);
            worst[b].q = std::max(worst[b].q, std::fabs(r.e(i)) / bound.q(i));
            worst[b].qdot = std::max(worst[b].qdot, std::fabs(r.edot(i)) / bound.qdot(i));
          }
        }
      }
    }
  }
  return worst;
}

Ratio WorstOverRuns(const ProblemSpec& base, const Bounds& bound, double from) {
  return WorstOverRuns(base, {{bound, from}}).front();
}

TEST(SpecCertificateTest, NoRunOfThePapersTaskAt1kHzLeavesTheCertifiedBounds) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_1khz.json");
  const SpecCertificate c = CertifySampled(spec, Analyze(spec), spec.simulation);
  ASSERT_TRUE(c.certified()) << c.reason;
  Bounds bounds = BoundsOf(c.joints);
  bounds.rate = c.command_rate;
  const Ratio worst = WorstOverRuns(spec, bounds, 3.0);  // entered by 1.5 s in every run
  RecordProperty("worst_q_over_bound", std::to_string(worst.q));
  RecordProperty("worst_command_rate_over_bound", std::to_string(worst.rate));
  EXPECT_LE(worst.q, 1.0);
  EXPECT_LE(worst.qdot, 1.0);
  EXPECT_LE(worst.rate, 1.0);
  // Measured: a constant +d̄ holds q̃ at r⁻¹(d̄) = 2.3e-4 rad against 3.7e-4.
  EXPECT_GT(worst.q, 0.5);
  EXPECT_GT(worst.qdot, 0.5);
}

TEST(SpecCertificateTest, NoRunOfThePuma560TrackLeavesTheCertifiedBounds) {
  ProblemSpec spec = LoadProblemSpec("problems/puma560_track.json");
  spec.simulation.horizon = 3.0;  // settled by 1 s; q_d stops at 2 s
  const SpecCertificate c = CertifySampled(spec, Analyze(spec), spec.simulation);
  ASSERT_TRUE(c.certified()) << c.reason;
  Bounds bounds = BoundsOf(c.joints);
  bounds.rate = c.command_rate;
  const Ratio worst = WorstOverRuns(spec, bounds, 1.0);
  RecordProperty("worst_q_over_bound", std::to_string(worst.q));
  RecordProperty("worst_command_rate_over_bound", std::to_string(worst.rate));
  EXPECT_LE(worst.q, 1.0);
  EXPECT_LE(worst.qdot, 1.0);
  EXPECT_LE(worst.rate, 1.0);
  // d̄ of eq. (28) covers the declared model error, which these runs use
  // only in part: within 10× is the goal.
  EXPECT_GT(worst.q, 0.1);
}

// The Panda track with the gains tuned for a certified deployment
// (problems/panda_deploy.json; at the track's own k2 the command may clip at
// the 12 N·m of joints 5-7 and there is no certificate), its torque limits
// on, over 2 s (the runs settle by 0.3 s).
ProblemSpec PandaWithCertifiedGains() {
  ProblemSpec spec = WithGains(LoadProblemSpec("problems/panda_track.json"),
                               ReadGainsFile("reports/panda/panda_deploy.gains.json", 7).gains);
  spec.simulation.horizon = 2.0;
  return spec;
}

// The spec's runs with the lumped disturbance itself at its bound d̄: the
// plant is the nominal model, and the signals act on the acceleration. The
// declared torque-level disturbance alone uses little of d̄, most of which
// covers the declared model error.
ProblemSpec AtTheLumpedBound(ProblemSpec spec, const Vec& d_bar) {
  spec.plant = spec.nominal;
  spec.disturbance.disturbance.level = DisturbanceLevel::kAcceleration;
  spec.disturbance.bound = d_bar;
  return spec;
}

// The runs from the spec's initial state (0.03 rad off q_d on every joint),
// torque limits on, with the lumped disturbance at d̄: none is outside E's
// bounds after the entry time, nor outside S's after 1 s. Measured: entry at
// 0.963 s (the clipped torque and the drift taken sample by sample along the
// transient; over the whole horizon they widened the tube beyond
// region_radius); the worst run reaches 0.68 of S's |q~| bound (with the
// declared torque disturbance instead, 0.036: docs/sampled_certificate.md).
TEST(SpecCertificateTest, NoRunOfThePandaTrackWithItsCertifiedGainsLeavesTheCertifiedBounds) {
  const ProblemSpec spec = PandaWithCertifiedGains();
  ASSERT_TRUE(spec.torque_limit.active());
  const SpecCertificate c = CertifySampled(spec, Analyze(spec), spec.simulation, {}, true);
  ASSERT_TRUE(c.certified()) << c.reason;
  ASSERT_TRUE(c.entry && c.entry->entered()) << (c.entry ? c.entry->reason : "no entry");
  RecordProperty("entry_time", std::to_string(c.entry->time));
  Bounds on_s = BoundsOf(c.joints);
  on_s.rate = c.command_rate;
  const std::vector<Ratio> worst = WorstOverRuns(AtTheLumpedBound(spec, c.d_bar),
                                                 {{on_s, 1.0}, {BoundsOf(c.entry->joints), 0.0}});
  RecordProperty("worst_q_over_bound", std::to_string(worst[0].q));
  RecordProperty("worst_command_rate_over_bound", std::to_string(worst[0].rate));
  EXPECT_LE(worst[0].q, 1.0);
  EXPECT_LE(worst[0].qdot, 1.0);
  EXPECT_LE(worst[0].rate, 1.0);
  EXPECT_GT(worst[0].q, 0.1);  // within 10x
  RecordProperty("simulated_entry", std::to_string(worst[1].last_outside));
  EXPECT_LE(worst[1].last_outside, c.entry->time);
}

// Randomised variants of the paper's task (seeded): gains, sample rate, an
// encoder or none, and the disturbance bound drawn at random, the runs
// started on q_d, in the invariant set: no recorded state of any run exceeds
// the certified bounds, at any time.
TEST(SpecCertificateTest, NoRunOfRandomisedSpecsLeavesTheCertifiedBounds) {
  const std::uint64_t seed = 20261225;
  RecordProperty("seed", std::to_string(seed));
  std::mt19937_64 rng(seed);
  auto in = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const ProblemSpec base = LoadProblemSpec("problems/yu2005_fig4_1khz.json");
  int certified = 0;
  double closest = 0.0;  // the largest |q~| over its bound of any run
  for (int trial = 0; trial < 5; ++trial) {
    ProblemSpec spec = base;
    spec.controller.gains["k1"] = Vec::Constant(2, in(5, 40));
    spec.controller.gains["k2"] = Vec::Constant(2, in(8, 40));
    spec.controller.gains["rho"] = Vec::Constant(2, in(0.1, 0.6));
    spec.controller.beta = Vec::Constant(2, in(0.3, 1.0));
    spec.controller.gamma = Vec::Constant(2, in(1.2, 1.8));
    spec.simulation.sample_rate_hz = in(500, 2000);
    spec.simulation.horizon = 2.0;
    spec.simulation.noise_sigma_q.resize(0);  // the certificate assumes 5 σ, a run may exceed it
    spec.simulation.noise_sigma_qdot.resize(0);
    if (in(0, 1) < 0.5)
      spec.simulation.hardware.quantization =
          Vec::Constant(2, 2.0 * M_PI / std::ldexp(1.0, static_cast<int>(in(14, 21))));
    spec.disturbance.bound *= in(0.3, 1.5);
    const ReferenceSample start = spec.reference->Evaluate(0.0);
    spec.q0 = start.q;
    spec.qdot0 = start.qdot;
    SCOPED_TRACE("seed " + std::to_string(seed) + ", trial " + std::to_string(trial));
    const SpecCertificate c = CertifySampled(spec, Analyze(spec), spec.simulation);
    if (!c.certified()) continue;  // a law too slow for its rate has no set to test
    ++certified;
    const Ratio worst = WorstOverRuns(spec, BoundsOf(c.joints), 0.0);
    EXPECT_LE(worst.q, 1.0);
    EXPECT_LE(worst.qdot, 1.0);
    closest = std::max(closest, worst.q);
  }
  RecordProperty("certified", std::to_string(certified));
  RecordProperty("worst_q_over_bound", std::to_string(closest));
  EXPECT_GE(certified, 3);
}

// The entry time (design/arm_entry.h): from it on, every run from the spec's
// initial state (the runs above) is inside the bounds of the set E entered.
// Measured: entry at 3.15 s, the runs last outside E's bounds at 2.65 s; E's
// |q̃| bound 1.28x and 1.29x S's.
// The spec's certificate with its entry time, which every run from the
// spec's initial state respects: none is outside E's bounds after it (at or
// between samples).
SpecCertificate ExpectEveryRunInTheEnteredSet(const ProblemSpec& spec) {
  const SpecCertificate c = CertifySampled(spec, Analyze(spec), spec.simulation, {}, true);
  EXPECT_TRUE(c.certified()) << c.reason;
  if (!c.entry || !c.entry->entered()) {
    ADD_FAILURE() << (c.entry ? c.entry->reason : "no entry");
    return c;
  }
  EXPECT_LT(c.entry->time, spec.simulation.horizon);
  ::testing::Test::RecordProperty("entry_time", std::to_string(c.entry->time));
  const Ratio runs = WorstOverRuns(spec, BoundsOf(c.entry->joints), 0.0);
  EXPECT_LE(runs.last_outside, c.entry->time);
  if (spec.simulation.hardware.torque_rate_limit.size()) {  // the limiter idle from then on
    EXPECT_LE(runs.last_held, c.entry->time);
    ::testing::Test::RecordProperty("last_held", std::to_string(runs.last_held));
  }
  ::testing::Test::RecordProperty("simulated_entry", std::to_string(runs.last_outside));
  for (int i = 0; i < spec.dof; ++i) {  // E's |q̃| bound over S's
    ::testing::Test::RecordProperty(
        "entered_over_certified_" + std::to_string(i + 1),
        std::to_string(c.entry->joints[i].q_error / c.joints[i].q_error));
  }
  return c;
}

TEST(SpecCertificateTest, EveryRunOfThePapersTaskIsInTheEnteredSetFromTheEntryTimeOn) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_1khz.json");
  const SpecCertificate c = ExpectEveryRunInTheEnteredSet(spec);
  ASSERT_TRUE(c.entry && c.entry->entered());
  for (int i = 0; i < spec.dof; ++i) {
    EXPECT_LE(c.entry->joints[i].q_error, 2.0 * c.joints[i].q_error) << "joint " << i + 1;
    EXPECT_GE(c.entry->joints[i].w_bar, c.d_bar(i)) << "joint " << i + 1;
  }
}

// With the command one sample late (no torque in the first sample) and q̇
// estimated by a first-order filter of the encoder's differences (20-bit
// encoder, f_c = 200 Hz, no other noise), from 0.1 rad off q_d(0) on each
// joint: each box of the transient's tube carries its queued command and its
// estimate's error (design/tube_memory.h). Measured: entry at 1.13 s, no run
// outside E's bounds after it (the 1.5 s horizon bounds the search; from
// 0.3 rad, 1.85 s).
TEST(SpecCertificateTest, WithADelayAndAnEstimatedVelocityEveryRunIsInTheEnteredSetFromTheEntryOn) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_1khz.json");
  spec.simulation.hardware.delay_samples = 1.0;
  spec.simulation.hardware.velocity_estimate = VelocityEstimate::kFirstOrder;
  spec.simulation.hardware.cutoff_hz = 200.0;
  spec.simulation.hardware.quantization = Vec::Constant(spec.dof, 2.0 * M_PI / (1 << 20));
  spec.simulation.noise_sigma_q.resize(0);
  spec.simulation.noise_sigma_qdot.resize(0);
  spec.simulation.horizon = 1.5;
  const ReferenceSample start = spec.reference->Evaluate(0.0);
  spec.q0 = start.q + Vec::Constant(spec.dof, 0.1);
  spec.qdot0 = start.qdot;
  ExpectEveryRunInTheEnteredSet(spec);
}

// With a torque-rate limit twice the rate the command moves at on S, from
// 0.01 rad off q_d(0) on each joint (the actuator starts at no torque): S is
// the certificate without the limit, the limiter's lag is followed along the
// transient, and from the entry time on no run leaves E's bounds and the
// applied torque is the command. Below that rate there is no certificate.
// Measured: command rates 2.2e5 and 9.3e4 N·m/s (the runs' own reach 1.4e5
// and 5.9e4 once settled); entry at 0.751 s; the limiter acts in the first
// samples only.
TEST(SpecCertificateTest, WithATorqueRateLimitTheLimiterIsIdleFromTheEntryOn) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_1khz.json");
  const ReferenceSample start = spec.reference->Evaluate(0.0);
  spec.q0 = start.q + Vec::Constant(spec.dof, 0.01);
  spec.qdot0 = start.qdot;
  spec.simulation.horizon = 2.0;
  const SpecCertificate free = CertifySampled(spec, Analyze(spec), spec.simulation);
  ASSERT_TRUE(free.certified()) << free.reason;
  ASSERT_EQ(free.command_rate.size(), spec.dof);
  spec.simulation.hardware.torque_rate_limit = 2.0 * free.command_rate;
  const SpecCertificate c = ExpectEveryRunInTheEnteredSet(spec);
  for (int i = 0; i < spec.dof; ++i) EXPECT_EQ(c.joints[i].q_error, free.joints[i].q_error);
  EXPECT_NEAR(c.rate_over_limit, 0.5, 1e-12);

  spec.simulation.hardware.torque_rate_limit = 0.9 * free.command_rate;
  const SpecCertificate slow = CertifySampled(spec, Analyze(spec), spec.simulation);
  EXPECT_FALSE(slow.certified());
  EXPECT_NE(slow.reason.find("beyond the torque-rate limit"), std::string::npos) << slow.reason;
  EXPECT_NEAR(slow.rate_over_limit, 1.0 / 0.9, 1e-12);
}

// A constant lumped disturbance d̄ is admissible and holds the error at the
// root of r(q̃) = d̄ with q̃̇ = 0 (eq. 25 at rest): no sound bound lies below it.
double RestingError(const ReachingLaw& law, int joint, double d_bar) {
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 200; ++k) (law.r(joint, 0.5 * (lo + hi)) < d_bar ? lo : hi) = 0.5 * (lo + hi);
  return hi;
}

// Per joint, certified |q̃| bound / that resting error: >= 1, and at most `most`.
void ExpectTightAgainstTheRestingError(const ProblemSpec& spec, double most) {
  const SpecCertificate c = CertifySampled(spec, Analyze(spec), spec.simulation);
  ASSERT_TRUE(c.certified()) << c.reason;
  const auto law = FindLaw(spec.controller.law)->factory(spec.controller.gains);
  double lo = INFINITY, hi = 0.0;
  for (int i = 0; i < spec.dof; ++i) {
    const double rest = RestingError(*law, i, c.d_bar(i));
    EXPECT_GE(c.joints[i].q_error, rest) << "joint " << i + 1;
    EXPECT_LE(c.joints[i].q_error, most * rest) << "joint " << i + 1;
    lo = std::min(lo, c.joints[i].q_error / rest);
    hi = std::max(hi, c.joints[i].q_error / rest);
  }
  ::testing::Test::RecordProperty(spec.name + "_over_resting",
                                  std::to_string(lo) + "-" + std::to_string(hi));
}

// Measured: 1.60-1.65x (Fig. 4 at 1 kHz), 1.3-5.4x (PUMA 560: the small d̄
// of joints 4-6 leaves the band of the sampling itself), 1.5-2.0x (Panda,
// with its certified gains and torque limits).
TEST(SpecCertificateTest, TheBoundIsWithinAFewTimesTheWorstRestingError) {
  ExpectTightAgainstTheRestingError(LoadProblemSpec("problems/yu2005_fig4_1khz.json"), 2.0);
  ExpectTightAgainstTheRestingError(LoadProblemSpec("problems/puma560_track.json"), 6.0);
  ExpectTightAgainstTheRestingError(PandaWithCertifiedGains(), 3.0);
}

// A softer law the Levant estimate's error does not break (k2 = 4, ρ = 1/2,
// γ = 1.2, β = 0.2, L = 30 rad/s², a 20-bit encoder, no other noise): S is
// certified, |q̈| on it (19.4 rad/s²) within L, and no run started on q_d
// leaves S's bounds once settled. The entry's tube, whose estimate error is
// the one from the run's start, grows past |q̈| = L before it is in a set:
// no entry time, and the reason says so. Measured: |q̃| <= 0.40 rad, the
// estimate's error bound 0.22 rad/s; the runs reach 0.27 and 0.17 of S's
// |q̃| and |q̃̇| bounds.
TEST(SpecCertificateTest, WithALevantEstimateNoSettledRunLeavesTheCertifiedBounds) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_1khz.json");
  spec.simulation.hardware.velocity_estimate = VelocityEstimate::kLevant;
  spec.simulation.hardware.lipschitz = 30.0;
  spec.simulation.hardware.quantization = Vec::Constant(spec.dof, 2.0 * M_PI / (1 << 20));
  spec.simulation.noise_sigma_q.resize(0);
  spec.simulation.noise_sigma_qdot.resize(0);
  spec.controller.gains["k2"] = Vec::Constant(spec.dof, 4.0);
  spec.controller.gains["rho"] = Vec::Constant(spec.dof, 0.5);
  spec.controller.gamma = Vec::Constant(spec.dof, 1.2);
  spec.controller.beta = Vec::Constant(spec.dof, 0.2);
  spec.simulation.horizon = 3.0;
  const ReferenceSample start = spec.reference->Evaluate(0.0);
  spec.q0 = start.q;
  spec.qdot0 = start.qdot;
  const SpecCertificate c = CertifySampled(spec, Analyze(spec), spec.simulation, {}, true);
  ASSERT_TRUE(c.certified()) << c.reason;
  const Ratio settled = WorstOverRuns(spec, BoundsOf(c.joints), 1.0);
  RecordProperty("worst_q_over_bound", std::to_string(settled.q));
  RecordProperty("worst_qdot_over_bound", std::to_string(settled.qdot));
  EXPECT_LE(settled.q, 1.0);
  EXPECT_LE(settled.qdot, 1.0);
  EXPECT_GT(settled.q, 0.1);  // the runs use the set: the bound is not vacuous
  ASSERT_TRUE(c.entry);
  EXPECT_FALSE(c.entry->entered());
  EXPECT_NE(c.entry->reason.find("beyond the levant differentiator's lipschitz"), std::string::npos)
      << c.entry->reason;
}

// Levant's differentiator is bounded (design/levant_error_set.h), but at
// 1 kHz its error (about 7 L T at the bound L on |q̈|, measured 0.36 rad/s
// for L = 50) is far above what the law tolerates in its q̃̇ input (the term
// sig(q̃̇)^(2−γ) of eq. 24): no certificate, and the reason says how far off
// the estimate may be. With an L below the motion's |q̈| the set's check says so.
TEST(SpecCertificateTest, ALevantEstimateIsBoundedAndTheReasonSaysHowFarOff) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_1khz.json");
  spec.simulation.hardware.velocity_estimate = VelocityEstimate::kLevant;
  spec.simulation.hardware.lipschitz = 50.0;
  const SpecCertificate c = CertifySampled(spec, Analyze(spec), spec.simulation);
  EXPECT_FALSE(c.certified());
  EXPECT_NE(c.reason.find("levant differentiator's estimate of qdot may be off by up to"),
            std::string::npos)
      << c.reason;
}

}  // namespace
}  // namespace tsm
