// tsm-tune SPEC.json --pareto and tsm-tune pick: the front folder, its
// determinism across thread counts, a picked point feeding every command,
// and bad input.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_test_util.h"

namespace tsm::cli_test {
namespace {

// problems/yu2005_fig4_pareto.json with a small budget (the front only has to
// be valid) over 3.5 s (both bands are still checked from 3 s on).
nlohmann::json SmallParetoSpec() {
  std::ifstream in("problems/yu2005_fig4_pareto.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["tuning"]["pareto"] = {{"population", 8}, {"generations", 3}};
  j["simulation"]["horizon"] = 3.5;
  return j;
}

// SmallParetoSpec's front on two threads, searched once for the tests that read it.
struct SharedFront {
  SharedFront()
      : spec(WriteSpec(dir, SmallParetoSpec())),
        out(dir.File("front")),
        run(RunTsmTune({spec, "--pareto", "-o", out, "--threads", "2"})) {}
  TempDir dir;
  std::string spec, out;
  RunResult run;
};
const SharedFront& FrontOnTwoThreads() {
  static const SharedFront front;
  return front;
}

TEST(Pareto, WritesAVerifiedFrontThatPickFeedsIntoEveryCommand) {
  const TempDir dir;
  const SharedFront& front = FrontOnTwoThreads();
  const std::string &spec = front.spec, &out = front.out;
  ASSERT_EQ(front.run.exit_code, 0) << front.run;
  const nlohmann::json f = nlohmann::json::parse(ReadFile(out + "/front.json"));
  EXPECT_EQ(f["objectives"], nlohmann::json({"peak_torque", "chattering", "q_error_bound"}));
  ASSERT_GE(f["points"].size(), 1u);
  EXPECT_LT(f["knee"].get<size_t>(), f["points"].size());
  EXPECT_GT(f["hypervolume"].get<double>(), 0.0);
  // The first population, 3 generations and the spec's gains put in the first population.
  EXPECT_EQ(f["evaluations"].get<int>(), 8 * 4 + 1);
  for (const nlohmann::json& p : f["points"]) {
    for (const nlohmann::json& v : p["verification"]) EXPECT_TRUE(v["meets_specs"].get<bool>());
    for (const char* name : {"peak_torque", "chattering", "q_error_bound"}) {
      EXPECT_LT(p["objectives"][name].get<double>(), f["reference_point"][name].get<double>());
    }
  }
  EXPECT_TRUE(f["baseline"]["feasible"].is_boolean());
  EXPECT_TRUE(Contains(ReadFile(out + "/front.html"), "<svg"));

  const std::string gains = dir.File("knee.gains.json");
  const RunResult pick = RunTsmTune({"pick", out, "--knee", "-o", gains});
  ASSERT_EQ(pick.exit_code, 0) << pick;
  const nlohmann::json g = nlohmann::json::parse(ReadFile(gains));
  EXPECT_EQ(g["gains"], f["points"][f["knee"].get<size_t>()]["gains"]);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"simulate", spec, "--gains", gains},
        std::vector<std::string>{"analyze", spec, "--gains", gains, "--no-entry"},
        std::vector<std::string>{"rates", spec, "--gains", gains, "--rates", "1000"},
        std::vector<std::string>{"robust", spec, "--gains", gains, "--samples", "4", "-o",
                                 dir.File("robust")}}) {
    const RunResult c = RunTsmTune(args);
    EXPECT_EQ(c.exit_code, 0) << args[0] << "\n" << c;
  }
  // The simulated peak torque of the picked gains is the front's, at the spec's step.
  const RunResult sim = RunTsmTune({"simulate", spec, "--gains", gains, "--json"});
  double peak = 0.0;
  const nlohmann::json simulated = nlohmann::json::parse(sim.out);
  for (const nlohmann::json& j : simulated["joints"]) {
    peak = std::max(peak, j["peak_torque"].get<double>());
  }
  EXPECT_LE(peak, g["objectives"]["peak_torque"].get<double>() * (1.0 + 1e-12));
  // q_error_bound of the 1 kHz spec is the certified bound analyze prints, the worst joint.
  EXPECT_TRUE(Contains(f["definitions"]["q_error_bound"].get<std::string>(), "certified"));
  const RunResult an = RunTsmTune({"analyze", spec, "--gains", gains, "--no-entry", "--json"});
  ASSERT_EQ(an.exit_code, 0) << an;
  const nlohmann::json certified = nlohmann::json::parse(an.out)["certified"];
  ASSERT_TRUE(certified["certified"].get<bool>());
  double q = 0.0;
  for (const nlohmann::json& j : certified["joints"]) q = std::max(q, j["q_error"].get<double>());
  EXPECT_EQ(q, g["objectives"]["q_error_bound"].get<double>());
}

// min_sample_rate is the answer of `rates` over 100 Hz and 10 kHz.
TEST(Pareto, TheMinSampleRateObjectiveIsTheRatesAnswer) {
  const TempDir dir;
  nlohmann::json j = SmallParetoSpec();
  j["tuning"]["objectives"] = {"peak_torque", "min_sample_rate"};
  j["tuning"]["pareto"] = {{"population", 8}, {"generations", 1}};
  const std::string spec = WriteSpec(dir, j), out = dir.File("front");
  ASSERT_EQ(RunTsmTune({spec, "-o", out}).exit_code, 0);
  const std::string gains = dir.File("g.json");
  ASSERT_EQ(RunTsmTune({"pick", out, "--index", "0", "-o", gains}).exit_code, 0);
  const RunResult r =
      RunTsmTune({"rates", spec, "--gains", gains, "--rates", "100,10000", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(nlohmann::json::parse(r.out)["min_sample_rate_hz"],
            nlohmann::json::parse(ReadFile(gains))["objectives"]["min_sample_rate"]);
}

TEST(Pareto, TheFrontIsByteIdenticalOnOneAndTwoThreads) {
  const TempDir dir;
  const SharedFront& two = FrontOnTwoThreads();
  ASSERT_EQ(two.run.exit_code, 0) << two.run;
  const RunResult one = RunTsmTune({two.spec, "--pareto", "-o", dir.File("t1"), "--threads", "1"});
  ASSERT_EQ(one.exit_code, 0) << one;
  EXPECT_EQ(ReadFile(dir.File("t1/front.json")), ReadFile(two.out + "/front.json"));
}

TEST(Pareto, PickRefusesBadChoicesWithExitTwo) {
  const TempDir dir;
  const std::string& out = FrontOnTwoThreads().out;
  struct Case {
    std::vector<std::string> args;
    const char* says;
  };
  const Case cases[] = {
      {{"pick", out, "--index", "999", "-o", dir.File("g.json")}, "--index"},
      {{"pick", out, "--max", "torque=5", "-o", dir.File("g.json")}, "NAME=VALUE"},
      {{"pick", out, "--max", "peak_torque=1", "-o", dir.File("g.json")}, "no point"},
      {{"pick", out, "--knee", "--index", "0", "-o", dir.File("g.json")}, "exactly one"},
      {{"pick", dir.File("missing"), "--knee", "-o", dir.File("g.json")}, "front.json"},
  };
  for (const Case& c : cases) {
    const RunResult r = RunTsmTune(c.args);
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_TRUE(Contains(r.err, c.says)) << r;
  }
  EXPECT_FALSE(fs::exists(dir.File("g.json")));
}

TEST(Pareto, BadObjectivesAreBadInput) {
  struct Case {
    nlohmann::json tuning;
    const char* path;
  };
  const Case cases[] = {
      {{{"objectives", {"peak_torque"}}}, "/tuning/objectives"},
      {{{"objectives", {"peak_torque", "peak_torque"}}}, "/tuning/objectives/1"},
      {{{"objectives", {"peak_torque", "speed"}}}, "/tuning/objectives/1"},
      {{{"objectives", {"peak_torque", "chattering"}}, {"pareto", {{"population", 30}}}},
       "/tuning/pareto/population"},
      {{{"pareto", {{"population", 32}}}}, "/tuning/pareto"},
  };
  for (const Case& c : cases) {
    const TempDir dir;
    nlohmann::json spec = SmallParetoSpec();
    spec["tuning"] = c.tuning;
    const RunResult r = RunTsmTune({WriteSpec(dir, spec), "-o", dir.File("out")});
    EXPECT_EQ(r.exit_code, 2) << c.tuning.dump() << "\n" << r;
    EXPECT_TRUE(Contains(r.err, c.path)) << r;
  }
  const TempDir dir;
  const RunResult r =
      RunTsmTune({"problems/yu2005_fig4_tune.json", "--pareto", "-o", dir.File("x")});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "--pareto needs \"objectives\""));
}

}  // namespace
}  // namespace tsm::cli_test
