// `tsm-tune export`: the YAML (a ros2_control controller's parameters) and
// the flat JSON read back to the gains file's values bit for bit, in the
// documented layout; joint names from the spec's URDF or joint1 … jointN;
// the C++ header's shape (OuterLoop itself: export_header_test.cc); and bad
// input: exit 2, a message naming the file or option, no output file.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_test_util.h"
#include "tsm/common/bit_equal.h"

namespace tsm::cli_test {
namespace {

constexpr const char* kFig4Gains = "reports/yu2005_tune/yu2005_fig4_tune.gains.json";
constexpr const char* kPandaGains = "reports/panda/panda_tune.gains.json";
constexpr const char* kPandaSpec = "problems/panda_tune.json";
const std::vector<std::string> kContinuousKeys = {"k1", "k2", "rho", "beta", "gamma"};

nlohmann::json ReadJson(const std::string& path) { return nlohmann::json::parse(ReadFile(path)); }

RunResult Export(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"export"};
  all.insert(all.end(), args.begin(), args.end());
  return RunTsmTune(all);
}

// Every gain of `gains` (the gains file's "gains") equals `values(name)`
// bit for bit.
template <typename Values>
void ExpectSameGains(const nlohmann::json& gains, const std::vector<std::string>& keys,
                     Values values) {
  for (const std::string& key : keys) {
    const std::vector<double> expected = gains.at(key).get<std::vector<double>>();
    const std::vector<double> got = values(key);
    ASSERT_EQ(got.size(), expected.size()) << key;
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_TRUE(BitEqual(got[i], expected[i]))
          << key << "[" << i << "]: " << got[i] << " != " << expected[i];
    }
  }
}

std::vector<std::string> MapKeys(const YAML::Node& map) {
  std::vector<std::string> keys;
  for (const auto& kv : map) keys.push_back(kv.first.as<std::string>());
  return keys;
}

TEST(Export, YamlIsAControllerParameterFileWithTheExactGains) {
  const RunResult r = Export({kFig4Gains, "--format", "yaml"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(r.err, "");
  const YAML::Node root = YAML::Load(r.out);
  ASSERT_TRUE(root.IsMap());
  EXPECT_EQ(MapKeys(root), std::vector<std::string>{"tsm_controller"});
  EXPECT_EQ(MapKeys(root["tsm_controller"]), std::vector<std::string>{"ros__parameters"});
  const YAML::Node p = root["tsm_controller"]["ros__parameters"];
  std::vector<std::string> keys = {"joints", "law"};
  keys.insert(keys.end(), kContinuousKeys.begin(), kContinuousKeys.end());
  EXPECT_EQ(MapKeys(p), keys);  // in the law's descriptor order, then beta, gamma
  EXPECT_EQ(p["joints"].as<std::vector<std::string>>(),
            (std::vector<std::string>{"joint1", "joint2"}));
  EXPECT_EQ(p["law"].as<std::string>(), "continuous_tsm");
  ExpectSameGains(ReadJson(kFig4Gains)["gains"], kContinuousKeys,
                  [&](const std::string& k) { return p[k].as<std::vector<double>>(); });
  // The provenance is a comment.
  EXPECT_TRUE(Contains(r.out, "# Gains of spec \"yu2005_fig4_tune\" (law continuous_tsm)"));
  EXPECT_TRUE(Contains(r.out, "from yu2005_fig4_tune.gains.json"));
}

TEST(Export, JointNamesComeFromTheSpecsUrdf) {
  const RunResult r =
      Export({kPandaGains, "--format", "yaml", "--spec", kPandaSpec, "--name", "panda_tsm"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const YAML::Node p = YAML::Load(r.out)["panda_tsm"]["ros__parameters"];
  ASSERT_TRUE(p.IsMap()) << r.out;
  std::vector<std::string> urdf_joints;
  for (int i = 1; i <= 7; ++i) urdf_joints.push_back("panda_joint" + std::to_string(i));
  EXPECT_EQ(p["joints"].as<std::vector<std::string>>(), urdf_joints);
  ExpectSameGains(ReadJson(kPandaGains)["gains"], kContinuousKeys,
                  [&](const std::string& k) { return p[k].as<std::vector<double>>(); });

  const RunResult plain = Export({kPandaGains, "--format", "json"});
  ASSERT_EQ(plain.exit_code, 0) << plain;
  EXPECT_EQ(nlohmann::json::parse(plain.out)["joints"],
            (nlohmann::json{"joint1", "joint2", "joint3", "joint4", "joint5", "joint6", "joint7"}));
  // A spec of a built-in model has joint1 … jointN too.
  const RunResult fig4 = Export({kFig4Gains, "--format", "json", "--spec", kFig4Path});
  ASSERT_EQ(fig4.exit_code, 0) << fig4;
  EXPECT_EQ(nlohmann::json::parse(fig4.out)["joints"], (nlohmann::json{"joint1", "joint2"}));
}

TEST(Export, JsonIsFlatWithTheExactGains) {
  const RunResult r = Export({kPandaGains, "--format", "json", "--spec", kPandaSpec});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(r.err, "");
  const nlohmann::ordered_json out = nlohmann::ordered_json::parse(r.out);
  std::vector<std::string> keys;
  for (const auto& item : out.items()) keys.push_back(item.key());
  std::vector<std::string> expected = {"spec", "law", "joints"};
  expected.insert(expected.end(), kContinuousKeys.begin(), kContinuousKeys.end());
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(out["spec"], "panda_tune");
  EXPECT_EQ(out["law"], "continuous_tsm");
  EXPECT_EQ(out["joints"][6], "panda_joint7");
  ExpectSameGains(ReadJson(kPandaGains)["gains"], kContinuousKeys,
                  [&](const std::string& k) { return out[k].get<std::vector<double>>(); });
}

TEST(Export, OtherLawsExportTheirOwnParameters) {
  const std::string gains = "tests/cli/data/double_power_tsm.gains.json";
  const std::vector<std::string> keys = {"k1", "alpha", "k2", "rho", "beta", "gamma"};
  const RunResult yaml = Export({gains, "--format", "yaml"});
  ASSERT_EQ(yaml.exit_code, 0) << yaml;
  const YAML::Node p = YAML::Load(yaml.out)["tsm_controller"]["ros__parameters"];
  EXPECT_EQ(p["law"].as<std::string>(), "double_power_tsm");
  std::vector<std::string> all = {"joints", "law"};
  all.insert(all.end(), keys.begin(), keys.end());
  EXPECT_EQ(MapKeys(p), all);
  ExpectSameGains(ReadJson(gains)["gains"], keys,
                  [&](const std::string& k) { return p[k].as<std::vector<double>>(); });
  // Numbers are written as floating-point (10.0, never 10: a ROS 2 double
  // array parameter would not take an integer).
  EXPECT_TRUE(Contains(yaml.out, "k1: [10.0, 12.5]"));
}

TEST(Export, OutputFileHoldsWhatStdoutShows) {
  TempDir dir;
  for (const char* format : {"yaml", "json", "cpp"}) {
    const std::string out = dir.File(std::string("gains.") + format);
    const RunResult r = Export({kFig4Gains, "--format", format, "-o", out});
    ASSERT_EQ(r.exit_code, 0) << r;
    EXPECT_TRUE(Contains(r.out, "written to " + out));
    const RunResult printed = Export({kFig4Gains, "--format", format});
    ASSERT_EQ(printed.exit_code, 0) << printed;
    EXPECT_EQ(ReadFile(out), printed.out) << format;
  }
  EXPECT_TRUE(LacksTemporaryFiles(dir));
}

TEST(Export, CppHeaderIsSelfContainedAndStatesItsProvenance) {
  // An absolute path: the header names the file only, never its folder.
  const std::string gains = std::filesystem::absolute(kFig4Gains).string();
  const RunResult r = Export({gains, "--format", "cpp"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const std::string& h = r.out;
  EXPECT_EQ(h.rfind("#pragma once\n", 0), 0u) << h.substr(0, 200);
  std::vector<std::string> includes;
  std::istringstream lines(h);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("#include", 0) == 0) includes.push_back(line);
  }
  EXPECT_EQ(includes, std::vector<std::string>{"#include <cmath>"});
  EXPECT_TRUE(Contains(h, "namespace yu2005_fig4_tune {"));
  EXPECT_TRUE(Contains(h, "constexpr int kDof = 2;"));
  EXPECT_TRUE(Contains(h, "constexpr double k1[kDof] = {"));
  EXPECT_TRUE(Contains(h, "constexpr double gamma[kDof] = {"));
  EXPECT_TRUE(Contains(h,
                       "inline void OuterLoop(const double* q_err, const double* qdot_err, const "
                       "double* qddot_d,"));
  EXPECT_TRUE(Contains(h,
                       "Gains of spec \"yu2005_fig4_tune\" (law continuous_tsm), tuned by "
                       "tsm-tune 0.1.0, from yu2005_fig4_tune.gains.json"));
  EXPECT_TRUE(Contains(h, "multiplies v by M0 and adds C0 qdot + G0"));
  EXPECT_TRUE(Contains(h, "eq. (24)"));
  EXPECT_FALSE(Contains(h, std::filesystem::path(gains).parent_path().string()));

  const RunResult named = Export({kFig4Gains, "--format", "cpp", "--name", "arm_gains"});
  ASSERT_EQ(named.exit_code, 0) << named;
  EXPECT_TRUE(Contains(named.out, "namespace arm_gains {"));
}

// Bad input: exit 2, the message names `what`, and `-o` was not created.
void ExpectBadInput(const std::vector<std::string>& args, const std::vector<std::string>& what) {
  TempDir dir;
  const std::string out = dir.File("out.txt");
  std::vector<std::string> all = args;
  all.insert(all.end(), {"-o", out});
  const RunResult r = Export(all);
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_EQ(r.out, "") << r;
  for (const std::string& w : what) EXPECT_TRUE(Contains(r.err, w)) << r;
  EXPECT_FALSE(Contains(r.err, "internal error")) << r;
  EXPECT_TRUE(dir.Entries().empty()) << "left behind: " << dir.Entries().front();
}

TEST(Export, BadInputIsExitTwoNamingTheFileOrOption) {
  TempDir dir;
  nlohmann::json gains = ReadJson(kFig4Gains);
  const std::string malformed = dir.Write("malformed.gains.json", "{\"law\": ");
  gains["gains"]["gamma"] = {1.5, 2.5};
  const std::string out_of_range = dir.Write("range.gains.json", gains.dump());
  gains = ReadJson(kFig4Gains);
  gains["gains"]["k2"] = {16.0};
  const std::string short_k2 = dir.Write("short.gains.json", gains.dump());
  gains = ReadJson(kFig4Gains);
  gains["gains"].erase("rho");
  const std::string no_rho = dir.Write("norho.gains.json", gains.dump());

  ExpectBadInput({"missing.gains.json", "--format", "yaml"}, {"missing.gains.json"});
  ExpectBadInput({malformed, "--format", "json"}, {malformed});
  ExpectBadInput({out_of_range, "--format", "yaml"}, {out_of_range, "/gains/gamma", "2.5"});
  ExpectBadInput({short_k2, "--format", "cpp"}, {short_k2, "/gains/k2", "2 values"});
  ExpectBadInput({no_rho, "--format", "cpp"}, {no_rho, "rho"});
  ExpectBadInput({kFig4Gains, "--format", "xml"}, {"--format", "xml"});
  ExpectBadInput({kFig4Gains}, {"--format"});
  ExpectBadInput({kFig4Gains, "--format", "yaml", "--name", "1st-controller"},
                 {"--name", "1st-controller", "[A-Za-z_][A-Za-z0-9_]*"});
  ExpectBadInput({kFig4Gains, "--format", "cpp", "--name", "class"}, {"--name", "class"});
  ExpectBadInput({kFig4Gains, "--format", "json", "--name", "x"}, {"--name"});
  ExpectBadInput({kFig4Gains, "--format", "yaml", "--spec", kPandaSpec},
                 {kFig4Gains, "/gains/k1", "7 values", kPandaSpec, "7 joints"});
  ExpectBadInput({kFig4Gains, "--format", "yaml", "--spec", "missing_spec.json"},
                 {"missing_spec.json"});

  // An output path that cannot be written: nothing is written anywhere.
  const std::string unwritable = dir.File("no_such_folder/gains.yaml");
  const RunResult r = Export({kFig4Gains, "--format", "yaml", "-o", unwritable});
  EXPECT_EQ(r.exit_code, 2) << r;
  EXPECT_TRUE(Contains(r.err, unwritable)) << r;
  EXPECT_FALSE(std::filesystem::exists(dir.File("no_such_folder")));
}

}  // namespace
}  // namespace tsm::cli_test
