// The configuration of a robustness study (tsm/study/study_config.h): its
// JSON reads back to the same struct and writes the same JSON again.
#include "tsm/study/study_config.h"

#include <gtest/gtest.h>

#include "tsm/json/spec_error.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/robustness_spec.h"
#include "tsm/study/robust_study.h"

namespace tsm {
namespace {

RobustStudy SmallStudy() {
  nlohmann::json j = ReadJsonFile("problems/yu2005_fig4.json");
  j["robustness"] = {{"samples", 5}, {"seed", 3}, {"implementations", {"continuous", 1000}}};
  j["specs"]["settle_deadline"] = 3.0;
  j["specs"]["peak_torque_limit"] = {2500, 800};
  const ProblemSpec spec = ParseProblemSpec(j, "study_config_test.json");
  return MakeRobustStudy({{"spec", spec}}, MakeRobustnessSetup(spec));
}

TEST(StudyConfigTest, JsonReadsBackToTheSameConfig) {
  const StudyConfig config = SmallStudy().config;
  const nlohmann::json json = ToJson(config);
  const StudyConfig back = StudyConfigFromJson(nlohmann::json::parse(json.dump()));
  EXPECT_EQ(ToJson(back), json);
  EXPECT_EQ(back.samples, 5u);
  EXPECT_EQ(back.seed, 3u);
  EXPECT_EQ(back.dof, 2);
  EXPECT_EQ(back.trace_bins, config.trace_bins);
  EXPECT_EQ(back.worst, config.worst);
  EXPECT_EQ(back.specs.settle_deadline, 3.0);
  ASSERT_TRUE(back.specs.peak_torque_limit.has_value());
  EXPECT_EQ((*back.specs.peak_torque_limit)(1), 800.0);
  EXPECT_FALSE(back.specs.chattering_budget.has_value());
  ASSERT_EQ(back.variants.size(), 2u);
  EXPECT_EQ(back.variants[1].label, "spec / 1000 Hz");
  ASSERT_TRUE(back.variants[0].analytic.has_value());  // Fig. 4 runs law (45)
  EXPECT_EQ(back.variants[0].analytic->delta, config.variants[0].analytic->delta);
  EXPECT_FALSE(back.variants[0].certificate.has_value());  // continuous
  ASSERT_TRUE(back.variants[1].certificate.has_value());
  EXPECT_EQ(back.variants[1].certificate->q_error, config.variants[1].certificate->q_error);
  EXPECT_DOUBLE_EQ(back.final_window_start(), config.horizon - config.final_window);
}

TEST(StudyConfigTest, MissingFieldIsASpecError) {
  nlohmann::json json = ToJson(SmallStudy().config);
  json.erase("horizon");
  EXPECT_THROW(StudyConfigFromJson(json), SpecError);
}

// A checkpoint header is input (tsm-tune merge): a per-joint list of
// another length or a count out of range is refused, naming the field.
TEST(StudyConfigTest, InconsistentFieldIsASpecError) {
  const nlohmann::json original = ToJson(SmallStudy().config);
  nlohmann::json json = original;
  json["specs"]["q_error"] = {0.1, 0.1, 0.1};
  try {
    StudyConfigFromJson(json, "shard/samples.jsonl", "line 1: /config");
    FAIL() << "no SpecError";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.json_path(), "line 1: /config/specs/q_error");
  }
  json = original;
  json["robustness"]["trace_bins"] = 1e30;
  EXPECT_THROW(StudyConfigFromJson(json), SpecError);
  // The summary indexes a certified bound by joint.
  json = original;
  json["variants"][1]["certificate"]["q_error"] = {1e-3};
  try {
    StudyConfigFromJson(json, "shard/samples.jsonl", "line 1: /config");
    FAIL() << "no SpecError";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.json_path(), "line 1: /config/variants/1/certificate/q_error");
  }
}

}  // namespace
}  // namespace tsm
