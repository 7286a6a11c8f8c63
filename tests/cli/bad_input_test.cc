// Bad input to `tsm-tune analyze` and `tsm-tune simulate` (every case runs
// for both commands): exit code 2, a message on stderr naming the file, the
// JSON path and what was expected, nothing on stdout, and — for simulate,
// which is always given --csv here — no output file.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_test_util.h"

namespace tsm::cli_test {
namespace {

class BadInput : public ::testing::TestWithParam<std::string> {
 protected:
  const std::string& command() const { return GetParam(); }

  /// Runs the command on the spec at `spec_path` (plus `extra` arguments)
  /// and checks the common contract of a rejection; returns stderr.
  std::string RunRejected(const std::string& spec_path,
                          const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {command(), spec_path};
    if (command() == "simulate") {
      args.push_back("--csv");
      args.push_back(csv_);
    }
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = RunTsmTune(args);
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_EQ(r.out, "") << r;
    EXPECT_FALSE(r.err.empty()) << r;
    EXPECT_FALSE(fs::exists(csv_)) << "output file created by a rejected run";
    EXPECT_TRUE(LacksTemporaryFiles(dir_));
    return r.err;
  }

  /// Writes `text` as the spec file, runs, and checks that stderr is
  /// "tsm-tune: error: <file>: <json_path>: ..." and holds every fragment.
  void ExpectRejectedText(const std::string& text, const std::string& json_path,
                          const std::vector<std::string>& fragments) {
    const std::string spec = dir_.Write("spec.json", text);
    const std::string err = RunRejected(spec);
    EXPECT_TRUE(Contains(err, "tsm-tune: error: " + spec + ": " + json_path + ": "));
    for (const std::string& f : fragments) EXPECT_TRUE(Contains(err, f));
  }
  void ExpectRejected(const nlohmann::json& spec, const std::string& json_path,
                      const std::vector<std::string>& fragments) {
    ExpectRejectedText(spec.dump(2), json_path, fragments);
  }
  /// Fig. 4 with `key` removed from the object at `parent` (a JSON pointer).
  void ExpectMissing(const std::string& parent, const std::string& key) {
    nlohmann::json j = Fig4Spec();
    ASSERT_EQ(j[nlohmann::json::json_pointer(parent)].erase(key), 1u) << parent << "/" << key;
    ExpectRejected(j, parent + "/" + key, {"missing required field \"" + key + "\""});
  }
  /// Fig. 4 with an unknown `key` added to the object at `parent`.
  void ExpectUnknownKey(const std::string& parent, const std::string& key,
                        const std::string& allowed_example) {
    nlohmann::json j = Fig4Spec();
    j[nlohmann::json::json_pointer(parent)][key] = 1.0;
    ExpectRejected(j, parent + "/" + key,
                   {"unknown key \"" + key + "\"", "allowed here: ", allowed_example});
  }
  /// Fig. 4 with the value at `pointer` replaced.
  void ExpectRejectedValue(const std::string& pointer, const nlohmann::json& value,
                           const std::string& json_path,
                           const std::vector<std::string>& fragments) {
    nlohmann::json j = Fig4Spec();
    j[nlohmann::json::json_pointer(pointer)] = value;
    ExpectRejected(j, json_path, fragments);
  }

  TempDir dir_;
  const std::string csv_ = dir_.File("out.csv");
};

// --- unreadable files --------------------------------------------------------

TEST_P(BadInput, MalformedJson) {
  ExpectRejectedText("{\"name\": \"x\",\n \"plant\": {", "/", {"malformed JSON", "line 2"});
}

TEST_P(BadInput, MalformedJsonTrailingComma) {
  ExpectRejectedText("{\"name\": \"x\",}", "/", {"malformed JSON"});
}

TEST_P(BadInput, EmptyFile) {
  ExpectRejectedText("", "/", {"expected a JSON object, found an empty file"});
}

TEST_P(BadInput, WhitespaceOnlyFile) { ExpectRejectedText(" \n\t\n", "/", {"empty file"}); }

TEST_P(BadInput, NonexistentFile) {
  const std::string spec = dir_.File("does_not_exist.json");
  const std::string err = RunRejected(spec);
  EXPECT_TRUE(Contains(err, "tsm-tune: error: " + spec + ": "));
  EXPECT_TRUE(Contains(err, "cannot open the file"));
}

TEST_P(BadInput, FolderInsteadOfSpecFile) {
  const std::string err = RunRejected(dir_.path().string());
  EXPECT_TRUE(Contains(err, dir_.path().string() + ": "));
  EXPECT_TRUE(Contains(err, "is a folder, expected a JSON file"));
}

TEST_P(BadInput, TopLevelNotAnObject) {
  ExpectRejectedText("[1, 2, 3]", "/", {"expected an object", "found an array of 3"});
}

// --- wrong types -------------------------------------------------------------

TEST_P(BadInput, StringWhereNumberExpected) {
  ExpectRejectedValue(
      "/controller/gamma", "1.48", "/controller/gamma",
      {"expected 2 numbers (one per joint) or one number", "found the string \"1.48\""});
}

TEST_P(BadInput, StringWhereScalarNumberExpected) {
  ExpectRejectedValue("/plant/m1", "18.8", "/plant/m1",
                      {"expected a number", "found the string \"18.8\""});
}

TEST_P(BadInput, ObjectWhereArrayExpected) {
  ExpectRejectedValue("/disturbance/signals", {{"type", "sinusoid"}}, "/disturbance/signals",
                      {"expected an array", "found an object"});
}

TEST_P(BadInput, ObjectWherePerJointArrayExpected) {
  ExpectRejectedValue("/initial_state/q", {{"q1", 3.0}, {"q2", 3.0}}, "/initial_state/q",
                      {"expected 2 numbers (one per joint) or one number", "found an object"});
}

TEST_P(BadInput, NullWhereNumberExpected) {
  ExpectRejectedValue("/controller/k1/1", nullptr, "/controller/k1/1",
                      {"expected a number", "found null"});
}

// --- missing required fields -------------------------------------------------

TEST_P(BadInput, MissingName) { ExpectMissing("", "name"); }
TEST_P(BadInput, MissingPlant) { ExpectMissing("", "plant"); }
TEST_P(BadInput, MissingPlantModel) { ExpectMissing("/plant", "model"); }
TEST_P(BadInput, MissingReference) { ExpectMissing("", "reference"); }
TEST_P(BadInput, MissingInitialState) { ExpectMissing("", "initial_state"); }
TEST_P(BadInput, MissingController) { ExpectMissing("", "controller"); }
TEST_P(BadInput, MissingControllerBeta) { ExpectMissing("/controller", "beta"); }
TEST_P(BadInput, MissingSpecs) { ExpectMissing("", "specs"); }
TEST_P(BadInput, MissingSpecsQError) { ExpectMissing("/specs", "q_error"); }

// --- unknown keys ------------------------------------------------------------

TEST_P(BadInput, UnknownTopLevelKey) { ExpectUnknownKey("", "controler", "controller"); }
TEST_P(BadInput, UnknownPlantKey) { ExpectUnknownKey("/plant", "m3", "m1, m2"); }
TEST_P(BadInput, UnknownSimulationKey) { ExpectUnknownKey("/simulation", "horizn", "horizon"); }
TEST_P(BadInput, UnknownSignalKey) {
  ExpectUnknownKey("/disturbance/signals/0", "amplitdue", "amplitude");
}

// --- per-joint arrays of the wrong length -------------------------------------

TEST_P(BadInput, PerJointArrayTooLong) {
  ExpectRejectedValue(
      "/controller/k1", {16, 16, 16}, "/controller/k1",
      {"expected 2 numbers (one per joint) or one number", "found an array of 3 ([16,16,16])"});
}

TEST_P(BadInput, PerJointArrayTooShort) {
  ExpectRejectedValue("/initial_state/q", {3.0}, "/initial_state/q",
                      {"expected 2 numbers (one per joint)", "found an array of 1"});
}

// --- out-of-range parameters -------------------------------------------------

TEST_P(BadInput, GammaAboveTwo) {
  ExpectRejectedValue("/controller/gamma", 2.3, "/controller/gamma",
                      {"gamma[0]", "2.3 is outside the allowed range (1, 2)"});
}

TEST_P(BadInput, GammaOne) {
  ExpectRejectedValue("/controller/gamma", {1.48, 1.0}, "/controller/gamma",
                      {"gamma[1]", "1 is outside the allowed range (1, 2)"});
}

TEST_P(BadInput, RhoAboveOne) {
  ExpectRejectedValue("/controller/rho", 1.5, "/controller/rho",
                      {"rho[0]", "1.5 is outside the allowed range (0, 1)"});
}

TEST_P(BadInput, RhoZero) {
  ExpectRejectedValue("/controller/rho", 0, "/controller/rho",
                      {"rho[0]", "0 is outside the allowed range (0, 1)"});
}

TEST_P(BadInput, BetaNegative) {
  ExpectRejectedValue("/controller/beta", -0.5, "/controller/beta",
                      {"beta[0]", "-0.5 must be finite and > 0"});
}

TEST_P(BadInput, K1Zero) {
  ExpectRejectedValue("/controller/k1", 0, "/controller/k1", {"k1[0]", "0 must be finite and > 0"});
}

TEST_P(BadInput, Eta1NotBelowK1) {
  ExpectRejectedValue("/margins/eta1", 16, "/margins/eta1",
                      {"expected eta1 < k1 (eq. 29)", "eta1[0] = 16 >= k1[0] = 16"});
}

TEST_P(BadInput, Eta3NotBelowBeta) {
  ExpectRejectedValue("/margins/eta3", {0.1, 0.6}, "/margins/eta3",
                      {"expected eta3 < beta", "eq. 40", "eta3[1] = 0.6 >= beta[1] = 0.5"});
}

TEST_P(BadInput, MassZero) {
  ExpectRejectedValue("/plant/m1", 0, "/plant/m1", {"m1: 0 must be finite and > 0"});
}

TEST_P(BadInput, MassNegative) {
  ExpectRejectedValue("/plant/m2", -13.2, "/plant/m2", {"m2: -13.2 must be finite and > 0"});
}

TEST_P(BadInput, HorizonZero) {
  ExpectRejectedValue("/simulation/horizon", 0, "/simulation/horizon",
                      {"horizon: 0 is outside the allowed range (0, "});
}

TEST_P(BadInput, HorizonNegative) {
  ExpectRejectedValue("/simulation/horizon", -1, "/simulation/horizon",
                      {"horizon: -1 is outside the allowed range (0, "});
}

TEST_P(BadInput, SampleRateZero) {
  nlohmann::json j = Fig4Spec();
  j["simulation"]["implementation"] = "sampled";
  j["simulation"]["sample_rate_hz"] = 0;
  ExpectRejected(j, "/simulation/sample_rate_hz",
                 {"sample_rate_hz: 0 is outside the allowed range (0, "});
}

TEST_P(BadInput, SampleRateNegative) {
  nlohmann::json j = Fig4Spec();
  j["simulation"]["implementation"] = "sampled";
  j["simulation"]["sample_rate_hz"] = -1000;
  ExpectRejected(j, "/simulation/sample_rate_hz",
                 {"sample_rate_hz: -1000 is outside the allowed range (0, "});
}

TEST_P(BadInput, IntegratorStepZero) {
  ExpectRejectedValue("/simulation/integrator", {{"dt", 0}}, "/simulation/integrator/dt",
                      {"integrator.dt: 0 is outside the allowed range (0, "});
}

TEST_P(BadInput, IntegratorStepNegative) {
  ExpectRejectedValue("/simulation/integrator", {{"dt", -1e-4}}, "/simulation/integrator/dt",
                      {"integrator.dt: -0.0001 is outside the allowed range (0, "});
}

TEST_P(BadInput, MeasurementNoiseWithTheContinuousImplementation) {
  ExpectRejectedValue("/simulation/measurement_noise", {{"q", 1e-4}},
                      "/simulation/measurement_noise",
                      {"measurement_noise needs \"implementation\": \"sampled\""});
}

TEST_P(BadInput, UnknownLawInTheSpec) {
  ExpectRejectedValue("/controller/law", "pid", "/controller/law",
                      {"expected one of \"discontinuous_tsm\" | \"boundary_layer_tsm\" | "
                       "\"continuous_tsm\"",
                       "found the string \"pid\""});
}

// --- options -----------------------------------------------------------------

TEST_P(BadInput, UnknownLawOption) {
  // simulate knows --law but not this value; analyze has no --law at all.
  const std::string spec = WriteSpec(dir_, Fig4Spec());
  const std::string err = RunRejected(spec, {"--law", "sliding_pid"});
  EXPECT_TRUE(Contains(err, "--law"));
  EXPECT_TRUE(Contains(err, "sliding_pid"));
  if (command() == "simulate") {
    EXPECT_TRUE(Contains(err, "continuous_tsm"));    // says what is allowed
    EXPECT_TRUE(Contains(err, "double_power_tsm"));  // every registered law
  }
}

TEST_P(BadInput, UnknownOption) {
  const std::string spec = WriteSpec(dir_, Fig4Spec());
  const std::string err = RunRejected(spec, {"--frobnicate"});
  EXPECT_TRUE(Contains(err, "--frobnicate"));
  EXPECT_TRUE(Contains(err, "not expected"));
}

TEST_P(BadInput, MissingSpecArgument) {
  const RunResult r = RunTsmTune({command()});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, "spec is required"));
}

TEST_P(BadInput, TwoSpecArguments) {
  const std::string spec = WriteSpec(dir_, Fig4Spec());
  const std::string err = RunRejected(spec, {spec});
  EXPECT_TRUE(Contains(err, "not expected"));
}

INSTANTIATE_TEST_SUITE_P(Commands, BadInput, ::testing::Values("analyze", "simulate"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
}  // namespace tsm::cli_test
