// `tsm-tune` without a subcommand: --help, --version, the main job on a
// missing spec, no arguments at all, and misspelt commands.
#include <gtest/gtest.h>

#include "cli_test_util.h"

namespace tsm::cli_test {
namespace {

TEST(Main, HelpExitsZero) {
  const RunResult r = RunTsmTune({"--help"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(Contains(r.out, "analyze"));
  EXPECT_TRUE(Contains(r.out, "simulate"));
  EXPECT_TRUE(Contains(r.out, "--version"));
}

TEST(Main, SubcommandHelpExitsZero) {
  const RunResult a = RunTsmTune({"analyze", "--help"});
  EXPECT_EQ(a.exit_code, 0) << a;
  EXPECT_TRUE(Contains(a.out, "--json"));
  const RunResult s = RunTsmTune({"simulate", "-h"});
  EXPECT_EQ(s.exit_code, 0) << s;
  EXPECT_TRUE(Contains(s.out, "--law"));
  EXPECT_TRUE(Contains(s.out, "--csv"));
}

TEST(Main, VersionExitsZero) {
  const RunResult r = RunTsmTune({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(Contains(r.out, std::string("tsm-tune ") + TSM_VERSION));
}

TEST(Main, TuningANonexistentSpecIsBadInput) {
  const RunResult r = RunTsmTune({"no/such/spec.json"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "no/such/spec.json"));
  EXPECT_TRUE(Contains(r.err, "cannot open"));
}

TEST(Main, NoArgumentsPrintsUsageAndIsBadInput) {
  const RunResult r = RunTsmTune({});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "Usage:"));
  EXPECT_TRUE(Contains(r.err, "analyze"));
}

TEST(Main, UnknownTopLevelOption) {
  const RunResult r = RunTsmTune({"--frobnicate"});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "--frobnicate"));
}

TEST(Main, MisspeltCommandGetsASuggestion) {
  for (const auto& [typed, meant] :
       std::vector<std::pair<std::string, std::string>>{{"analyse", "analyze"},
                                                        {"simulat", "simulate"},
                                                        {"robustt", "robust"},
                                                        {"Merge", "merge"}}) {
    const RunResult r = RunTsmTune({typed, "problems/yu2005_fig4.json"});
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_EQ(r.out, "") << r;
    EXPECT_TRUE(Contains(r.err, "unknown command '" + typed + "'; did you mean '" + meant + "'?"))
        << r;
  }
}

TEST(Main, FarWordsAndPathsGetNoSuggestion) {
  // A word far from every command, or a path, is the main job's spec.
  for (const std::string arg : {"frobnicate", "no/analyse"}) {
    const RunResult r = RunTsmTune({arg});
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_FALSE(Contains(r.err, "did you mean")) << r;
    EXPECT_TRUE(Contains(r.err, "cannot open")) << r;
  }
}

}  // namespace
}  // namespace tsm::cli_test
