// URDF models in a problem spec ("model": "urdf"): the planar 2R written as
// robots/planar_2r.urdf must give the closed-form model's analysis, its file
// is found next to the spec, and every bad URDF or chain, a reference
// outside the URDF's joint limits and a singular M(q0) end with exit 2 and a
// message naming the spec, the JSON path and the URDF element.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "cli_test_util.h"

namespace tsm::cli_test {
namespace {

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const char* kPlanarUrdf = "robots/planar_2r.urdf";

nlohmann::json UrdfModel(const std::string& file) {
  return {{"model", "urdf"},
          {"file", file},
          {"base_link", "base"},
          {"tip_link", "tip"},
          {"gravity", {0.0, -9.81, 0.0}}};
}

// problems/planar_2r_quintic.json with the plant and the nominal model as
// URDFs: the plant robots/planar_2r.urdf (the closed form's default
// parameters), the nominal the same with links 10 % light, as in the spec.
nlohmann::json PlanarUrdfSpec(const std::string& file) {
  std::ifstream in("problems/planar_2r_quintic.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["simulation"]["horizon"] = 0.5;
  const nlohmann::json torque_limit = j["plant"]["torque_limit"];
  j["plant"] = UrdfModel(file);
  j["plant"]["torque_limit"] = torque_limit;
  j["nominal"] = UrdfModel(file);
  j["nominal"]["link_scale"] = {0.9, 0.9};
  return j;
}

std::string Edited(const std::string& from, const std::string& to) {
  std::string xml = ReadFile(kPlanarUrdf);
  const size_t at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? xml : xml.replace(at, from.size(), to);
}

class UrdfSpec : public ::testing::TestWithParam<std::string> {
 protected:
  // Runs the command on `spec`; checks exit 2, an empty stdout and that
  // stderr names the spec and `json_path` and holds every fragment.
  void ExpectRejected(const nlohmann::json& spec, const std::string& json_path,
                      const std::vector<std::string>& fragments) {
    const std::string path = WriteSpec(dir_, spec);
    const RunResult r = RunTsmTune({GetParam(), path});
    EXPECT_EQ(r.exit_code, 2) << r;
    EXPECT_EQ(r.out, "") << r;
    EXPECT_TRUE(Contains(r.err, "tsm-tune: error: " + path + ": " + json_path + ": "));
    for (const std::string& f : fragments) EXPECT_TRUE(Contains(r.err, f));
    EXPECT_FALSE(Contains(r.err, "[ERROR]")) << "the parser's own log leaked: " << r.err;
  }
  // The same with the plant's URDF replaced by `xml` (written next to the spec).
  void ExpectBadUrdf(const std::string& xml, const std::string& json_path,
                     const std::vector<std::string>& fragments) {
    dir_.Write("arm.urdf", xml);
    nlohmann::json spec = PlanarUrdfSpec("arm.urdf");
    spec["nominal"] = PlanarUrdfSpec(fs::absolute(kPlanarUrdf).string())["nominal"];
    ExpectRejected(spec, json_path, fragments);
  }

  TempDir dir_;
};

TEST(UrdfSpecTest, AnalysisEqualsTheClosedFormModel) {
  // Same arm, same 10 % light nominal model: d̄ (eq. 28 over the tube) and
  // every bound must agree with the closed-form spec to rounding.
  const TempDir dir;
  std::ifstream in("problems/planar_2r_quintic.json");
  nlohmann::json closed = nlohmann::json::parse(in);
  closed["simulation"]["horizon"] = 0.5;
  const RunResult a = RunTsmTune({"analyze", "--json", WriteSpec(dir, closed, "closed.json")});
  const RunResult b =
      RunTsmTune({"analyze", "--json",
                  WriteSpec(dir, PlanarUrdfSpec(fs::absolute(kPlanarUrdf).string()), "urdf.json")});
  ASSERT_EQ(a.exit_code, 0) << a;
  ASSERT_EQ(b.exit_code, 0) << b;
  const nlohmann::json ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  ASSERT_EQ(ja["joints"].size(), 2u);
  for (int i = 0; i < 2; ++i) {
    for (const char* key : {"d_bar", "delta", "q_error_bound", "qdot_error_bound", "k1_min"}) {
      const double x = ja["joints"][i][key], y = jb["joints"][i][key];
      EXPECT_NEAR(y, x, 1e-9 * std::abs(x)) << key << "[" << i << "]";
    }
  }
  EXPECT_EQ(jb["d_bar_region"]["level"], "torque");
  EXPECT_EQ(jb["d_bar_region"]["points_per_instant"], 7);  // q_d, 4 single-joint, 2 diagonal
  // Default tube half-width |q0 − q_d(0)| + q_error = 0.1 + 0.002 rad.
  EXPECT_NEAR(jb["d_bar_region"]["radius"][0].get<double>(), 0.102, 1e-15);
}

TEST(UrdfSpecTest, FileIsRelativeToTheSpecsFolderAndSimulates) {
  const TempDir dir;
  dir.Write("arm.urdf", ReadFile(kPlanarUrdf));
  const std::string spec = WriteSpec(dir, PlanarUrdfSpec("arm.urdf"));
  const RunResult r = RunTsmTune({"simulate", "--json", spec});
  ASSERT_EQ(r.exit_code, 0) << r;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["resolved_spec"]["plant"]["file"], "arm.urdf");
  EXPECT_EQ(j["resolved_spec"]["nominal"]["link_scale"], nlohmann::json({0.9, 0.9}));
}

TEST_P(UrdfSpec, MissingUrdfFile) {
  ExpectRejected(PlanarUrdfSpec("none.urdf"), "/plant/file", {"cannot open", "none.urdf"});
}

TEST_P(UrdfSpec, MalformedUrdf) {
  ExpectBadUrdf("<robot name=\"arm\"><link", "/plant/file", {"arm.urdf", "not a valid URDF"});
}

TEST_P(UrdfSpec, LinkNotInTheUrdf) {
  nlohmann::json spec = PlanarUrdfSpec(fs::absolute(kPlanarUrdf).string());
  spec["plant"]["tip_link"] = "hand";
  ExpectRejected(spec, "/plant/tip_link", {"no link named 'hand' in robot 'planar_2r'"});
}

TEST_P(UrdfSpec, PrismaticJoint) {
  ExpectBadUrdf(Edited("name=\"joint2\" type=\"revolute\"", "name=\"joint2\" type=\"prismatic\""),
                "/plant/file", {"arm.urdf", "joint 'joint2' on the chain is prismatic"});
}

TEST_P(UrdfSpec, FixedJointsOnly) {
  nlohmann::json spec = PlanarUrdfSpec(fs::absolute(kPlanarUrdf).string());
  spec["plant"]["base_link"] = "link2";
  ExpectRejected(spec, "/plant/tip_link", {"from link 'link2' to link 'tip' has 0 moving joints"});
}

TEST_P(UrdfSpec, NegativeMass) {
  ExpectBadUrdf(Edited("<mass value=\"6.0\"/>", "<mass value=\"-6.0\"/>"), "/plant/file",
                {"arm.urdf", "link 'link2' <inertial>: mass -6, expected a number >= 0 kg"});
}

TEST_P(UrdfSpec, InertiaNotPositiveSemidefinite) {
  ExpectBadUrdf(Edited("ixx=\"0.32\" ixy=\"0\"", "ixx=\"0.32\" ixy=\"1\""), "/plant/file",
                {"link 'link2' <inertial>: the inertia is not positive semidefinite"});
}

TEST_P(UrdfSpec, ReferenceOutsideTheJointLimits) {
  // The quintic move takes q2 from 0 to −0.8 rad over 2 s; a lower limit of
  // −0.5 rad is crossed at t = 1.13496 s (the quintic's 10τ³ − 15τ⁴ + 6τ⁵
  // = 0.625 at τ = t/2 = 0.567482, by bisection): the first 1 ms grid
  // instant past it is 1.135 s.
  const std::string xml = Edited(
      "<limit lower=\"-3.14159\" upper=\"3.14159\" effort=\"500\" velocity=\"10\"/>\n  "
      "</joint>\n  <joint name=\"tool\"",
      "<limit lower=\"-0.5\" upper=\"3.14159\" effort=\"500\" velocity=\"10\"/>\n  "
      "</joint>\n  <joint name=\"tool\"");
  dir_.Write("arm.urdf", xml);
  nlohmann::json spec = PlanarUrdfSpec("arm.urdf");
  spec["simulation"]["horizon"] = 3.0;
  ExpectRejected(
      spec, "/reference",
      {"q_d(t = 1.135 s) of joint 'joint2' (joint 2) is", "below its lower limit -0.5 rad"});
}

TEST_P(UrdfSpec, InitialStateOutsideTheJointLimits) {
  nlohmann::json spec = PlanarUrdfSpec(fs::absolute(kPlanarUrdf).string());
  spec["initial_state"]["q"] = {3.5, 0.0};
  ExpectRejected(spec, "/initial_state/q",
                 {"the initial position of joint 'joint1' (joint 1) is 3.5 rad, above its upper "
                  "limit 3.14159 rad"});
}

TEST_P(UrdfSpec, SingularInertiaAtTheInitialState) {
  // Link 2 without mass or inertia: nothing resists joint 2, M(q) is singular.
  std::string xml = Edited("<mass value=\"6.0\"/>", "<mass value=\"0\"/>");
  const std::string inertia =
      "ixx=\"0.32\" ixy=\"0\" ixz=\"0\" iyy=\"0.32\" iyz=\"0\" izz=\"0.32\"";
  xml.replace(xml.find(inertia), inertia.size(),
              "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"");
  ExpectBadUrdf(
      xml, "/plant",
      {"M(q) of the plant model is singular at the initial state", "joint 'joint2' moves no mass"});
}

TEST_P(UrdfSpec, SingularInertiaAlongTheReference) {
  // tests/data/urdf/singular_along_reference.urdf: joint 1 moves no mass
  // when q2 = π/2, where the quintic q_d from 0 to π is at mid-move (0.25 s).
  nlohmann::json spec =
      PlanarUrdfSpec(fs::absolute("tests/data/urdf/singular_along_reference.urdf").string());
  for (const char* model : {"plant", "nominal"}) spec[model]["gravity"] = {0.0, 0.0, -9.81};
  spec["nominal"].erase("link_scale");
  spec["reference"]["q_start"] = {0.0, 0.0};
  spec["reference"]["q_end"] = {0.5, M_PI};
  spec["reference"]["duration"] = 0.5;
  spec["initial_state"]["q"] = {0.0, 0.0};
  ExpectRejected(
      spec, "/plant",
      {"M(q) of the plant model is singular at q_d(t = ", "joint 'joint1' moves no mass"});
}

// URDF requires effort and velocity in <limit>: refused, naming the joint
// (every error urdfdom reports is quoted, not only its first).
TEST_P(UrdfSpec, LimitWithoutEffort) {
  ExpectBadUrdf(
      Edited("<limit lower=\"-3.14159\" upper=\"3.14159\" effort=\"500\" velocity=\"10\"/>",
             "<limit lower=\"-3.14159\" upper=\"3.14159\"/>"),
      "/plant/file", {"joint limit: no effort", "joint [joint1]"});
}

TEST_P(UrdfSpec, XacroFile) {
  nlohmann::json spec = PlanarUrdfSpec(fs::absolute("tests/data/urdf/arm.urdf.xacro").string());
  ExpectRejected(spec, "/plant/file", {"is a xacro file (macros, not a URDF): expand it first"});
}

TEST_P(UrdfSpec, MimicJointOnTheChain) {
  nlohmann::json spec = PlanarUrdfSpec(fs::absolute("tests/data/urdf/mimic.urdf").string());
  ExpectRejected(spec, "/plant/file", {"joint 'joint2' on the chain mimics joint 'joint1'"});
}

TEST_P(UrdfSpec, LockedJointOfTheChain) {
  nlohmann::json spec =
      PlanarUrdfSpec(fs::absolute("tests/data/urdf/revolute_side_branch.urdf").string());
  spec["plant"]["locked_joints"] = {{"joint2", 0.1}};
  ExpectRejected(spec, "/plant/locked_joints",
                 {"joint 'joint2' is a joint of the chain, which is not locked"});
  spec["plant"]["locked_joints"] = {{"side_pan", "up"}};
  ExpectRejected(spec, "/plant/locked_joints/side_pan",
                 {"expected a number, found the string \"up\""});
}

TEST_P(UrdfSpec, NegativeJointInertia) {
  nlohmann::json spec = PlanarUrdfSpec(fs::absolute(kPlanarUrdf).string());
  spec["plant"]["joint_inertia"] = {0.5, -1.0};
  ExpectRejected(spec, "/plant/joint_inertia", {"expected values >= 0"});
}

TEST_P(UrdfSpec, BadGravity) {
  nlohmann::json spec = PlanarUrdfSpec(fs::absolute(kPlanarUrdf).string());
  spec["plant"]["gravity"] = {0.0, -9.81};
  ExpectRejected(spec, "/plant/gravity", {"expected 3 numbers"});
}

TEST_P(UrdfSpec, RegionRadiusAtTheAccelerationLevel) {
  nlohmann::json spec = Fig4Spec();
  spec["disturbance"]["region_radius"] = {0.1, 0.1};
  ExpectRejected(spec, "/disturbance/region_radius", {"applies to level \"torque\" only"});
}

TEST_P(UrdfSpec, MujocoEngineNeedsAUrdfPlant) {
  nlohmann::json spec = Fig4Spec();
  spec["plant"]["engine"] = "mujoco";
  ExpectRejected(spec, "/plant/engine", {"engine \"mujoco\" needs a \"urdf\" plant model"});
}

TEST_P(UrdfSpec, UnknownEngine) {
  nlohmann::json spec = PlanarUrdfSpec(fs::absolute(kPlanarUrdf).string());
  spec["plant"]["engine"] = "bullet";
  ExpectRejected(spec, "/plant/engine", {"\"bullet\"", "tsm", "mujoco"});
}

TEST_P(UrdfSpec, BadMujocoOption) {
  nlohmann::json spec = PlanarUrdfSpec(fs::absolute(kPlanarUrdf).string());
  spec["plant"]["engine"] = "mujoco";
  spec["plant"]["mujoco"] = {{"bound_mass", -1.0}};
  ExpectRejected(spec, "/plant/mujoco/bound_mass", {"bound_mass", "-1"});
  spec["plant"]["mujoco"] = {{"inertials", "geoms"}};
  ExpectRejected(spec, "/plant/mujoco/inertials", {"model", "urdf"});
}

// A URDF with a revolute joint without <limit>, a locked side branch and the
// joint inertia from its transmissions: analyze and simulate say what they
// made of it, on stderr (warnings) and in --json ("models").
TEST(UrdfSpecTest, WhatWasLumpedLockedAndReadIsReported) {
  TempDir dir;
  std::string xml = ReadFile("tests/data/urdf/revolute_side_branch.urdf");
  const std::string limit =
      "<limit lower=\"-3.14159\" upper=\"3.14159\" effort=\"500\" velocity=\"10\"/>";
  xml.replace(xml.find(limit), limit.size(), "");  // joint1 unlimited
  dir.Write("arm.urdf", xml);
  nlohmann::json spec = PlanarUrdfSpec("arm.urdf");
  spec["plant"]["locked_joints"] = {{"side_pan", 0.5}};
  spec["nominal"]["locked_joints"] = {{"side_pan", 0.5}};
  const std::string path = WriteSpec(dir, spec);
  for (const std::string command : {"analyze", "simulate"}) {
    SCOPED_TRACE(command);
    const RunResult text = RunTsmTune({command, path});
    ASSERT_EQ(text.exit_code, 0) << text;
    EXPECT_EQ(Count(text.err, "tsm-tune: warning: "), 1u) << text.err;  // once, not per model
    EXPECT_TRUE(Contains(text.err,
                         "arm.urdf: joint 'joint1' is revolute without <limit>: taken "
                         "as unlimited"));
    if (command == "analyze") {
      EXPECT_TRUE(Contains(text.out, "plant model " +
                                         (fs::path(path).parent_path() / "arm.urdf").string() +
                                         ": joint side_pan locked at 0.5 (lumped into link1)"))
          << text.out;
    }
    const RunResult json = RunTsmTune({command, path, "--json"});
    ASSERT_EQ(json.exit_code, 0) << json;
    const nlohmann::json models = nlohmann::json::parse(json.out)["models"];
    EXPECT_EQ(models["plant"]["locked_joints"][0]["joint"], "side_pan");
    EXPECT_EQ(models["plant"]["locked_joints"][0]["position"], 0.5);
    EXPECT_EQ(models["plant"]["locked_joints"][0]["lumped_into"], "link1");
    EXPECT_EQ(models["plant"]["bodies"][0]["lumped"], nlohmann::json::array({"side"}));
    EXPECT_EQ(models["plant"]["unlimited_joints"], nlohmann::json::array({"joint1"}));
    EXPECT_EQ(models["nominal"]["bodies"][0]["mass"], 0.9 * 11.5);  // scaled, lumped
  }
}

// docs/urdf.md's worked example: Drake's Panda with its hand, as published
// (its model lines; the entry time, most of the run, is tested elsewhere).
TEST(UrdfSpecTest, TheVendorExampleOfTheManualRuns) {
  const RunResult r = RunTsmTune({"analyze", "examples/vendor_panda.json", "--no-entry"});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(r.err, "");
  for (const char* line :
       {"plant model robots/vendor/panda_arm_hand.urdf: lumped into panda_link7: panda_link8, "
        "panda_hand, panda_leftfinger, panda_rightfinger\n",
        "plant model robots/vendor/panda_arm_hand.urdf: joint panda_finger_joint1 locked at 0.02 "
        "(lumped into panda_link7)\n",
        "plant model robots/vendor/panda_arm_hand.urdf: fixed to the base, not simulated: "
        "panda_link0\n",
        "plant model robots/vendor/panda_arm_hand.urdf: joint inertia of panda_joint1: 0.605721456 "
        "kg·m² from <transmission name='panda_tran1'>"}) {
    EXPECT_TRUE(Contains(r.out, line));
  }
}

// "friction" on any model type (here the paper's two-link plant and the
// nominal model): resolved with its defaults, refused with the JSON path.
TEST(UrdfSpecTest, FrictionInTheModels) {
  TempDir dir;
  nlohmann::json spec = Fig4Spec();
  spec["plant"]["friction"] = {{"viscous", {1.0, 0.5}}, {"coulomb", {2.0, 1.0}}};
  spec["nominal"] = spec["plant"];
  spec["nominal"]["friction"]["coulomb_velocity"] = {0.01, 0.01};
  const RunResult r = RunTsmTune({"simulate", WriteSpec(dir, spec), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out["status"], "ok");
  const nlohmann::json& f = out["resolved_spec"]["plant"]["friction"];
  EXPECT_EQ(f["offset"], nlohmann::json::array({0.0, 0.0}));
  EXPECT_EQ(f["coulomb_velocity"], nlohmann::json::array({0.0, 0.0}));
  EXPECT_EQ(out["resolved_spec"]["nominal"]["friction"]["coulomb_velocity"],
            nlohmann::json::array({0.01, 0.01}));
  for (const auto& [key, value, path] :
       std::vector<std::tuple<std::string, nlohmann::json, std::string>>{
           {"coulomb", {-1.0, 0.0}, "/plant/friction/coulomb"},
           {"viscous", {1.0}, "/plant/friction/viscous"},
           {"stiction", {1.0, 1.0}, "/plant/friction/stiction"}}) {
    nlohmann::json bad = Fig4Spec();
    bad["plant"]["friction"] = {{key, value}};
    const RunResult e = RunTsmTune({"analyze", WriteSpec(dir, bad)});
    EXPECT_EQ(e.exit_code, 2) << e;
    EXPECT_TRUE(Contains(e.err, path + ": ")) << e;
  }
}

TEST(UrdfSpecTest, JointInertiaFromTransmissions) {
  nlohmann::json spec =
      PlanarUrdfSpec(fs::absolute("tests/data/urdf/drake_transmissions.urdf").string());
  spec["plant"]["joint_inertia"] = "from_transmissions";
  TempDir dir;
  const std::string path = WriteSpec(dir, spec);
  const RunResult r = RunTsmTune({"analyze", path, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  // gear_ratio² · rotor_inertia = 100² · 5e-5 and <dynamics armature="0.3">.
  EXPECT_EQ(out["resolved_spec"]["plant"]["joint_inertia"], nlohmann::json::array({0.5, 0.3}));
  const nlohmann::json& j = out["models"]["plant"]["joint_inertia"];
  EXPECT_TRUE(Contains(j[0]["source"].get<std::string>(), "<transmission name='joint1_tran'>"));
  EXPECT_TRUE(Contains(j[1]["source"].get<std::string>(), "<dynamics armature>"));
  spec["plant"]["joint_inertia"] = "from_urdf";
  const RunResult bad = RunTsmTune({"analyze", WriteSpec(dir, spec)});
  EXPECT_EQ(bad.exit_code, 2) << bad;
  EXPECT_TRUE(Contains(bad.err, "/plant/joint_inertia")) << bad;
}

TEST(UrdfSpecTest, MujocoEngineFromTheCommandLine) {
  const TempDir dir;
  // The override is echoed, the default is not (a short run shows it).
  const std::string short_spec =
      WriteSpec(dir, PlanarUrdfSpec(fs::absolute(kPlanarUrdf).string()), "short.json");
  const RunResult own = RunTsmTune({"simulate", "--json", short_spec});
  const RunResult mj = RunTsmTune({"simulate", "--json", "--engine", "mujoco", short_spec});
  ASSERT_EQ(own.exit_code, 0) << own;
  ASSERT_EQ(mj.exit_code, 0) << mj;
  const nlohmann::json a = nlohmann::json::parse(own.out), b = nlohmann::json::parse(mj.out);
  EXPECT_FALSE(a["resolved_spec"]["plant"].contains("engine"));
  EXPECT_EQ(b["resolved_spec"]["plant"]["engine"], "mujoco");
  EXPECT_EQ(b["status"], "ok");
  const RunResult table = RunTsmTune({"simulate", "--compare-engines", short_spec});
  ASSERT_EQ(table.exit_code, 0) << table;
  EXPECT_TRUE(Contains(table.out, "status tsm ok mujoco ok"));
  EXPECT_TRUE(Contains(table.out, "| joint | settle q err [s] tsm | settle q err [s] mujoco |"));
  EXPECT_TRUE(Contains(table.out, "\n| 2 |"));

  // Same plant, two integrators: the same settle times to 1 ms. Not to two
  // observation intervals (2e-5 s): MuJoCo holds the continuous law over each
  // step, a zero-order hold at 50 kHz, where the own RK4 evaluates it at its
  // stages and halves the steps that do not resolve it (measured 0.12 and
  // 0.52 ms; the sampled runs of the real arms agree to two intervals,
  // tests/study/engine_cross_check_test.cc).
  nlohmann::json j = PlanarUrdfSpec(fs::absolute(kPlanarUrdf).string());
  j["simulation"]["horizon"] = 2.2;  // past the move's end at 2 s; both joints settle by 0.65 s
  const RunResult both =
      RunTsmTune({"simulate", "--compare-engines", "--json", WriteSpec(dir, j, "settle.json")});
  ASSERT_EQ(both.exit_code, 0) << both;
  const nlohmann::json runs = nlohmann::json::parse(both.out);
  ASSERT_EQ(runs["mujoco"]["status"], "ok");
  for (int k = 0; k < 2; ++k) {
    const double ta = runs["tsm"]["joints"][k]["settle_time_q"],
                 tb = runs["mujoco"]["joints"][k]["settle_time_q"];
    EXPECT_NEAR(ta, tb, 1e-3) << "joint " << k + 1;
  }
}

TEST(UrdfSpecTest, RobustStudyComparesEnginesOnTheSameSamples) {
  const TempDir dir;
  nlohmann::json j = PlanarUrdfSpec(fs::absolute(kPlanarUrdf).string());
  j["simulation"] = {{"horizon", 0.5}, {"implementation", "sampled"}, {"sample_rate_hz", 1000}};
  j["robustness"] = {{"samples", 6}, {"link_scale_percent", 10}, {"engines", {"tsm", "mujoco"}}};
  const std::string spec = WriteSpec(dir, j);
  const std::string one = dir.File("one"), two = dir.File("two");
  ASSERT_EQ(RunTsmTune({"robust", spec, "--threads", "1", "-o", one}).exit_code, 0);
  const RunResult r = RunTsmTune({"robust", spec, "--threads", "2", "-o", two});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_EQ(ReadFile(one + "/summary.json"), ReadFile(two + "/summary.json"));
  const nlohmann::json summary = nlohmann::json::parse(ReadFile(one + "/summary.json"));
  ASSERT_EQ(summary["variants"].size(), 2u);
  EXPECT_EQ(summary["variants"][0]["label"], "spec / 1000 Hz, tsm");
  EXPECT_EQ(summary["variants"][1]["label"], "spec / 1000 Hz, mujoco");
  EXPECT_TRUE(Contains(r.out, "spec / 1000 Hz, mujoco"));
}

INSTANTIATE_TEST_SUITE_P(AnalyzeAndSimulate, UrdfSpec, ::testing::Values("analyze", "simulate"));

}  // namespace
}  // namespace tsm::cli_test
