// The URDFs people have, on both engines (tests/data/urdf/README.md): each
// file carries one feature; its lumped chain's M, C q̇, G equal the planar
// closed form (src/tsm/model/planar_2r.h) with the lumped parameters, or a
// chain built by hand and read by kdl_parser (an independent reader); MuJoCo's
// q̈ equals the own engine's; a closed loop settles alike on both. Random
// arms (tests/support/random_urdf.h) go through both engines and KDL's tree
// solver, which sees the side branches as the tree they are.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include "paper_example.h"
#include "support/expect_invalid.h"
#include "support/mujoco_difference.h"
#include "support/planar_urdf_loop.h"
#include "support/random_urdf.h"
#include "tsm/common/random.h"
#include "tsm/model/frictional_manipulator.h"
#include "tsm/model/planar_2r.h"
#include "tsm/sim/mujoco_engine.h"
#include "tsm/sim/simulator.h"
#include "tsm/sim/trajectory.h"

namespace tsm {
namespace {

using test::V2;

std::string Data(const std::string& file) { return "tests/data/urdf/" + file; }

std::unique_ptr<UrdfManipulator> Read(const std::string& file,
                                      UrdfOptions options = test::PlanarUrdfOptions()) {
  return UrdfManipulator::FromFile(Data(file), options);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Vec Uniform(Rng& rng, int n, double lo, double hi) {
  Vec v(n);
  for (int i = 0; i < n; ++i) v(i) = rng.Uniform(lo, hi);
  return v;
}

// max over 200 random states of the differences of M, C q̇ and G, relative
// to 1 + the reference's largest entry.
double LargestDynamicsDifference(const Manipulator& model, const Manipulator& reference) {
  Rng rng(25);
  double worst = 0.0;
  const int n = model.dof();
  auto rel = [](const auto& a, const auto& b) {
    return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
  };
  for (int k = 0; k < 200; ++k) {
    const Vec q = Uniform(rng, n, -3.0, 3.0), qdot = Uniform(rng, n, -2.0, 2.0);
    worst = std::max(worst, rel(model.M(q), reference.M(q)));
    worst = std::max(worst, rel(model.CoriolisTorque(q, qdot), reference.CoriolisTorque(q, qdot)));
    worst = std::max(worst, rel(model.G(q), reference.G(q)));
  }
  return worst;
}

using test::LargestMujocoDifference;  // 200 random states (tests/support/mujoco_difference.h)

// The planar loop of tests/support/planar_urdf_loop.h on `file`, sampled at
// 1 kHz, on both engines: settle times within two observation intervals and
// peak torques within 1 %.
void ExpectSameRunOnBothEngines(const std::string& file) {
  const test::PlanarUrdfLoop planar(Data(file));
  const SimulationOptions options = test::SampledOptions();
  const MetricThresholds bands = test::PlanarUrdfThresholds();
  const test::Outcome own = test::RunWithMetrics(planar.loop, options, bands);
  const test::Outcome mujoco = test::RunWithMetrics(planar.WithMujoco(1e-3), options, bands);
  ASSERT_TRUE(own.result.ok()) << own.result.message;
  ASSERT_TRUE(mujoco.result.ok()) << mujoco.result.message;
  const double interval = options.ObservationInterval();
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(file + ", joint " + std::to_string(i + 1));
    const JointMetrics &a = own.metrics[i], &b = mujoco.metrics[i];
    ASSERT_TRUE(a.settle_time_q && b.settle_time_q);
    EXPECT_LE(std::fabs(*a.settle_time_q - *b.settle_time_q), 2 * interval + 1e-12);
    EXPECT_NEAR(b.peak_torque, a.peak_torque, 0.01 * a.peak_torque);
  }
}

Planar2RParameters Planar() { return Planar2RParameters{}; }

// --------------------------------------------------------------- features

TEST(UrdfFeatures, MeshesAreNeverOpened) {
  const auto arm = Read("meshes.urdf");
  EXPECT_LT(LargestDynamicsDifference(*arm, Planar2R(Planar())), 1e-12);
  EXPECT_LT(LargestMujocoDifference(*arm), 1e-9);
  ExpectSameRunOnBothEngines("meshes.urdf");
}

TEST(UrdfFeatures, ARevoluteJointWithoutLimitIsUnlimited) {
  const auto arm = Read("no_limit.urdf");
  EXPECT_EQ(arm->urdf_chain().unlimited, std::vector<std::string>{"joint1"});
  EXPECT_EQ(arm->joints()[0].lower, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(arm->joints()[0].upper, std::numeric_limits<double>::infinity());
  EXPECT_EQ(arm->joints()[1].upper, 3.14159);  // the other keeps its limit
  EXPECT_LT(LargestDynamicsDifference(*arm, Planar2R(Planar())), 1e-12);
  ExpectSameRunOnBothEngines("no_limit.urdf");
}

// Lumped by the parallel-axis theorem (the file's comment): link 1 with the
// sensor 0.3 m along it, link 2 with the camera 0.9 m along it.
TEST(UrdfFeatures, FixedSideBranchesAndBodiesPastTheTipAreLumped) {
  const auto arm = Read("fixed_side_branch.urdf");
  EXPECT_EQ(arm->urdf_chain().bodies[0].lumped, std::vector<std::string>{"sensor"});
  EXPECT_EQ(arm->urdf_chain().bodies[1].lumped,
            (std::vector<std::string>{"tip", "flange", "camera"}));
  Planar2RParameters p = Planar();
  p.m1 = 12.0;
  p.lc1 = 5.6 / 12.0;
  p.I1 = 0.88 + 10.0 * std::pow(0.5 - p.lc1, 2) + 2.0 * std::pow(0.3 - p.lc1, 2);
  p.m2 = 6.5;
  p.lc2 = 2.85 / 6.5;
  p.I2 = 0.321 + 6.0 * std::pow(0.4 - p.lc2, 2) + 0.5 * std::pow(0.9 - p.lc2, 2);
  EXPECT_LT(LargestDynamicsDifference(*arm, Planar2R(p)), 1e-12);
  EXPECT_GT(LargestDynamicsDifference(*arm, Planar2R(Planar())), 0.05);  // not vacuous
  EXPECT_LT(LargestMujocoDifference(*arm), 1e-9);
  ExpectSameRunOnBothEngines("fixed_side_branch.urdf");
}

TEST(UrdfFeatures, ARevoluteSideJointIsLockedAndLumped) {
  UrdfOptions o = test::PlanarUrdfOptions();
  o.locked_positions["side_pan"] = M_PI / 2;
  const auto arm = Read("revolute_side_branch.urdf", o);
  ASSERT_EQ(arm->urdf_chain().locked.size(), 1u);
  EXPECT_EQ(arm->urdf_chain().locked[0].name, "side_pan");
  EXPECT_EQ(arm->urdf_chain().locked[0].body, "link1");
  // Against the chain lumped by hand, read by kdl_parser.
  const auto by_hand = Read("revolute_side_branch_lumped.urdf");
  EXPECT_LT(LargestDynamicsDifference(*arm, *by_hand), 1e-12);
  // The lock position matters: at the default 0 the side arm lies along link 1.
  const auto at_zero = Read("revolute_side_branch.urdf");
  EXPECT_EQ(at_zero->urdf_chain().locked[0].position, 0.0);
  EXPECT_GT(LargestDynamicsDifference(*at_zero, *by_hand), 1e-3);
  EXPECT_LT(LargestMujocoDifference(*arm), 1e-9);
  ExpectSameRunOnBothEngines("revolute_side_branch.urdf");
}

TEST(UrdfFeatures, ContinuousJointsHaveNoLimits) {
  const auto arm = Read("continuous.urdf");
  for (const JointInfo& j : arm->joints()) {
    EXPECT_EQ(j.lower, -std::numeric_limits<double>::infinity()) << j.name;
    EXPECT_EQ(j.upper, std::numeric_limits<double>::infinity()) << j.name;
  }
  EXPECT_LT(LargestDynamicsDifference(*arm, Planar2R(Planar())), 1e-12);
  ExpectSameRunOnBothEngines("continuous.urdf");
}

TEST(UrdfFeatures, AMimicJointOnTheChainIsRefusedByName) {
  test::ExpectInvalid([] { Read("mimic.urdf"); }, "file",
                      "joint 'joint2' on the chain mimics joint 'joint1'; mimic joints on the "
                      "chain are not supported",
                      test::Message::kContains);
}

TEST(UrdfFeatures, RotorInertiaFromTransmissionsAndDynamics) {
  UrdfOptions o = test::PlanarUrdfOptions();
  o.joint_inertia_from_file = true;
  const auto arm = Read("drake_transmissions.urdf", o);
  EXPECT_EQ(arm->joint_inertia(), V2(100.0 * 100.0 * 5e-5, 0.3));  // gear² · rotor, armature
  const UrdfChain& c = arm->urdf_chain();
  ASSERT_TRUE(c.rotor_inertia[0] && c.rotor_inertia[1]);
  EXPECT_NE(c.rotor_inertia[0]->where.find("<transmission name='joint1_tran'>"), std::string::npos);
  EXPECT_NE(c.rotor_inertia[1]->where.find("joint 'joint2' <dynamics armature>"),
            std::string::npos);
  Rng rng(3);
  const Planar2R planar(Planar());
  for (int k = 0; k < 20; ++k) {
    const Vec q = Uniform(rng, 2, -3.0, 3.0);
    Mat expected = planar.M(q);
    expected.diagonal() += arm->joint_inertia();
    EXPECT_LT((arm->M(q) - expected).cwiseAbs().maxCoeff(), 1e-12);
  }
  EXPECT_LT(LargestMujocoDifference(*arm), 1e-9);  // MuJoCo's armature
  // Without the option the file's values are not used.
  EXPECT_EQ(Read("drake_transmissions.urdf")->joint_inertia(), V2(0.0, 0.0));
  o.joint_inertia = V2(0.1, 0.1);  // both ways at once: refused
  test::ExpectInvalid([&] { Read("drake_transmissions.urdf", o); }, "joint_inertia",
                      "give values or take them from the file, not both", test::Message::kContains);
}

TEST(UrdfFeatures, OddNumbersAndHeadersAreRead) {
  const auto arm = Read("odd_numbers.urdf");
  EXPECT_LT(LargestDynamicsDifference(*arm, Planar2R(Planar())), 1e-12);
  EXPECT_LT(LargestMujocoDifference(*arm), 1e-9);
}

TEST(UrdfFeatures, ZeroMassWithInertiaIsTakenWithAWarning) {
  const auto arm = Read("zero_mass_inertia.urdf");
  ASSERT_EQ(arm->urdf_chain().warnings.size(), 1u);
  EXPECT_NE(arm->urdf_chain().warnings[0].find("link 'link2' <inertial> has mass 0 and a non-zero "
                                               "inertia"),
            std::string::npos);
  EXPECT_LT(LargestMujocoDifference(*arm), 1e-9);
}

TEST(UrdfFeatures, AXacroFileSaysToExpandIt) {
  test::ExpectInvalid([] { Read("arm.urdf.xacro"); }, "file",
                      "tests/data/urdf/arm.urdf.xacro: is a xacro file (macros, not a URDF): "
                      "expand it first",
                      test::Message::kContains);
  // xacro's output keeps the namespace declaration: that alone is no xacro file.
  std::string expanded = ReadText("robots/planar_2r.urdf");
  expanded.replace(expanded.find("<robot name=\"planar_2r\">"), 24,
                   "<robot name=\"planar_2r\" xmlns:xacro=\"http://ros.org/wiki/xacro\">");
  EXPECT_EQ(
      UrdfManipulator::FromString(expanded, "expanded.urdf", test::PlanarUrdfOptions())->dof(), 2);
  // Recognised by its content too, whatever the file is called.
  test::ExpectInvalid(
      [&] {
        UrdfManipulator::FromString(ReadText(Data("arm.urdf.xacro")), "arm.urdf",
                                    test::PlanarUrdfOptions());
      },
      "file", "arm.urdf: is a xacro file", test::Message::kContains);
}

TEST(UrdfFeatures, LockedPositionsNameJointsOffTheChain) {
  UrdfOptions o = test::PlanarUrdfOptions();
  o.locked_positions["joint1"] = 0.1;
  test::ExpectInvalid([&] { Read("revolute_side_branch.urdf", o); }, "locked_joints",
                      "joint 'joint1' is a joint of the chain, which is not locked",
                      test::Message::kContains);
  o.locked_positions = {{"head_pan", 0.1}};
  test::ExpectInvalid([&] { Read("revolute_side_branch.urdf", o); }, "locked_joints",
                      "joint 'head_pan' is not in robot 'planar_2r'", test::Message::kContains);
}

// Joint friction of the plant on both engines: the own RK4 through the
// model's forward dynamics, MuJoCo as a stage force at every RK4 stage.
TEST(UrdfFeatures, PlantFrictionIsTheSameOnBothEngines) {
  const test::PlanarUrdfLoop planar;
  ClosedLoop own = planar.loop;
  own.plant = std::make_shared<const FrictionalManipulator>(
      planar.plant, Friction{V2(2.0, 1.0), V2(5.0, 3.0), V2(0.5, -0.5), V2(0.05, 0.05)});
  ClosedLoop mujoco = own;
  mujoco.engine = std::make_shared<MujocoEngine>(*planar.plant);
  ClosedLoop frictionless = mujoco;
  frictionless.plant = planar.plant;
  auto run = [](const ClosedLoop& loop) {
    TrajectoryRecorder rec;
    SimulationOptions o = test::SampledOptions();
    o.horizon = 0.5;
    EXPECT_TRUE(Simulate(loop, o, {&rec}).ok());
    return rec.records();
  };
  const std::vector<StepRecord> a = run(own), b = run(mujoco), c = run(frictionless);
  ASSERT_EQ(a.size(), b.size());
  double same = 0.0, without = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    same = std::max(same, (a[k].q - b[k].q).cwiseAbs().maxCoeff());
    without = std::max(without, (a[k].q - c[k].q).cwiseAbs().maxCoeff());
  }
  std::printf("friction: own vs MuJoCo %.3g rad, vs MuJoCo without it %.3g rad\n", same, without);
  EXPECT_LT(same, 1e-9);
  EXPECT_GT(without, 1e-4);  // the friction matters
}

// ------------------------------------------------------------ vendor files

// robots/vendor/SOURCE.md: Drake's Panda with its hand.
TEST(VendorUrdf, DrakesPandaWithItsHand) {
  UrdfOptions o;
  o.base_link = "panda_link0";
  o.tip_link = "panda_hand";
  o.joint_inertia_from_file = true;
  const auto arm = UrdfManipulator::FromFile("robots/vendor/panda_arm_hand.urdf", o);
  ASSERT_EQ(arm->dof(), 7);
  // The reflected inertias of the FR3 that the repository's Franka README
  // tabulates, read as gear_ratio² · rotor_inertia.
  const double fr3[7] = {0.605721456, 0.605721456, 0.462474144, 0.462474144,
                         0.205544064, 0.205544064, 0.205544064};
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(arm->joint_inertia()(i), fr3[i], 1e-15) << i;
  const UrdfChain& c = arm->urdf_chain();
  EXPECT_EQ(c.bodies[6].lumped,
            (std::vector<std::string>{"panda_link8", "panda_hand", "panda_leftfinger",
                                      "panda_rightfinger"}));
  ASSERT_EQ(c.locked.size(), 2u);  // the prismatic fingers, past the tip
  EXPECT_EQ(c.locked[0].name, "panda_finger_joint1");
  EXPECT_TRUE(c.unlimited.empty());
  EXPECT_LT(LargestMujocoDifference(*arm), 1e-9);
}

// Kinova's Jaco 2 (7 DOF): continuous joints, three revolute fingers past the
// tip, a base link with mass.
TEST(VendorUrdf, DrakesJacoWithItsFingers) {
  UrdfOptions o;
  o.base_link = "base";
  o.tip_link = "j2s7s300_end_effector";
  o.locked_positions = {{"j2s7s300_joint_finger_1", 0.5}};
  const auto arm = UrdfManipulator::FromFile("robots/vendor/j2s7s300.urdf", o);
  ASSERT_EQ(arm->dof(), 7);
  for (int i : {0, 2, 4, 6}) {
    EXPECT_EQ(arm->joints()[static_cast<size_t>(i)].upper, std::numeric_limits<double>::infinity());
  }
  EXPECT_TRUE(std::isfinite(arm->joints()[1].upper));  // joint 2 is revolute with limits
  const UrdfChain& c = arm->urdf_chain();
  ASSERT_EQ(c.locked.size(), 3u);
  EXPECT_EQ(c.locked[0].position, 0.5);
  EXPECT_EQ(c.base_links, std::vector<std::string>{"j2s7s300_link_base"});
  EXPECT_LT(LargestMujocoDifference(*arm), 1e-9);
}

// ------------------------------------------------------------ random arms

// Inverse dynamics of the whole tree by KDL's tree solver (kdl_parser's
// reading of the unlumped URDF), side joints at their locked positions and
// at rest: the chain joints' torques.
Vec TreeInverseDynamics(const KDL::Tree& tree, const UrdfManipulator& model,
                        const std::map<std::string, double>& locked, const Vec& q, const Vec& qdot,
                        const Vec& qddot) {
  const unsigned nj = tree.getNrOfJoints();
  KDL::JntArray tq(nj), tqd(nj), tqdd(nj), torques(nj);
  std::map<std::string, unsigned> index;
  for (const auto& [name, element] : tree.getSegments()) {
    const KDL::Joint& j = GetTreeElementSegment(element).getJoint();
    if (j.getType() != KDL::Joint::Fixed) index[j.getName()] = GetTreeElementQNr(element);
  }
  for (const auto& [name, position] : locked) tq(index.at(name)) = position;
  const std::vector<JointInfo> joints = model.joints();
  for (int i = 0; i < model.dof(); ++i) {
    const unsigned k = index.at(joints[static_cast<size_t>(i)].name);
    tq(k) = q(i);
    tqd(k) = qdot(i);
    tqdd(k) = qddot(i);
  }
  const Vec& g = model.gravity();
  KDL::TreeIdSolver_RNE solver(tree, KDL::Vector(g(0), g(1), g(2)));
  EXPECT_GE(solver.CartToJnt(tq, tqd, tqdd, KDL::WrenchMap(), torques), 0);
  Vec tau(model.dof());
  for (int i = 0; i < model.dof(); ++i) tau(i) = torques(index.at(joints[i].name));
  return tau;
}

TEST(UrdfFeatures, RandomArmsAgreeWithKdlsTreeSolverAndMujoco) {
  Rng rng(2025);
  int branches = 0;
  for (int arm = 0; arm < 10; ++arm) {
    const test::RandomUrdf r = test::MakeRandomUrdf(rng, 3 + arm % 5);
    UrdfOptions o;
    o.base_link = "base";
    o.tip_link = "tip";
    for (const std::string& j : r.side_joints) o.locked_positions[j] = rng.Uniform(-2.0, 2.0);
    branches += static_cast<int>(r.side_joints.size());
    const auto model = UrdfManipulator::FromString(r.xml, "random arm " + std::to_string(arm), o);
    ASSERT_EQ(model->dof(), r.dof);
    KDL::Tree tree;
    ASSERT_TRUE(kdl_parser::treeFromString(r.xml, tree));
    double worst = 0.0;
    for (int k = 0; k < 100; ++k) {
      const Vec q = Uniform(rng, r.dof, -3.0, 3.0), qdot = Uniform(rng, r.dof, -2.0, 2.0);
      const Vec qddot = Uniform(rng, r.dof, -5.0, 5.0);
      const Vec expected = TreeInverseDynamics(tree, *model, o.locked_positions, q, qdot, qddot);
      const Vec got = model->InverseDynamics(q, qdot, qddot);
      worst = std::max(
          worst, (got - expected).cwiseAbs().maxCoeff() / (1.0 + expected.cwiseAbs().maxCoeff()));
    }
    std::printf("random arm %d (%d joints, %zu locked side joints): tree solver %.3g, MuJoCo", arm,
                r.dof, r.side_joints.size(), worst);
    EXPECT_LT(worst, 1e-12) << r.xml;
    const double mujoco = LargestMujocoDifference(*model);
    std::printf(" %.3g\n", mujoco);
    EXPECT_LT(mujoco, 1e-9) << r.xml;
  }
  EXPECT_GT(branches, 2);  // the generator did make moving side branches
}

}  // namespace
}  // namespace tsm
