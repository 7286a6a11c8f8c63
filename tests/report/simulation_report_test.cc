// `simulate --json` of a spec's run (report/simulation_report.h).
#include "tsm/report/simulation_report.h"

#include <gtest/gtest.h>

namespace tsm {
namespace {

TEST(SimulationReportTest, JsonHasContractKeysAndNoNaN) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4.json");
  SimulationOptions short_run = spec.simulation;
  short_run.horizon = 0.5;
  const SpecSimulation sim = SimulateSpec(spec, "", false, &short_run);
  const nlohmann::json j = ToJson(spec, sim);
  EXPECT_EQ(j["status"], "ok");
  for (const char* key :
       {"q_error", "qdot_error", "s_band", "final_window_start", "time_resolution"}) {
    EXPECT_TRUE(j["thresholds"].contains(key)) << key;
  }
  ASSERT_EQ(j["joints"].size(), 2u);
  for (const char* key :
       {"settle_time_q", "settle_time_qdot", "reach_time_s", "final_abs_q_error",
        "final_abs_qdot_error", "final_abs_s", "peak_torque", "rms_torque", "chattering_index"}) {
    EXPECT_TRUE(j["joints"][0].contains(key)) << key;
  }
  // 0.5 s is too short to settle |q̃| <= 0.001 from q̃(0) = 3: null, not a number.
  EXPECT_TRUE(j["joints"][0]["settle_time_q"].is_null());
  EXPECT_EQ(j.dump().find("NaN"), std::string::npos);
}

}  // namespace
}  // namespace tsm
