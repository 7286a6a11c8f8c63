// `tsm-tune excite` end to end on robots/puma560.urdf with a small budget:
// the three files, their contents against each other and the limits, the
// reference accepted by a problem spec (`tsm-tune analyze` on a copy of
// problems/puma560_track.json), --seed and --json; Ctrl-C stops cleanly with
// nothing written; bad specs end with exit 2, the JSON path in the message,
// and no files.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "cli_test_util.h"

namespace tsm::cli_test {
namespace {

constexpr double kPeriod = 4.0, kRate = 250.0;

nlohmann::json ExciteSpec() {
  return {{"name", "puma_excite"},
          {"model",
           {{"model", "urdf"},
            {"file", fs::absolute("robots/puma560.urdf").string()},
            {"base_link", "base_link"},
            {"tip_link", "tool"}}},
          {"period", kPeriod},
          {"harmonics", 3},
          {"rate_hz", kRate},
          {"design_points", 40},
          {"velocity_limit", {3.0, 3.0, 3.0, 4.0, 4.0, 4.0}},
          {"acceleration_limit", 8.0},
          {"evaluations", 150},
          {"seed", 3}};
}

std::vector<std::vector<double>> CsvRows(const std::string& text, std::string& header) {
  std::istringstream in(text);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
    rows.push_back(row);
  }
  return rows;
}

TEST(ExciteCommandTest, WritesTheTrajectoryAndAReferenceAProblemSpecAccepts) {
  const TempDir dir;
  const std::string spec = WriteSpec(dir, ExciteSpec());
  const fs::path out = dir.path() / "out";
  const RunResult r = RunTsmTune({"excite", spec, "-o", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(Contains(r.out, "condition number"));

  const nlohmann::json e = nlohmann::json::parse(ReadFile(out / "excitation.json"));
  EXPECT_EQ(e.at("seed"), 3);
  EXPECT_EQ(e.at("evaluations"), 150);
  EXPECT_EQ(e.at("harmonics"), 3);
  EXPECT_NEAR(e.at("period").get<double>(), kPeriod, 1e-12);
  EXPECT_NEAR(e.at("omega_f").get<double>(), 2 * M_PI / kPeriod, 1e-12);
  EXPECT_LT(e.at("condition_number").get<double>(), e.at("start_condition_number").get<double>());
  EXPECT_EQ(e.at("coefficients").at("a").size(), 6u);
  EXPECT_EQ(e.at("coefficients").at("a").at(0).size(), 3u);
  const nlohmann::json& limits = e.at("limits");
  for (int j = 0; j < 6; ++j) {
    const double margin = limits.at("position_margin");
    EXPECT_GE(e.at("peaks").at("q_min").at(j).get<double>(),
              limits.at("lower").at(j).get<double>() + margin);
    EXPECT_LE(e.at("peaks").at("q_max").at(j).get<double>(),
              limits.at("upper").at(j).get<double>() - margin);
    EXPECT_LE(e.at("peaks").at("abs_qdot").at(j).get<double>(),
              limits.at("velocity").at(j).get<double>());
    EXPECT_LE(e.at("peaks").at("abs_qddot").at(j).get<double>(),
              limits.at("acceleration").at(j).get<double>());
    // The default offset: the midpoint of the joint's range.
    EXPECT_NEAR(
        e.at("q0").at(j).get<double>(),
        0.5 * (limits.at("lower").at(j).get<double>() + limits.at("upper").at(j).get<double>()),
        1e-12);
  }

  // One period at rate_hz plus t = period; its first row is the initial state.
  std::string header;
  const auto rows = CsvRows(ReadFile(out / "excitation.csv"), header);
  EXPECT_EQ(header.substr(0, 12), "t,q1,q2,q3,q");
  EXPECT_NE(header.find(",qdot1,"), std::string::npos);
  EXPECT_EQ(header.substr(header.size() - 7), ",qddot6");
  ASSERT_EQ(rows.size(), static_cast<size_t>(std::lround(kPeriod * kRate)) + 1);
  EXPECT_EQ(rows.front().size(), 19u);
  EXPECT_DOUBLE_EQ(rows.back()[0], kPeriod);
  EXPECT_NEAR(rows[1][0], 1.0 / kRate, 1e-12);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(rows.front()[1 + j], e.at("initial_state").at("q").at(j).get<double>(), 1e-9);
    EXPECT_NEAR(rows.front()[7 + j], e.at("initial_state").at("qdot").at(j).get<double>(), 1e-9);
    EXPECT_NEAR(rows.front()[1 + j], rows.back()[1 + j], 1e-9) << "periodic";
  }

  const nlohmann::json reference = nlohmann::json::parse(ReadFile(out / "reference.json"));
  EXPECT_EQ(reference.at("type"), "sinusoids");
  EXPECT_EQ(reference.at("terms").size(), 3u);
  // A problem spec takes it as its reference: the PUMA tracking task, started on the trajectory.
  std::ifstream in("problems/puma560_track.json");
  nlohmann::json problem = nlohmann::json::parse(in);
  for (const char* model : {"plant", "nominal"}) {
    problem[model]["file"] = fs::absolute("robots/puma560.urdf").string();
  }
  problem["reference"] = reference;
  problem["initial_state"]["q"] = e.at("initial_state").at("q");
  problem["initial_state"]["qdot"] = e.at("initial_state").at("qdot");
  const RunResult analyze =
      RunTsmTune({"analyze", WriteSpec(dir, problem, "problem.json"), "--no-entry", "--json"});
  EXPECT_EQ(analyze.exit_code, 0) << analyze;
  EXPECT_TRUE(LacksTemporaryFiles(dir));
}

TEST(ExciteCommandTest, SeedOverridesAndJsonPrintsTheReport) {
  const TempDir dir;
  nlohmann::json s = ExciteSpec();
  s["evaluations"] = 40;
  const std::string spec = WriteSpec(dir, s);
  const fs::path out = dir.path() / "out";
  const RunResult r = RunTsmTune({"excite", spec, "-o", out.string(), "--seed", "11", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const nlohmann::json printed = nlohmann::json::parse(r.out);
  EXPECT_EQ(printed.at("seed"), 11);
  EXPECT_EQ(printed.at("spec").at("seed"), 11);
  EXPECT_EQ(printed, nlohmann::json::parse(ReadFile(out / "excitation.json")));
}

TEST(ExciteCommandTest, InterruptStopsCleanlyAndWritesNothing) {
  const TempDir dir;
  nlohmann::json s = ExciteSpec();
  s["evaluations"] = 1000000;
  const std::string spec = WriteSpec(dir, s);
  const fs::path out = dir.path() / "out";
  const std::string err = dir.File("stderr");
  // The output folder is made just before the search: once it exists, wait a
  // little for the interrupt handler, then interrupt.
  EXPECT_EQ(RunAndInterrupt(dir, {"excite", spec, "-o", out.string()}, out,
                            std::chrono::milliseconds(300), err),
            130);
  EXPECT_TRUE(Contains(ReadFile(err), "interrupted; nothing written"));
  EXPECT_TRUE(fs::is_empty(out));
}

// Runs excite on ExciteSpec() patched by `patch` (null values remove keys);
// expects exit 2, each of `needles` in the message, and no output folder.
void ExpectBadSpec(const nlohmann::json& patch, const std::vector<std::string>& needles) {
  const TempDir dir;
  nlohmann::json s = ExciteSpec();
  s.merge_patch(patch);
  const fs::path out = dir.path() / "out";
  const RunResult r = RunTsmTune({"excite", WriteSpec(dir, s), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r;
  for (const std::string& n : needles) EXPECT_TRUE(Contains(r.err, n)) << r;
  EXPECT_FALSE(fs::exists(out)) << r;
}

TEST(ExciteCommandTest, BadSpecsNameTheirJsonPath) {
  ExpectBadSpec({{"velocity_limit", nullptr}}, {"/velocity_limit", "missing"});
  ExpectBadSpec({{"velocity_limit", {3.0, -1.0, 3.0, 4.0, 4.0, 4.0}}},
                {"/velocity_limit/1", "> 0 rad/s"});
  ExpectBadSpec({{"acceleration_limit", 0.0}}, {"/acceleration_limit", "> 0"});
  ExpectBadSpec({{"harmonic", 4}}, {"/harmonic", "unknown key"});
  ExpectBadSpec({{"estimate", {{"friction", "stribeck"}}}}, {"/estimate/friction"});
  ExpectBadSpec({{"q0", {0.0, 0.0, 0.0, 0.0, 1.72, 0.0}}}, {"/q0", "joint"});
  ExpectBadSpec({{"q0", "optimize"}}, {"/q0", "optimise"});
  ExpectBadSpec({{"position_margin", 2.0}}, {"/position_margin", "joint"});
  ExpectBadSpec({{"design_points", 8}}, {"/design_points"});
  ExpectBadSpec({{"model", {{"model", "hong2002_two_link"}}}}, {"/model/model", "URDF"});
}

}  // namespace
}  // namespace tsm::cli_test
