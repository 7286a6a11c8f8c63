// `tsm-tune falsify` end to end: on the paper's task at 1 kHz it finds a
// violation (exit 5) that `simulate --scenario` replays bit for bit, with the
// same files on one and two threads; loose specs give exit 0; Ctrl-C writes
// the best case so far (exit 130); bad input ends with exit 2, the field
// named, and nothing written.
#include <gtest/gtest.h>

#include <chrono>

#include "cli_test_util.h"

namespace tsm::cli_test {
namespace {

constexpr const char* kFig4Khz = "problems/yu2005_fig4_1khz.json";

nlohmann::json ReadJson(const fs::path& p) { return nlohmann::json::parse(ReadFile(p)); }

TEST(FalsifyCommandTest, FindsAViolationOfThePapersTaskThatSimulateReplays) {
  const TempDir dir;
  const fs::path one = dir.path() / "one", two = dir.path() / "two";
  const RunResult r =
      RunTsmTune({"falsify", kFig4Khz, "--budget", "60", "--threads", "1", "-o", one.string()});
  ASSERT_EQ(r.exit_code, 5) << r;
  EXPECT_TRUE(Contains(r.out, "a violation was found"));
  EXPECT_TRUE(Contains(r.out, "random sampling, 60 samples"));
  for (const char* f : {"worst.json", "falsify.json", "report.html"})
    EXPECT_TRUE(fs::exists(one / f)) << f;
  const nlohmann::json worst = ReadJson(one / "worst.json");
  const nlohmann::json falsify = ReadJson(one / "falsify.json");
  EXPECT_LT(worst["margin"]["value"].get<double>(), 0.0);
  EXPECT_EQ(falsify["evaluations"], 60);
  EXPECT_EQ(falsify["history"].size(), 60u);
  EXPECT_EQ(falsify["worst"], worst["margin"]);

  // The replay: the same metrics, bit for bit (shortest round-trip numbers).
  const RunResult replay =
      RunTsmTune({"simulate", kFig4Khz, "--scenario", (one / "worst.json").string(), "--json"});
  ASSERT_EQ(replay.exit_code, 0) << replay;
  EXPECT_EQ(nlohmann::json::parse(replay.out)["joints"], falsify["worst_metrics"]);

  const RunResult r2 =
      RunTsmTune({"falsify", kFig4Khz, "--budget", "60", "--threads", "2", "-o", two.string()});
  ASSERT_EQ(r2.exit_code, 5) << r2;
  EXPECT_EQ(ReadFile(one / "falsify.json"), ReadFile(two / "falsify.json"));
  EXPECT_EQ(ReadFile(one / "worst.json"), ReadFile(two / "worst.json"));
}

TEST(FalsifyCommandTest, LooseSpecsGiveExitZeroWithTheMarginFound) {
  const TempDir dir;
  nlohmann::json s = nlohmann::json::parse(ReadFile(kFig4Khz));
  s["specs"] = {{"q_error", {1.0, 1.0}}, {"qdot_error", {10.0, 10.0}}};
  s["simulation"]["horizon"] = 2.0;
  const RunResult r = RunTsmTune({"falsify", WriteSpec(dir, s), "--budget", "30", "--family",
                                  "bang_bang", "--no-random", "-o", dir.File("out")});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(Contains(r.out, "no violation found within the budget"));
  const nlohmann::json f = ReadJson(dir.path() / "out" / "falsify.json");
  EXPECT_GT(f["worst"]["value"].get<double>(), 0.0);
  EXPECT_EQ(f["family"], "bang_bang");
  EXPECT_FALSE(f.contains("random"));
}

TEST(FalsifyCommandTest, InterruptWritesTheBestCaseSoFar) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  EXPECT_EQ(RunAndInterrupt(dir, {"falsify", kFig4Khz, "--budget", "1000000", "-o", out.string()},
                            out, std::chrono::milliseconds(500), dir.File("stderr")),
            130);
  const nlohmann::json f = ReadJson(out / "falsify.json");
  EXPECT_TRUE(f["interrupted"].get<bool>());
  EXPECT_GT(f["evaluations"].get<int>(), 0);
  EXPECT_TRUE(fs::exists(out / "worst.json"));
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(FalsifyCommandTest, BadInputNamesTheFieldAndWritesNothing) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  RunResult r = RunTsmTune({"falsify", kFig4Khz, "--family", "square", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "--family"));
  r = RunTsmTune({"falsify", kFig4Khz, "--budget", "3", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r;
  nlohmann::json s = nlohmann::json::parse(ReadFile(kFig4Khz));
  s["robustness"] = {{"link_scale_percent", 120}};
  r = RunTsmTune({"falsify", WriteSpec(dir, s), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "link_scale_percent"));
  EXPECT_FALSE(fs::exists(out));

  // A scenario of the wrong size for the spec.
  const std::string scenario =
      dir.Write("worst.json", R"({"scenario": {"link_factors": [1, 1, 1], "q0_offset": [0, 0],
                                     "qdot0_offset": [0, 0]}})");
  r = RunTsmTune({"simulate", kFig4Khz, "--scenario", scenario});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "/scenario/link_factors"));
  EXPECT_TRUE(Contains(r.err, "worst.json"));
  r = RunTsmTune({"simulate", kFig4Khz, "--scenario", dir.File("missing.json")});
  EXPECT_EQ(r.exit_code, 2) << r;
}

}  // namespace
}  // namespace tsm::cli_test
