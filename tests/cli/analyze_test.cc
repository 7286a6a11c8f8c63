// `tsm-tune analyze`: the paper's Fig. 4 figures (Yu et al. 2005, eqs. 33-35,
// 41, 42) in the JSON and table outputs, scalar broadcast, and the
// continuous-law requirement.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "cli_test_util.h"

namespace tsm::cli_test {
namespace {

// Fig. 4: d̄ = 3, k1 = k2 = 16, ρ = 0.2, β = 0.5, γ = 1.48, η1 = η2 = 1,
// η3 = 0.1, q_error = 0.001, qdot_error = 0.01.
constexpr double kDelta1 = 3.0 / (16.0 - 1.0);                          // eq. (34): 0.2
const double kDelta2 = std::pow(3.0 / (16.0 - 1.0), 1.0 / 0.2);         // eq. (35): 0.2^5 = 0.00032
constexpr double kQFactor = 0.5 / (0.5 - 0.1) + 1.0;                    // eq. (42): 2.25
const double kQdotBound = std::pow(0.00032 / (0.5 - 0.1), 1.0 / 1.48);  // eq. (41)
constexpr double kDeltaRequired = 0.001 / 2.25;                         // eq. (42) inverted
// eq. (41) at Δ = delta_required: (Δ / (β − η3))^(1/γ) <= 0.01.
const double kGammaMax = std::log(kDeltaRequired / 0.4) / std::log(0.01);

nlohmann::json AnalyzeJson(const std::string& spec) {
  const RunResult r = RunTsmTune({"analyze", spec, "--json"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(r.err, "") << r;
  EXPECT_FALSE(Contains(r.out, "NaN")) << r.out;
  return nlohmann::json::parse(r.out);
}

TEST(Analyze, JsonHasThePaperFig4Values) {
  ASSERT_NEAR(kDelta2, 0.00032, 1e-15);
  ASSERT_NEAR(kGammaMax, 1.4771, 1e-4);
  const nlohmann::json out = AnalyzeJson(kFig4Path);
  EXPECT_EQ(out["spec"], "yu2005_fig4");
  EXPECT_EQ(out["resolved_spec"]["name"], "yu2005_fig4");
  EXPECT_TRUE(out["warnings"].is_array());
  EXPECT_TRUE(out["warnings"].empty()) << out["warnings"];
  ASSERT_EQ(out["joints"].size(), 2u);
  for (const nlohmann::json& j : out["joints"]) {
    for (const char* key : {"delta1", "delta2", "delta", "delta_tight", "q_error_bound",
                            "qdot_error_bound", "delta_required", "gamma_max"}) {
      ASSERT_TRUE(j.contains(key) && j[key].is_number()) << key << " in " << j.dump();
    }
    EXPECT_NEAR(j["d_bar"].get<double>(), 3.0, 1e-12);
    EXPECT_NEAR(j["delta1"].get<double>(), kDelta1, 1e-12);
    EXPECT_NEAR(j["delta1"].get<double>(), 0.2, 1e-12);
    EXPECT_NEAR(j["delta2"].get<double>(), 0.00032, 1e-15);
    EXPECT_NEAR(j["delta"].get<double>(), 0.00032, 1e-15);  // min(Δ1, Δ2), eq. (33)
    // Our tighter bound is positive and no larger than the paper's.
    EXPECT_GT(j["delta_tight"].get<double>(), 0.0);
    EXPECT_LE(j["delta_tight"].get<double>(), j["delta"].get<double>());
    EXPECT_NEAR(j["q_error_bound"].get<double>(), kQFactor * 0.00032, 1e-15);  // 0.00072
    EXPECT_NEAR(j["qdot_error_bound"].get<double>(), kQdotBound, 1e-12);
    EXPECT_NEAR(j["qdot_error_bound"].get<double>(), 0.0080815, 1e-6);
    EXPECT_NEAR(j["delta_required"].get<double>(), kDeltaRequired, 1e-15);
    EXPECT_NEAR(j["gamma_max"].get<double>(), kGammaMax, 1e-9);
    EXPECT_EQ(j["meets_q_error"], true);
    EXPECT_EQ(j["meets_qdot_error"], true);
  }
}

TEST(Analyze, TableShowsThePaperValues) {
  const RunResult r = RunTsmTune({"analyze", kFig4Path});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(Contains(r.out, "analysis of yu2005_fig4 (problems/yu2005_fig4.json)"));
  EXPECT_TRUE(Contains(r.out, "joint 1"));
  EXPECT_TRUE(Contains(r.out, "joint 2"));
  EXPECT_TRUE(Contains(r.out, "Delta1 (eq. 34)"));
  EXPECT_TRUE(Contains(r.out, "0.00032"));
  EXPECT_TRUE(Contains(r.out, "0.00072"));
  EXPECT_TRUE(Contains(r.out, "1.47712"));
  EXPECT_FALSE(Contains(r.out, "nan"));
}

// A sampled spec: the certified bound, and when the spec's own run is in an
// invariant set (docs/output.md, "certified"; the table prints the same
// values, report/certificate_report.cc); --no-entry leaves the entry out.
// From 10 mrad off the reference (the paper's 3 rad takes 3.2 s of tube to
// enter, which tests/study/spec_certificate_test.cc follows).
TEST(Analyze, ASampledSpecHasTheCertifiedBoundAndTheEntryTime) {
  TempDir dir;
  std::ifstream in("problems/yu2005_fig4_1khz.json");
  nlohmann::json spec = nlohmann::json::parse(in);
  spec["initial_state"] = {{"q", {0.01, 0.01}}, {"qdot", {0.9, 2.0}}};  // q̇_d(0) = A ω
  const std::string path = WriteSpec(dir, spec);
  const nlohmann::json c = AnalyzeJson(path)["certified"];
  ASSERT_TRUE(c["certified"].get<bool>()) << c.dump();
  ASSERT_TRUE(c["entry"]["entered"].get<bool>()) << c["entry"].dump();
  const double t = c["entry"]["time"].get<double>();
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 6.0);  // within the horizon
  for (const nlohmann::json& j : c["joints"]) {
    EXPECT_EQ(j["entry_time"].get<double>(), t);
    EXPECT_GE(j["entered"]["q_error"].get<double>(), 0.0);
    EXPECT_GE(j["entered"]["w_bar"].get<double>(), j["d_bar"].get<double>());
    EXPECT_GT(j["command_rate"].get<double>(), 0.0);
    // The spec's q noise (σ = 1e-5 rad, taken at 5σ) and q̇ noise (1e-4 rad/s).
    EXPECT_GE(j["input_error_q"].get<double>(), 5e-5);
    EXPECT_GE(j["input_error_qdot"].get<double>(), 5e-4);
  }
  const RunResult without = RunTsmTune({"analyze", path, "--no-entry", "--json"});
  ASSERT_EQ(without.exit_code, 0) << without;
  const nlohmann::json w = nlohmann::json::parse(without.out)["certified"];
  EXPECT_FALSE(w.contains("entry"));
  ASSERT_EQ(w["joints"].size(), c["joints"].size());
  for (size_t i = 0; i < w["joints"].size(); ++i) {
    EXPECT_EQ(w["joints"][i]["q_error"], c["joints"][i]["q_error"]);  // S is the same
    EXPECT_FALSE(w["joints"][i].contains("entry_time"));
  }
}

// A torque-rate limit (docs/sampled_certificate.md, "A torque-rate limit"):
// certified where the command's rate on the set is within it, with the same
// set; below it no certificate, and the reason names the joint and the limit.
TEST(Analyze, ATorqueRateLimitIsCertifiedWhereTheCommandMovesWithinIt) {
  TempDir dir;
  std::ifstream in("problems/yu2005_fig4_1khz.json");
  nlohmann::json spec = nlohmann::json::parse(in);
  auto certified = [&](const std::string& name) {
    const RunResult r = RunTsmTune({"analyze", WriteSpec(dir, spec, name), "--no-entry", "--json"});
    EXPECT_EQ(r.exit_code, 0) << r;
    return nlohmann::json::parse(r.out)["certified"];
  };
  const nlohmann::json free = certified("free.json");
  ASSERT_TRUE(free["certified"].get<bool>()) << free.dump();
  std::vector<double> rate;
  for (const nlohmann::json& j : free["joints"]) rate.push_back(j["command_rate"].get<double>());

  spec["simulation"]["torque_rate_limit"] = {2.0 * rate[0], 2.0 * rate[1]};
  const nlohmann::json fast = certified("fast.json");
  ASSERT_TRUE(fast["certified"].get<bool>()) << fast.dump();
  for (int i = 0; i < 2; ++i) EXPECT_EQ(fast["joints"][i]["q_error"], free["joints"][i]["q_error"]);
  const RunResult table = RunTsmTune({"analyze", WriteSpec(dir, spec, "fast.json"), "--no-entry"});
  EXPECT_TRUE(Contains(table.out, "command's rate on the set [N.m/s]")) << table;

  spec["simulation"]["torque_rate_limit"] = {0.5 * rate[0], 2.0 * rate[1]};
  const nlohmann::json slow = certified("slow.json");
  EXPECT_FALSE(slow["certified"].get<bool>());
  EXPECT_TRUE(Contains(slow["reason"].get<std::string>(), "joint 1: the command may move at"))
      << slow.dump();
  EXPECT_TRUE(Contains(slow["reason"].get<std::string>(), "beyond the torque-rate limit"));
}

TEST(Analyze, ScalarIsAcceptedForEveryPerJointValue) {
  TempDir dir;
  nlohmann::json spec = Fig4Spec(0.0);
  spec["reference"]["amplitude"] = {0.6, 1.0};  // a genuine per-joint difference kept
  spec["initial_state"] = {{"q", 3.0}, {"qdot", 0.0}};
  spec["disturbance"]["bound"] = 3.0;
  spec["disturbance"]["signals"][0]["amplitude"] = 3.0;
  spec["disturbance"]["signals"][0]["omega"] = 1.0;
  spec["controller"] = {{"law", "continuous_tsm"},
                        {"k1", 16},
                        {"k2", 16},
                        {"rho", 0.2},
                        {"beta", 0.5},
                        {"gamma", 1.48}};
  spec["margins"] = {{"eta1", 1}, {"eta2", 1}, {"eta3", 0.1}};
  spec["specs"] = {{"q_error", 0.001}, {"qdot_error", 0.01}};
  const nlohmann::json scalar = AnalyzeJson(WriteSpec(dir, spec));
  const nlohmann::json arrays = AnalyzeJson(kFig4Path);
  ASSERT_EQ(scalar["joints"].size(), 2u);
  EXPECT_EQ(scalar["joints"], arrays["joints"]);
  // The resolved spec shows the broadcast values.
  const nlohmann::json& c = scalar["resolved_spec"]["controller"];
  for (const char* key : {"k1", "k2", "rho", "beta", "gamma"}) {
    ASSERT_TRUE(c[key].is_array()) << key;
    EXPECT_EQ(c[key].size(), 2u) << key;
    EXPECT_EQ(c[key][0], c[key][1]) << key;
  }
  EXPECT_EQ(scalar["resolved_spec"]["margins"], arrays["resolved_spec"]["margins"]);
  EXPECT_EQ(scalar["resolved_spec"]["specs"], arrays["resolved_spec"]["specs"]);
}

TEST(Analyze, SaysWhenTheSpecsLawIsNotCoveredByTheBounds) {
  const RunResult r = RunTsmTune({"analyze", "problems/yu2005_double_power.json"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(Contains(r.out,
                       "warning: the spec's law double_power_tsm is not covered by the "
                       "paper's bounds (eqs. 33-42)"));
  const RunResult own = RunTsmTune({"analyze", "problems/yu2005_fig3.json"});
  EXPECT_EQ(own.exit_code, 0) << own;
  EXPECT_FALSE(Contains(own.out, "not covered"));
}

TEST(Analyze, NeedsTheContinuousLawGains) {
  TempDir dir;
  nlohmann::json spec = Fig4Spec();
  spec["controller"] = {{"law", "discontinuous_tsm"}, {"k", 20}, {"beta", 0.5}, {"gamma", 1.48}};
  const std::string path = WriteSpec(dir, spec);
  const RunResult r = RunTsmTune({"analyze", path});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, path + ": /controller: "));
  EXPECT_TRUE(Contains(r.err, "k1, k2 and rho are required"));
  EXPECT_EQ(r.out, "");
}

// A file name is bytes: one that is not UTF-8 is echoed in the JSON outputs
// with U+FFFD for its invalid byte, not refused as an internal error (exit 1).
TEST(Analyze, AndSimulateEchoAGainsFileNameThatIsNotUtf8) {
  TempDir dir;
  const std::string gains = dir.File("g\xff.gains.json");
  fs::copy_file("reports/yu2005_tune/yu2005_fig4_tune.gains.json", gains);
  const std::string spec = WriteSpec(dir, Fig4Spec());
  for (const char* command : {"analyze", "simulate"}) {
    const RunResult r = RunTsmTune({command, spec, "--gains", gains, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r;
    EXPECT_TRUE(Contains(r.out, "g\xEF\xBF\xBD.gains.json")) << r.out.substr(0, 2000);
    EXPECT_TRUE(nlohmann::json::accept(r.out));
  }
}

}  // namespace
}  // namespace tsm::cli_test
