// TuningProblem::Evaluate (src/tsm/tune/tuning_problem.h): a scenario whose
// run equals an earlier one's takes that outcome, and the result is the one
// of simulating it on its own, on any number of threads.
#include "tsm/tune/tuning_problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tsm/json/spec_error.h"
#include "tsm/spec/tuning_spec.h"
#include "tsm/tune/candidate_certificate.h"
#include "tsm/tune/candidate_cutoff.h"

namespace tsm {
namespace {

// A disturbance signal equal in value to `inner` that is SameAs nothing but
// itself, so a scenario using it is always simulated.
class Opaque final : public DisturbanceSignal {
 public:
  explicit Opaque(std::shared_ptr<const DisturbanceSignal> inner) : inner_(std::move(inner)) {}
  int dof() const override { return inner_->dof(); }
  Vec Bound() const override { return inner_->Bound(); }

 protected:
  void DoEvaluate(double t, double* out) const override { inner_->EvaluateInto(t, out); }

 private:
  std::shared_ptr<const DisturbanceSignal> inner_;
};

void ExpectSameOutcome(const ScenarioOutcome& a, const ScenarioOutcome& b) {
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.ok, b.ok);
  EXPECT_EQ(a.meets_specs, b.meets_specs);
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (size_t j = 0; j < a.joints.size(); ++j) {
    EXPECT_EQ(a.joints[j].peak_torque, b.joints[j].peak_torque);
    EXPECT_EQ(a.joints[j].rms_torque, b.joints[j].rms_torque);
    EXPECT_EQ(a.joints[j].settle_time_q, b.joints[j].settle_time_q);
    EXPECT_EQ(a.joints[j].settle_time_qdot, b.joints[j].settle_time_qdot);
    EXPECT_EQ(a.joints[j].chattering_index, b.joints[j].chattering_index);
  }
}

TEST(TuningProblemTest, DefaultScenariosOfThePaperTaskHaveOneDuplicate) {
  const TuningSetup s = MakeTuningSetup(LoadProblemSpec("problems/yu2005_fig4_tune.json"), 1);
  const std::vector<Scenario>& sc = s.problem.scenarios;
  ASSERT_EQ(sc.size(), 4u);
  // spec_disturbance (3 sin t) and sinusoid_at_bound (bound 3, ω = 1) coincide.
  EXPECT_TRUE(sc[3].SameRunAs(sc[0]));
  EXPECT_FALSE(sc[1].SameRunAs(sc[0]));
  EXPECT_FALSE(sc[2].SameRunAs(sc[1]));
  Scenario moved = sc[0];
  moved.q0(0) += 1e-12;
  EXPECT_FALSE(moved.SameRunAs(sc[0]));
}

// tuning.deployment (problems/yu2005_fig4_tune_deploy.json): the search and
// both verifications simulate the 1 kHz controller with its delay and
// encoder, at the search step, the spec's step and half of it.
TEST(TuningProblemTest, ADeploymentIsWhatTheSearchAndTheVerificationSimulate) {
  const TuningSetup s =
      MakeTuningSetup(LoadProblemSpec("problems/yu2005_fig4_tune_deploy.json"), 1);
  ASSERT_TRUE(s.deployment);
  for (const SimulationOptions* o :
       {&s.problem.simulation, &s.options.verify, &s.options.verify_fine}) {
    EXPECT_EQ(o->implementation, Implementation::kSampled);
    EXPECT_EQ(o->sample_rate_hz, 1000.0);
    EXPECT_EQ(o->hardware.delay_samples, 1.0);
    ASSERT_EQ(o->hardware.quantization.size(), 2);
    EXPECT_DOUBLE_EQ(o->hardware.quantization(0), 2.0 * M_PI / 131072.0);  // 17 bits
  }
  EXPECT_EQ(s.problem.simulation.dt, 1e-3);  // tuning.search_dt
  EXPECT_EQ(s.options.verify_fine.dt, s.options.verify.dt / 2.0);
  EXPECT_EQ(s.resolved["deployment"]["delay"]["samples"], 1.0);
}

// tuning.deployment.certified: two constraints per joint, the certified
// bound at the deployment over its spec (tune/candidate_certificate.h), at
// the end of each joint's block, in place of the continuous law's eqs. (41)
// and (42). The paper's gains in this 1 kHz deployment (one sample of delay,
// a 17-bit encoder) do not meet the |q~dot| spec.
TEST(TuningProblemTest, ACertifiedDeploymentAddsTheCertifiedBoundsAsConstraints) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_tune_deploy.json");
  (*spec.tuning)["deployment"]["certified"] = true;
  const TuningSetup s = MakeTuningSetup(spec, 1);
  ASSERT_TRUE(s.problem.require_certificate);
  EXPECT_EQ(s.resolved["deployment"]["certified"], true);
  const Gains gains = *SpecGains(spec);
  const Evaluation e = s.problem.Evaluate(gains);
  ASSERT_EQ(static_cast<int>(e.constraints.size()), s.problem.NumConstraints());
  EXPECT_TRUE(s.problem.AnalyticConstraints(gains).empty());
  for (const std::string& name : e.constraint_names)
    EXPECT_EQ(name.find("error_bound"), std::string::npos) << name;
  const auto c = CertifyCandidate(s.problem, gains, s.problem.simulation, 128);
  ASSERT_TRUE(c);
  const std::vector<double> expected = CertifiedConstraints(*c, s.problem.specs, 2);
  const int per_joint = s.problem.NumConstraints() / 2;
  for (int j = 0; j < 2; ++j) {
    const std::string idx = "[" + std::to_string(j) + "]";
    EXPECT_EQ(e.constraint_names[per_joint * j + per_joint - 2], "certified_q_error" + idx);
    EXPECT_EQ(e.constraint_names[per_joint * j + per_joint - 1], "certified_qdot_error" + idx);
    EXPECT_EQ(e.constraints[per_joint * j + per_joint - 2], expected[2 * j]);
    EXPECT_EQ(e.constraints[per_joint * j + per_joint - 1], expected[2 * j + 1]);
  }
  EXPECT_FALSE(e.feasible);
  EXPECT_GT(expected[1], 0.0);
  EXPECT_EQ(e.certificate_reason, "");
}

// A candidate without a certificate says why (the tuner's answer when none
// is feasible quotes it): a Levant estimate, whose error at 1 kHz the law
// does not tolerate.
TEST(TuningProblemTest, ACandidateWithoutACertificateSaysWhy) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_tune_deploy.json");
  (*spec.tuning)["deployment"]["certified"] = true;
  (*spec.tuning)["deployment"]["velocity_estimate"] = {{"filter", "levant"}, {"lipschitz", 50.0}};
  const TuningSetup s = MakeTuningSetup(spec, 1);
  const Evaluation e = s.problem.Evaluate(*SpecGains(spec));
  EXPECT_NE(e.certificate_reason.find("levant"), std::string::npos) << e.certificate_reason;
  EXPECT_FALSE(e.feasible);
}

// A command that may clip at the torque limit (150 N·m: the paper's gains
// ask more inside their set) is violated by 1 + the clipped acceleration
// over d̄, more for a larger k2: a search sees which way the gains with a
// certificate lie.
TEST(TuningProblemTest, ACommandThatMayClipIsViolatedTheMoreTheMoreItAsks) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_tune_deploy.json");
  spec.torque_limit = TorqueLimit(Vec::Constant(2, 150.0));
  (*spec.tuning)["deployment"]["certified"] = true;
  const TuningSetup s = MakeTuningSetup(spec, 1);
  Gains gains = *SpecGains(spec);
  double last = 1.0;
  for (double scale : {1.0, 1.5}) {
    gains.Set("k2", scale * SpecGains(spec)->Get("k2"));
    const auto c = CertifyCandidate(s.problem, gains, s.problem.simulation, 128);
    ASSERT_TRUE(c);
    ASSERT_FALSE(c->certified());
    EXPECT_NE(c->reason.find("clip"), std::string::npos) << c->reason;
    const std::vector<double> v = CertifiedConstraints(*c, s.problem.specs, 2);
    EXPECT_TRUE(std::isfinite(v[0])) << "k2 x " << scale;
    EXPECT_GT(v[0], last) << "k2 x " << scale;
    last = v[0];
  }
}

TEST(TuningProblemTest, BadDeploymentsAreNamedAtTheirJsonPath) {
  const ProblemSpec base = LoadProblemSpec("problems/yu2005_fig4_tune_deploy.json");
  struct Case {
    const char* key;
    nlohmann::json value;
    const char* path;
  };
  const Case cases[] = {
      {"sample_rate_hz", -1.0, "/tuning/deployment/sample_rate_hz"},
      {"delay", {{"samples", -2}}, "/tuning/deployment/delay/samples"},
      {"quantization", {1e-4, 1e-4, 1e-4}, "/tuning/deployment/quantization"},
      {"velocity_estimate", "psychic", "/tuning/deployment/velocity_estimate"},
      {"certified", "yes", "/tuning/deployment/certified"},
      {"sensor", 1, "/tuning/deployment/sensor"},
  };
  for (const Case& c : cases) {
    ProblemSpec spec = base;
    (*spec.tuning)["deployment"][c.key] = c.value;
    try {
      MakeTuningSetup(spec, 1);
      ADD_FAILURE() << c.key << " accepted";
    } catch (const SpecError& e) {
      EXPECT_EQ(e.json_path(), c.path) << e.what();
    }
  }
  ProblemSpec missing = base;
  (*missing.tuning)["deployment"].erase("sample_rate_hz");
  EXPECT_THROW(MakeTuningSetup(missing, 1), SpecError);
}

TEST(TuningProblemTest, ReusedOutcomeEqualsASeparateSimulation) {
  const TuningSetup s = MakeTuningSetup(LoadProblemSpec("problems/yu2005_fig4_tune.json"), 1);
  TuningProblem forced = s.problem;  // every scenario simulated on its own
  for (Scenario& sc : forced.scenarios) {
    for (auto& signal : sc.disturbance.signals) signal = std::make_shared<Opaque>(signal);
  }
  SimulationOptions coarse = s.problem.simulation;
  coarse.dt = 1e-3;
  for (int threads : {1, 2}) {
    TuningProblem reused = s.problem;
    reused.pool = forced.pool = std::make_shared<ThreadPool>(threads);
    const Evaluation a = reused.Evaluate(*s.options.start, &coarse);
    const Evaluation b = forced.Evaluate(*s.options.start, &coarse);
    ASSERT_EQ(a.scenarios.size(), b.scenarios.size());
    for (size_t i = 0; i < a.scenarios.size(); ++i)
      ExpectSameOutcome(a.scenarios[i], b.scenarios[i]);
    EXPECT_EQ(a.constraints, b.constraints);
    EXPECT_EQ(a.objective, b.objective);
    EXPECT_EQ(a.feasible, b.feasible);
  }
}

// Early termination (tune/candidate_cutoff.h) on the paper task at a coarse
// step: the spec's own gains meet every constraint (peak 1894 N·m).
class CutoffTest : public ::testing::Test {
 protected:
  CutoffTest() : setup_(MakeTuningSetup(LoadProblemSpec("problems/yu2005_fig4_tune.json"), 1)) {
    coarse_ = setup_.problem.simulation;
    coarse_.dt = 1e-3;
  }
  Evaluation Run(const TuningProblem& p, const Cutoff* cutoff) const {
    return p.Evaluate(*setup_.options.start, &coarse_, cutoff);
  }
  TuningSetup setup_;
  SimulationOptions coarse_;
};

TEST_F(CutoffTest, AFeasibleCandidateUnderNoObjectiveCutoffRunsInFull) {
  const Evaluation full = Run(setup_.problem, nullptr);
  ASSERT_TRUE(full.feasible);
  const Cutoff constraints_only;
  const Evaluation cut = Run(setup_.problem, &constraints_only);
  EXPECT_FALSE(cut.cut_off);
  EXPECT_TRUE(cut.feasible);
  EXPECT_EQ(cut.objective, full.objective);
  EXPECT_EQ(cut.constraints, full.constraints);
}

TEST_F(CutoffTest, ALoserIsStoppedWithALowerBoundAboveTheCutoff) {
  const Evaluation full = Run(setup_.problem, nullptr);
  const Cutoff losers{true, 0.5 * full.objective};
  const Evaluation cut = Run(setup_.problem, &losers);
  EXPECT_TRUE(cut.cut_off);
  EXPECT_FALSE(cut.feasible);
  EXPECT_GT(cut.objective, losers.objective);
  EXPECT_LE(cut.objective, full.objective);
  for (const ScenarioOutcome& s : cut.scenarios) {
    EXPECT_TRUE(s.stopped) << s.scenario;
    EXPECT_EQ(s.status, "stopped");
  }
}

TEST_F(CutoffTest, AMissedDeadlineStopsTheRunWithALowerBoundOnTheViolation) {
  TuningProblem tight = setup_.problem;
  tight.specs.settle_deadline = 0.5;  // the spec's gains settle after about 1.4 s
  const Evaluation full = Run(tight, nullptr);
  const Cutoff constraints_only;
  const Evaluation cut = Run(tight, &constraints_only);
  ASSERT_FALSE(full.feasible);
  EXPECT_TRUE(cut.cut_off);
  ASSERT_EQ(cut.constraints.size(), full.constraints.size());
  bool violated = false;
  for (size_t i = 0; i < cut.constraints.size(); ++i) {
    EXPECT_LE(cut.constraints[i], full.constraints[i] + 1e-12) << cut.constraint_names[i];
    if (cut.constraint_names[i].rfind("settle_time", 0) == 0 && cut.constraints[i] > 0.0)
      violated = true;
  }
  EXPECT_TRUE(violated);
  for (const ScenarioOutcome& s : cut.scenarios) EXPECT_TRUE(s.stopped) << s.scenario;
}

}  // namespace
}  // namespace tsm
