// tsm-tune SPEC.json: exit codes, the gains file, and feeding it back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_test_util.h"

namespace tsm::cli_test {
namespace {

// The paper's tuning task with a small budget (the result only has to be valid).
nlohmann::json SmallTuneSpec() {
  // The 1 kHz variant of the paper's design task: a sampled run costs a fifth of a continuous one.
  std::ifstream in("problems/yu2005_fig4_tune_1khz.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["tuning"]["global_evaluations"] = 12;
  j["tuning"]["starts"] = 1;
  j["tuning"]["local_evaluations"] = 4;
  j["tuning"]["ceres_iterations"] = 1;
  j["tuning"]["polish_evaluations"] = 2;
  // Both bands held from 3 s on, checked over 0.5 s instead of 3 s: what
  // these tests check (the files, the exit codes) does not depend on it.
  j["simulation"]["horizon"] = 3.5;
  return j;
}

TEST(Tune, WritesGainsFileThatFeedsBackIntoSimulateAndAnalyze) {
  const TempDir dir;
  const std::string spec = WriteSpec(dir, SmallTuneSpec());
  const std::string gains = dir.File("gains.json");
  const RunResult r = RunTsmTune({spec, "-o", gains, "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(Contains(r.out, "spec's own"));
  const nlohmann::json g = nlohmann::json::parse(ReadFile(gains));
  for (const char* key : {"spec", "law", "gains", "margins", "bounds", "verification", "objective",
                          "optimiser", "seed", "min_sample_rate_hz", "min_sample_rate_reason"}) {
    EXPECT_TRUE(g.contains(key)) << key;
  }
  // The rate sweep of the tuned gains and of the spec's own (tsm-tune rates).
  EXPECT_TRUE(g["min_sample_rate_hz"].is_number() || g["min_sample_rate_hz"].is_null());
  EXPECT_TRUE(g["baseline"].contains("min_sample_rate_hz"));
  EXPECT_TRUE(Contains(r.out, "lowest sample rate meeting every spec"));
  EXPECT_EQ(g["optimiser"]["stages"].size(), 4u);  // global, local, Ceres, polish
  EXPECT_EQ(g["gains"]["k1"].size(), 2u);
  for (const auto& v : g["verification"]) EXPECT_TRUE(v["meets_specs"].get<bool>()) << v.dump();
  EXPECT_TRUE(LacksTemporaryFiles(dir));

  const RunResult sim = RunTsmTune({"simulate", spec, "--gains", gains, "--json"});
  ASSERT_EQ(sim.exit_code, 0) << sim;
  const nlohmann::json s = nlohmann::json::parse(sim.out);
  EXPECT_EQ(s["resolved_spec"]["controller"]["k1"], g["gains"]["k1"]);
  const RunResult an = RunTsmTune({"analyze", spec, "--gains", gains, "--no-entry", "--json"});
  ASSERT_EQ(an.exit_code, 0) << an;
  EXPECT_EQ(nlohmann::json::parse(an.out)["joints"][0]["delta"], g["bounds"]["joints"][0]["delta"]);
}

TEST(Tune, InfeasibleTaskExitsThreeWithTheReasonAndNoGainsFile) {
  const TempDir dir;
  const std::string gains = dir.File("gains.json");
  const RunResult r = RunTsmTune({"problems/yu2005_fig4_infeasible.json", "-o", gains});
  EXPECT_EQ(r.exit_code, 3) << r;
  EXPECT_TRUE(Contains(r.out, "eq. (42)"));
  EXPECT_TRUE(Contains(r.out, "% over"));
  EXPECT_TRUE(dir.Entries().empty());
}

TEST(Tune, NoFeasibleCandidateExitsFour) {
  const TempDir dir;
  nlohmann::json j = SmallTuneSpec();
  j["specs"]["settle_deadline"] = 0.05;
  const std::string spec = WriteSpec(dir, j);
  const RunResult r = RunTsmTune({spec, "-o", dir.File("gains.json")});
  EXPECT_EQ(r.exit_code, 4) << r;
  EXPECT_TRUE(Contains(r.out, "no_feasible_candidate"));
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"spec.json"});
}

TEST(Tune, UnknownTuningKeyIsBadInput) {
  const TempDir dir;
  nlohmann::json j = SmallTuneSpec();
  j["tuning"]["objetive"] = "peak_torque";
  const RunResult r = RunTsmTune({WriteSpec(dir, j), "-o", dir.File("g.json")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "/tuning/objetive"));
}

TEST(Tune, TuningOverridesReplaceSpecFields) {
  const TempDir dir;
  const std::string gains = dir.File("g.json");
  const RunResult r = RunTsmTune({WriteSpec(dir, SmallTuneSpec()), "-o", gains, "--tuning",
                                  "global_method=cmaes", "--tuning", "early_stop=true"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(Contains(r.out, "CMA-ES"));
  std::ifstream in(gains);
  const nlohmann::json g = nlohmann::json::parse(in);
  EXPECT_EQ(g["tuning"]["global_method"], "cmaes");
  EXPECT_EQ(g["tuning"]["early_stop"], true);
  EXPECT_EQ(g["tuning"]["starts"], 1);  // from the spec
}

TEST(Tune, BadTuningOverridesAreBadInput) {
  const TempDir dir;
  const std::string spec = WriteSpec(dir, SmallTuneSpec()), gains = dir.File("g.json");
  const struct {
    const char* assignment;
    const char* expected;
  } cases[] = {{"objetive=1", "--tuning: \"objetive=1\": expected KEY=VALUE"},
               {"global_method", "expected KEY=VALUE"},
               {"global_method=cma", "/tuning/global_method"},
               {"population=3", "/tuning/population"},
               {"starts=0", "/tuning/starts"},
               {"starts=13", "at most global_evaluations (12) starts"},
               {"early_stop=yes", "/tuning/early_stop"},
               {"spec_step_selection=1", "/tuning/spec_step_selection"}};
  for (const auto& c : cases) {
    const RunResult r = RunTsmTune({spec, "-o", gains, "--tuning", c.assignment});
    EXPECT_EQ(r.exit_code, 2) << c.assignment << r;
    EXPECT_TRUE(Contains(r.err, c.expected)) << c.assignment << r;
    EXPECT_FALSE(std::filesystem::exists(gains)) << c.assignment;
  }
}

TEST(Tune, BoxOutsideTheAllowedRangeIsBadInput) {
  const TempDir dir;
  nlohmann::json j = SmallTuneSpec();
  j["tuning"]["box"] = {{"gamma", {0.5, 1.5}}};
  const RunResult r = RunTsmTune({WriteSpec(dir, j), "-o", dir.File("g.json")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "/tuning/box/gamma"));
  EXPECT_TRUE(Contains(r.err, "1 < gamma < 2"));
}

TEST(Tune, UnknownObjectiveIsBadInput) {
  const TempDir dir;
  nlohmann::json j = SmallTuneSpec();
  j["tuning"]["objective"] = "speed";
  const RunResult r = RunTsmTune({WriteSpec(dir, j), "-o", dir.File("g.json")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "/tuning/objective"));
  EXPECT_TRUE(Contains(r.err, "peak_torque"));
}

TEST(Tune, UnwritableOutputIsBadInputBeforeAnySearch) {
  const TempDir dir;
  const RunResult r =
      RunTsmTune({WriteSpec(dir, SmallTuneSpec()), "-o", dir.File("missing/g.json")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "does not exist"));
  EXPECT_EQ(r.out, "");
}

TEST(Tune, GainsFileForAnotherJointCountIsBadInput) {
  const TempDir dir;
  const std::string gains = dir.Write("g.json", R"({"law": "continuous_tsm", "gains":
      {"k1": [16, 16, 16], "k2": [16, 16, 16], "rho": [0.2, 0.2, 0.2], "beta": [0.5, 0.5, 0.5],
       "gamma": [1.48, 1.48, 1.48]}})");
  const RunResult r = RunTsmTune({"simulate", "problems/yu2005_fig4.json", "--gains", gains});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, gains));
  EXPECT_TRUE(Contains(r.err, "/gains/k1"));
  EXPECT_TRUE(Contains(r.err, "2 joints"));
}

TEST(Tune, MalformedGainsFileIsBadInput) {
  const TempDir dir;
  const std::string gains = dir.Write("g.json", "{\"gains\": ");
  const RunResult r = RunTsmTune({"analyze", "problems/yu2005_fig4.json", "--gains", gains});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "malformed JSON"));
}

}  // namespace
}  // namespace tsm::cli_test
