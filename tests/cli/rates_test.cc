// tsm-tune rates: the JSON contract, the report folder, agreement with the
// gains file's min_sample_rate_hz, and bad input.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_test_util.h"

namespace tsm::cli_test {
namespace {

constexpr const char* kTask = "problems/yu2005_fig4_tune.json";

TEST(Rates, JsonHasEveryRateAndTheAnswer) {
  const RunResult r = RunTsmTune({"rates", kTask, "--rates", "100,1000", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_FALSE(Contains(r.out, "NaN"));
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["min_sample_rate_hz"].is_number()) << j["reason"];
  const double min = j["min_sample_rate_hz"].get<double>();
  EXPECT_GT(min, 100.0);
  EXPECT_LE(min, 1000.0);
  EXPECT_TRUE(j["continuous"]["rate_hz"].is_null());
  EXPECT_TRUE(j["continuous"]["meets_specs"].get<bool>());
  EXPECT_FALSE(j["continuous"].contains("certified"));
  EXPECT_TRUE(j.contains("min_certified_rate_hz"));
  EXPECT_FALSE(j["certified_reason"].get<std::string>().empty());
  for (const nlohmann::json& p : j["rates"]) EXPECT_TRUE(p["certified"]["certified"].is_boolean());
  ASSERT_GE(j["rates"].size(), 3u);  // 100, 1000 and the bisection's
  double previous = 0.0;
  bool at_min = false;
  for (const nlohmann::json& p : j["rates"]) {
    const double rate = p["rate_hz"].get<double>();
    EXPECT_GT(rate, previous);  // ascending
    previous = rate;
    if (rate == min) at_min = p["meets_specs"].get<bool>();
    if (rate < min) {
      EXPECT_FALSE(p["meets_specs"].get<bool>()) << rate;
    }
    ASSERT_EQ(p["scenarios"].size(), 4u);  // the spec's tuning scenarios
    for (const nlohmann::json& s : p["scenarios"]) {
      ASSERT_EQ(s["joints"].size(), 2u);
      EXPECT_TRUE(s["joints"][0].contains("chattering_index"));
    }
    EXPECT_EQ(p["worst"]["final_abs_s_over_delta"].size(), 2u);
  }
  EXPECT_TRUE(at_min);
  // Δ of eq. (33) for the paper's gains: (3/15)^(1/0.2) = 0.00032.
  EXPECT_NEAR(j["continuous_time_bounds"]["delta"][0].get<double>(), 0.00032, 1e-15);
}

// The paper's gains settle in about 2.6 s (README, "Tuning"): with a 1 s
// deadline the design fails in continuous time, and that is an answer.
TEST(Rates, ADesignFailingInContinuousTimeAnswersNullWithTheReason) {
  const TempDir dir;
  std::ifstream in(kTask);
  nlohmann::json spec = nlohmann::json::parse(in);
  spec["specs"]["settle_deadline"] = 1.0;
  const RunResult r = RunTsmTune({"rates", WriteSpec(dir, spec), "--rates", "1000", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["min_sample_rate_hz"].is_null());
  EXPECT_TRUE(Contains(j["reason"].get<std::string>(), "fails even in continuous time"));
  EXPECT_TRUE(Contains(j["reason"].get<std::string>(), "settle_time_q"));
  EXPECT_FALSE(j["continuous"]["meets_specs"].get<bool>());
}

TEST(Rates, WritesTheReportFolder) {
  const TempDir dir;
  const std::string out = dir.File("rates");
  const RunResult r =
      RunTsmTune({"rates", kTask, "--rates", "300,1000", "--no-certificate", "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(Contains(r.out, "lowest sample rate meeting every spec on every scenario"));
  const nlohmann::json j = nlohmann::json::parse(ReadFile(out + "/rates.json"));
  EXPECT_TRUE(j.contains("min_sample_rate_hz"));
  const std::string html = ReadFile(out + "/rates.html");
  EXPECT_TRUE(Contains(html, "Sample rates of yu2005_fig4_tune"));
  EXPECT_TRUE(Contains(html, "<svg"));
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST(Rates, TheGainsFilesRateIsTheSweepsAnswer) {
  const std::string gains = "reports/yu2005_tune/yu2005_fig4_tune.gains.json";
  const RunResult r = RunTsmTune({"rates", kTask, "--gains", gains, "--no-certificate", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const nlohmann::json file = nlohmann::json::parse(ReadFile(gains));
  EXPECT_EQ(nlohmann::json::parse(r.out)["min_sample_rate_hz"], file["min_sample_rate_hz"]);
  EXPECT_EQ(nlohmann::json::parse(r.out)["controller"], file["gains"]);
}

TEST(Rates, BadRatesAndFilesAreBadInput) {
  struct Case {
    std::vector<std::string> args;
    const char* says;
  };
  const Case cases[] = {
      {{"rates", kTask, "--rates", "0"}, "expected sample rates in (0, 1e7) Hz, found '0'"},
      {{"rates", kTask, "--rates", "100,abc"}, "found 'abc'"},
      {{"rates", "missing.json"}, "missing.json"},
      {{"rates", kTask, "--gains", "missing.gains.json"}, "missing.gains.json"},
  };
  for (const Case& c : cases) {
    const RunResult r = RunTsmTune(c.args);
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_EQ(r.out, "") << r;
    EXPECT_TRUE(Contains(r.err, c.says)) << r;
  }
}

}  // namespace
}  // namespace tsm::cli_test
