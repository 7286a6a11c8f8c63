// The Pareto objective q_error_bound (src/tsm/tune/pareto_tuner.h): the
// certified bound of the sampled law at the implementation simulated, eq.
// (42) for the continuous-time law, a finite penalty without a certificate;
// and the specs whose candidates it cannot give a value are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "tsm/design/robustness_bounds.h"
#include "tsm/json/spec_error.h"
#include "tsm/spec/tuning_spec.h"
#include "tsm/tune/candidate_certificate.h"
#include "tsm/tune/pareto_tuner.h"

namespace tsm {
namespace {

constexpr const char* kParetoSpec = "problems/yu2005_fig4_pareto.json";
constexpr size_t kQ = 2;  // q_error_bound's place in the spec's objectives

// The spec's own gains evaluated at `implementation`, and their objectives.
std::vector<double> ObjectivesAt(const TuningSetup& s, const Gains& g,
                                 const SimulationOptions& implementation,
                                 const QErrorCertificate& how = {}) {
  const Evaluation e = s.problem.Evaluate(g, &implementation);
  return ObjectiveValuesOf(s.problem, g, e, *s.pareto, implementation, how);
}

bool Contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

double WorstCertified(const ArmCertificate& c) {
  double worst = 0.0;
  for (const JointCertificate& j : c.joints) worst = std::max(worst, j.q_error);
  return worst;
}

// The paper's gains at 1 kHz with noise: the certificate (3.8e-4 rad), not
// eq. (42) (7.2e-4 rad), at the verification's default grid and at the
// search's coarser one.
TEST(ParetoObjectivesTest, ASampledSpecsQErrorBoundIsTheCertifiedBound) {
  const ProblemSpec spec = LoadProblemSpec(kParetoSpec);
  const TuningSetup s = MakeTuningSetup(spec, 1);
  ASSERT_EQ(ObjectiveName(s.pareto->objectives[kQ]), "q_error_bound");
  const Gains g = *SpecGains(spec);
  const SimulationOptions& verify = s.options.verify;
  ASSERT_EQ(verify.implementation, Implementation::kSampled);
  const auto c = CertifyCandidate(s.problem, g, verify);
  ASSERT_TRUE(c && c->certified()) << (c ? c->reason : "continuous");
  const double q = ObjectivesAt(s, g, verify)[kQ];
  EXPECT_EQ(q, WorstCertified(*c));
  EXPECT_LT(q, 0.6 * 0.00072);  // eq. (42) of these gains is 0.00072 rad
  const QErrorCertificate& search = s.pareto->search_certificate;
  const double coarse = ObjectivesAt(s, g, verify, search)[kQ];
  EXPECT_EQ(coarse, WorstCertified(*CertifyCandidate(s.problem, g, verify, search.cells,
                                                     search.refine_coupling)));
  EXPECT_GE(coarse, q);  // looser here, as usually
  EXPECT_LT(coarse, 2.0 * q);
}

// The search's shortcut: the first round of the coupling that holds used a
// w̄ at least what its sets need, so its bound is a little looser, never tighter.
TEST(ParetoObjectivesTest, TheFirstCouplingRoundThatHoldsIsALittleLooser) {
  const ProblemSpec spec = LoadProblemSpec(kParetoSpec);
  const TuningSetup s = MakeTuningSetup(spec, 1);
  const Gains g = *SpecGains(spec);
  const ArmCertificate refined = *CertifyCandidate(s.problem, g, s.options.verify);
  const ArmCertificate first = *CertifyCandidate(s.problem, g, s.options.verify, 0, false);
  ASSERT_TRUE(first.certified()) << first.reason;
  for (int j = 0; j < 2; ++j) {
    EXPECT_GE(first.w_bar(j), refined.w_bar(j));
    EXPECT_GE(first.joints[j].q_error, refined.joints[j].q_error);
    EXPECT_LT(first.joints[j].q_error, 1.1 * refined.joints[j].q_error);
  }
}

TEST(ParetoObjectivesTest, AContinuousSpecsQErrorBoundIsEq42) {
  ProblemSpec spec = LoadProblemSpec(kParetoSpec);
  spec.simulation.implementation = Implementation::kContinuous;
  spec.simulation.noise_sigma_q.resize(0);
  spec.simulation.noise_sigma_qdot.resize(0);
  const TuningSetup s = MakeTuningSetup(spec, 1);
  const Gains g = *SpecGains(spec);
  EXPECT_FALSE(CertifyCandidate(s.problem, g, s.options.verify));
  const double eq42 =
      ComputeRobustnessBounds({3.0, 16, 16, 0.2, 0.5, 1.48, 1, 1, 0.1}).q_error_bound;
  EXPECT_NEAR(eq42, 0.00072, 1e-15);
  EXPECT_EQ(ObjectivesAt(s, g, s.options.verify)[kQ], eq42);
}

// A design without a certificate (a Levant estimate, whose error the law does
// not tolerate at 1 kHz): the documented penalty, finite, so that NSGA-II
// still ranks such a design by the other objectives.
TEST(ParetoObjectivesTest, NoCertificateIsAFinitePenalty) {
  const ProblemSpec spec = LoadProblemSpec(kParetoSpec);
  const TuningSetup s = MakeTuningSetup(spec, 1);
  const Gains g = *SpecGains(spec);
  SimulationOptions levant = s.options.verify;
  levant.hardware.velocity_estimate = VelocityEstimate::kLevant;
  levant.hardware.lipschitz = 100.0;
  const auto c = CertifyCandidate(s.problem, g, levant);
  ASSERT_TRUE(c);
  EXPECT_FALSE(c->certified());
  const std::vector<double> v = ObjectivesAt(s, g, levant);
  EXPECT_EQ(v[kQ], kUncertifiedQErrorBound);
  for (double x : v) EXPECT_TRUE(std::isfinite(x));
}

// What a spec may ask: any law sampled with a measurement the certificate
// bounds (a torque-rate limit too); only the laws of eq. (42) in continuous time.
TEST(ParetoObjectivesTest, QErrorBoundIsRefusedWhereNoCandidateHasOne) {
  const ProblemSpec base = LoadProblemSpec(kParetoSpec);
  auto refusal = [](const ProblemSpec& spec) -> std::string {
    try {
      MakeTuningSetup(spec, 1);
    } catch (const SpecError& e) {
      EXPECT_EQ(e.json_path(), "/tuning/objectives/2") << e.what();
      return e.what();
    }
    return "";
  };
  ProblemSpec sign = base;  // the sign law of eq. (43), which eq. (42) does not cover
  sign.controller.law = "discontinuous_tsm";
  sign.controller.gains = {{"k", Vec::Constant(2, 20.0)}};
  EXPECT_EQ(refusal(sign), "");
  ProblemSpec continuous = sign;
  continuous.simulation.implementation = Implementation::kContinuous;
  continuous.simulation.noise_sigma_q.resize(0);
  continuous.simulation.noise_sigma_qdot.resize(0);
  EXPECT_TRUE(Contains(refusal(continuous), "eq. (42)"));
  // Levant's differentiator has an error bound (whether the law tolerates it
  // is each candidate's certificate); an encoder too coarse for its error
  // set to close has none.
  ProblemSpec levant = base;
  levant.simulation.hardware.velocity_estimate = VelocityEstimate::kLevant;
  levant.simulation.hardware.lipschitz = 100.0;
  EXPECT_EQ(refusal(levant), "");
  levant.simulation.hardware.lipschitz = 50.0;
  levant.simulation.hardware.quantization = Vec::Constant(2, 2.0 * 6.4e-3);
  EXPECT_TRUE(Contains(refusal(levant), "levant"));
  // A torque-rate limit is certified where the command moves within it.
  ProblemSpec rate_limited = base;
  rate_limited.simulation.hardware.torque_rate_limit = Vec::Constant(2, 1e6);
  EXPECT_EQ(refusal(rate_limited), "");
}

}  // namespace
}  // namespace tsm
