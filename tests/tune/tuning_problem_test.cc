// TuningProblem::Evaluate (src/tsm/tune/tuning_problem.h): a scenario whose
// run equals an earlier one's takes that outcome, and the result is the one
// of simulating it on its own, on any number of threads.
#include "tsm/tune/tuning_problem.h"

#include <gtest/gtest.h>

#include <memory>

#include "tsm/spec/tuning_spec.h"

namespace tsm {
namespace {

// A disturbance signal equal in value to `inner` that is SameAs nothing but
// itself, so a scenario using it is always simulated.
class Opaque final : public DisturbanceSignal {
 public:
  explicit Opaque(std::shared_ptr<const DisturbanceSignal> inner) : inner_(std::move(inner)) {}
  int dof() const override { return inner_->dof(); }
  Vec Evaluate(double t) const override { return inner_->Evaluate(t); }
  Vec Bound() const override { return inner_->Bound(); }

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

}  // namespace
}  // namespace tsm
