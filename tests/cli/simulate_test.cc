// `tsm-tune simulate`: the JSON contract on the paper's Fig. 4, the
// trajectory CSV (header, rows, atomic write), unwritable output paths, and
// the choice of law.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test_util.h"

namespace tsm::cli_test {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

/// j[key] is a finite number. (nlohmann writes NaN and inf as null, so a
/// metric that went NaN shows up here as a non-number.)
void ExpectFiniteNumber(const nlohmann::json& j, const std::string& key) {
  ASSERT_TRUE(j.contains(key)) << key << " missing in " << j.dump();
  ASSERT_TRUE(j[key].is_number()) << key << " = " << j[key].dump();
  EXPECT_TRUE(std::isfinite(j[key].get<double>())) << key;
}

std::string ExpectedCsvHeader() {
  std::string header = "t";
  for (int i = 1; i <= 2; ++i) {
    for (const char* c : {"q", "qdot", "qd", "qdotd", "e", "edot", "s", "tau_cmd", "tau", "d"}) {
      header += std::string(",") + c + "_" + std::to_string(i);
    }
  }
  return header;
}

TEST(Simulate, JsonOnThePaperFig4) {
  const RunResult r = RunTsmTune({"simulate", kFig4Path, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(r.err, "");
  EXPECT_FALSE(Contains(r.out, "NaN"));
  EXPECT_FALSE(Contains(r.out, "nan"));
  EXPECT_FALSE(Contains(r.out, "Infinity"));
  const nlohmann::json out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out["spec"], "yu2005_fig4");
  EXPECT_EQ(out["status"], "ok");
  EXPECT_EQ(out["law"], "continuous_tsm");
  EXPECT_EQ(out["implementation"], "continuous");
  EXPECT_NEAR(out["t_end"].get<double>(), 6.0, 1e-9);
  EXPECT_GT(out["steps"].get<double>(), 0);

  const nlohmann::json& th = out["thresholds"];
  EXPECT_EQ(th["q_error"], nlohmann::json({0.001, 0.001}));
  EXPECT_EQ(th["qdot_error"], nlohmann::json({0.01, 0.01}));
  ASSERT_EQ(th["s_band"].size(), 2u);
  for (const auto& band : th["s_band"]) EXPECT_NEAR(band.get<double>(), 0.00032, 1e-15);  // Δ
  EXPECT_NEAR(th["final_window_start"].get<double>(), 4.5, 1e-12);  // last quarter of 6 s
  EXPECT_DOUBLE_EQ(th["hf_cutoff_hz"].get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(th["time_resolution"].get<double>(), 1e-4);

  ASSERT_EQ(out["joints"].size(), 2u);
  for (const nlohmann::json& j : out["joints"]) {
    for (const char* key :
         {"settle_time_q", "settle_time_qdot", "reach_time_s", "final_abs_q_error",
          "final_abs_qdot_error", "final_abs_s", "peak_torque", "rms_torque", "chattering_index"}) {
      ExpectFiniteNumber(j, key);
    }
    // The paper's Fig. 4 meets its accuracy specs within the horizon.
    EXPECT_GT(j["settle_time_q"].get<double>(), 0.0);
    EXPECT_LT(j["settle_time_q"].get<double>(), 4.5);
    EXPECT_LT(j["settle_time_qdot"].get<double>(), 4.5);
    EXPECT_LT(j["reach_time_s"].get<double>(), 4.5);
    EXPECT_LE(j["final_abs_q_error"].get<double>(), 0.001);
    EXPECT_LE(j["final_abs_qdot_error"].get<double>(), 0.01);
    EXPECT_GE(j["final_abs_s"].get<double>(), 0.0);
    EXPECT_GT(j["peak_torque"].get<double>(), 0.0);
    EXPECT_GT(j["rms_torque"].get<double>(), 0.0);
    EXPECT_LE(j["rms_torque"].get<double>(), j["peak_torque"].get<double>());
    EXPECT_GE(j["chattering_index"].get<double>(), 0.0);
  }
  EXPECT_EQ(out["resolved_spec"]["name"], "yu2005_fig4");
}

TEST(Simulate, TableHasNoNaN) {
  TempDir dir;
  const RunResult r = RunTsmTune({"simulate", WriteSpec(dir, Fig4Spec())});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(
      Contains(r.out, "simulation of yu2005_fig4: law continuous_tsm, continuous, status ok"));
  EXPECT_FALSE(Contains(r.out, "nan"));
  EXPECT_FALSE(Contains(r.out, "inf "));
}

TEST(Simulate, ScalarIsAcceptedForEveryPerJointValue) {
  TempDir dir;
  nlohmann::json spec = Fig4Spec();
  spec["reference"]["amplitude"] = 0.6;
  spec["reference"]["omega"] = 1.5;
  spec["initial_state"] = {{"q", 3.0}, {"qdot", 0.0}};
  spec["controller"] = {{"law", "continuous_tsm"},
                        {"k1", 16},
                        {"k2", 16},
                        {"rho", 0.2},
                        {"beta", 0.5},
                        {"gamma", 1.48}};
  spec["specs"] = {{"q_error", 0.001}, {"qdot_error", 0.01}};
  const RunResult r = RunTsmTune({"simulate", WriteSpec(dir, spec), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out["status"], "ok");
  EXPECT_EQ(out["thresholds"]["q_error"], nlohmann::json({0.001, 0.001}));
  EXPECT_EQ(out["resolved_spec"]["reference"]["amplitude"], nlohmann::json({0.6, 0.6}));
  EXPECT_EQ(out["resolved_spec"]["controller"]["gamma"], nlohmann::json({1.48, 1.48}));
  ASSERT_EQ(out["joints"].size(), 2u);
  // Same reference, gains and start on both joints, and the error dynamics do
  // not depend on M (docs/paper.md): both joints track alike.
  EXPECT_NEAR(out["joints"][0]["final_abs_q_error"].get<double>(),
              out["joints"][1]["final_abs_q_error"].get<double>(), 1e-9);
}

TEST(Simulate, CsvHasTheHeaderAndOneRowPerRecordInterval) {
  TempDir dir;
  nlohmann::json spec = Fig4Spec(0.5);
  spec["simulation"]["record_interval"] = 0.01;
  const std::string spec_path = WriteSpec(dir, spec);
  const std::string csv = dir.File("trajectory.csv");
  const RunResult r = RunTsmTune({"simulate", spec_path, "--csv", csv});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(dir.Entries(),
            (std::vector<std::string>{"spec.json", "trajectory.csv"}));  // no *.tmp.*
  const std::vector<std::string> lines = Lines(ReadFile(csv));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], ExpectedCsvHeader());
  ASSERT_EQ(lines.size(), 1u + 51u);  // t = 0, 0.01, ..., 0.5
  for (size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> cells = Cells(lines[k]);
    ASSERT_EQ(cells.size(), 21u) << lines[k];
    EXPECT_NEAR(std::stod(cells[0]), 0.01 * (k - 1), 1e-9) << lines[k];
  }
  // The first row is the initial state: q = [3, 3], q̇ = 0, q_d(0) = 0.
  const std::vector<std::string> first = Cells(lines[1]);
  EXPECT_DOUBLE_EQ(std::stod(first[1]), 3.0);   // q_1
  EXPECT_DOUBLE_EQ(std::stod(first[2]), 0.0);   // qdot_1
  EXPECT_DOUBLE_EQ(std::stod(first[3]), 0.0);   // qd_1
  EXPECT_DOUBLE_EQ(std::stod(first[5]), 3.0);   // e_1
  EXPECT_DOUBLE_EQ(std::stod(first[11]), 3.0);  // q_2
  EXPECT_FALSE(Contains(ReadFile(csv), "nan"));
}

TEST(Simulate, CsvDefaultRecordIntervalIsOneMillisecond) {
  TempDir dir;
  const std::string csv = dir.File("t.csv");
  const RunResult r = RunTsmTune({"simulate", WriteSpec(dir, Fig4Spec(0.2)), "--csv", csv});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(Lines(ReadFile(csv)).size(), 1u + 201u);
}

TEST(Simulate, CsvReplacesAnExistingFile) {
  TempDir dir;
  const std::string csv = dir.Write("old.csv", std::string(200000, 'x') + "\n");
  const RunResult r = RunTsmTune({"simulate", WriteSpec(dir, Fig4Spec(0.1)), "--csv", csv});
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::string content = ReadFile(csv);
  EXPECT_EQ(content.find('x'), std::string::npos);
  EXPECT_EQ(Lines(content)[0], ExpectedCsvHeader());
  EXPECT_TRUE(LacksTemporaryFiles(dir));
}

TEST(Simulate, CsvWithJsonPrintsTheJson) {
  TempDir dir;
  const std::string csv = dir.File("t.csv");
  const RunResult r =
      RunTsmTune({"simulate", WriteSpec(dir, Fig4Spec(0.1)), "--csv", csv, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "ok");
  EXPECT_TRUE(fs::exists(csv));
}

// --- unwritable CSV paths: exit 2, a message, no file ----------------------------

void ExpectCsvRejected(const TempDir& dir, const std::string& csv,
                       const std::vector<std::string>& fragments) {
  const std::vector<std::string> before = dir.Entries();
  const RunResult r = RunTsmTune({"simulate", WriteSpec(dir, Fig4Spec()), "--csv", csv});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_EQ(r.out, "") << r;
  EXPECT_TRUE(Contains(r.err, "tsm-tune: error: " + csv + ": "));
  for (const std::string& f : fragments) EXPECT_TRUE(Contains(r.err, f));
  std::vector<std::string> after = dir.Entries();
  EXPECT_EQ(after, (std::vector<std::string>{"spec.json"}));
}

TEST(Simulate, CsvInANonexistentFolder) {
  TempDir dir;
  const std::string csv = dir.File("no_such_folder/out.csv");
  ExpectCsvRejected(dir, csv, {"folder " + dir.File("no_such_folder") + " does not exist"});
  EXPECT_FALSE(fs::exists(dir.File("no_such_folder")));
}

TEST(Simulate, CsvPathIsAFolder) {
  TempDir dir;
  ExpectCsvRejected(dir, dir.path().string(), {"is a folder, expected a file path"});
  EXPECT_TRUE(fs::is_directory(dir.path()));
}

TEST(Simulate, CsvUnderAFileUsedAsAFolder) {
  TempDir dir;
  TempDir other;
  const std::string file = other.Write("plain.txt", "x");
  ExpectCsvRejected(dir, file + "/out.csv", {"is not a folder"});
  EXPECT_EQ(ReadFile(file), "x");
}

TEST(Simulate, CsvWhereNoFileCanBeCreated) {
  // Tests may run as root, which ignores permission bits; no one can create
  // files in /proc.
  TempDir dir;
  const std::string csv = "/proc/tsm_cli_test_trajectory.csv";
  ExpectCsvRejected(dir, csv, {});
  EXPECT_FALSE(fs::exists(csv));
  const std::string csv2 = "/proc/self/tsm_cli_test_trajectory.csv";
  ExpectCsvRejected(dir, csv2, {"not writable"});
}

TEST(Simulate, CsvPathIsCheckedBeforeTheRun) {
  // A 600 s horizon takes about 12 s to simulate; the bad path must be
  // reported before that (the bound leaves room for a loaded machine).
  TempDir dir;
  const std::string csv = dir.File("missing/out.csv");
  const auto start = std::chrono::steady_clock::now();
  const RunResult r = RunTsmTune({"simulate", WriteSpec(dir, Fig4Spec(600.0)), "--csv", csv});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_LT(seconds, 6.0);
}

// --- laws ----------------------------------------------------------------------

TEST(Simulate, LawOptionSelectsAnotherLawOfTheSpec) {
  TempDir dir;
  nlohmann::json spec = Fig4Spec();
  spec["controller"]["k"] = 20;
  spec["controller"]["epsilon"] = 0.05;
  spec["controller"]["alpha"] = 1.5;  // with k1, k2, rho: the double-power law
  const std::string path = WriteSpec(dir, spec);
  for (const char* law :
       {"boundary_layer_tsm", "discontinuous_tsm", "continuous_tsm", "double_power_tsm"}) {
    const RunResult r = RunTsmTune({"simulate", path, "--law", law, "--json"});
    ASSERT_EQ(r.exit_code, 0) << r;
    const nlohmann::json out = nlohmann::json::parse(r.out);
    EXPECT_EQ(out["law"], law);
    EXPECT_EQ(out["status"], "ok");
  }
}

TEST(Simulate, LawWithoutItsGainsIsBadInput) {
  TempDir dir;
  const std::string path = WriteSpec(dir, Fig4Spec());
  const std::string csv = dir.File("out.csv");
  const RunResult r = RunTsmTune({"simulate", path, "--law", "discontinuous_tsm", "--csv", csv});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, path + ": /controller: "));
  EXPECT_TRUE(Contains(r.err, "law \"discontinuous_tsm\" needs \"k\" (missing)"));
  EXPECT_FALSE(fs::exists(csv));
}

TEST(Simulate, SampledImplementation) {
  TempDir dir;
  nlohmann::json spec = Fig4Spec();
  spec["simulation"]["implementation"] = "sampled";
  spec["simulation"]["sample_rate_hz"] = 1000;
  const RunResult r = RunTsmTune({"simulate", WriteSpec(dir, spec), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out["implementation"], "sampled");
  EXPECT_EQ(out["status"], "ok");
  EXPECT_FALSE(Contains(r.out, "NaN"));
}

}  // namespace
}  // namespace tsm::cli_test
