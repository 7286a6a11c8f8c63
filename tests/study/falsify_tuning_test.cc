// Tuning against the falsifier (tuning.falsify, study/spec_tuning.h) on the
// paper's design task with a small search: the first answer has a violation
// the falsifier finds, its worst case becomes the tuning scenario
// "falsified_1", the next answer is verified on it, every round is recorded,
// and a round's margin is what falsifying that answer again gives. Bad
// falsify sections are named at their JSON path.
#include <gtest/gtest.h>

#include <algorithm>

#include "tsm/json/spec_error.h"
#include "tsm/spec/design_spec.h"
#include "tsm/spec/robustness_spec.h"
#include "tsm/study/spec_tuning.h"

namespace tsm {
namespace {

ProblemSpec SmallTask(const nlohmann::json& falsify) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4_tune_1khz.json");
  (*spec.tuning)["global_evaluations"] = 80;
  (*spec.tuning)["starts"] = 1;
  (*spec.tuning)["local_evaluations"] = 20;
  (*spec.tuning)["falsify"] = falsify;
  return spec;
}

TEST(FalsifyTuningTest, TheWorstCaseBecomesAScenarioOfTheNextRound) {
  const ProblemSpec spec = SmallTask({{"rounds", 2}, {"budget", 40}});
  const TuningSetup setup = MakeTuningSetup(spec, 2);
  ASSERT_TRUE(setup.falsify);
  SpecTuningOptions options;
  options.sweep_rates = false;  // not what this test is about
  const SpecTuning t = TuneSpec(spec, setup, options);
  ASSERT_EQ(t.result.status, TuningStatus::kOk) << t.result.message;
  ASSERT_FALSE(t.falsify_rounds.empty());
  const FalsifyRound& first = t.falsify_rounds.front();
  EXPECT_EQ(first.evaluations, 40);
  // Measured: the first answer violates a spec in the worst case found.
  ASSERT_LT(first.margin.value, 0.0);
  ASSERT_EQ(t.falsify_rounds.size(), 2u);
  EXPECT_EQ(first.added, "falsified_1");
  EXPECT_TRUE(t.falsify_rounds.back().added.empty());  // the last round adds none
  const auto& scenarios = t.setup.problem.scenarios;
  ASSERT_EQ(scenarios.size(), setup.problem.scenarios.size() + 1);
  EXPECT_EQ(scenarios.back().name, "falsified_1");
  const auto& verified = t.result.verification.front().evaluation.scenarios;
  EXPECT_TRUE(std::any_of(verified.begin(), verified.end(),
                          [](const ScenarioOutcome& o) { return o.scenario == "falsified_1"; }));
  // The last round, falsified again with its seed (tuning.seed + round).
  FalsifyOptions o;
  o.budget = 40;
  o.seed = setup.options.seed + 2;
  o.compare_random = false;
  const ProblemSpec tuned = WithGains(spec, *t.result.gains);
  EXPECT_EQ(Falsify(tuned, MakeRobustnessSetup(tuned), o).worst.margin.value,
            t.falsify_rounds.back().margin.value);
}

TEST(FalsifyTuningTest, BadFalsifySectionsAreNamedAtTheirJsonPath) {
  for (const nlohmann::json& bad :
       {nlohmann::json{{"round", 2}}, nlohmann::json{{"budget", 5}},
        nlohmann::json{{"family", "square"}}, nlohmann::json{{"segments", 0}}}) {
    try {
      MakeTuningSetup(SmallTask(bad), 1);
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const SpecError& e) {
      EXPECT_NE(e.json_path().find("/tuning/falsify"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tsm
