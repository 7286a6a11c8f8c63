// robots/puma560.urdf and robots/panda.urdf against the values their sources
// publish (docs/robots.md §1.8 and §2.8, "Reference values"). Every
// reference number below names the publication or test it was read in.
//
// Sign of G: the project's G(q) is the term of M q̈ + C q̇ + G = τ, the joint
// torque that holds the arm still against gravity (= InverseDynamics(q, 0, 0)).
// The Robotics Toolboxes' gravload is the same holding torque (rne at zero
// velocity and acceleration), so the published values are compared unchanged.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <memory>
#include <sstream>
#include <string>

#include "tsm/model/urdf_manipulator.h"

namespace tsm {
namespace {

const char* kPumaUrdf = "robots/puma560.urdf";
const char* kPandaUrdf = "robots/panda.urdf";

// A value printed to 4 decimals is within half a unit of the 4th decimal of the
// exact one (the 1e-12 absorbs the binary representation of the decimals).
constexpr double kFourDecimals = 5e-5 + 1e-12;

Vec MakeVec(std::initializer_list<double> values) {
  Vec v(static_cast<int>(values.size()));
  int i = 0;
  for (double x : values) v(i++) = x;
  return v;
}

std::unique_ptr<UrdfManipulator> Load(const char* path, const std::string& base,
                                      const std::string& tip) {
  // Both sources use g = 9.81 m/s² along −z of the base (RTB-M, RTB-P).
  return UrdfManipulator::FromFile(path, UrdfOptions{base, tip, MakeVec({0.0, 0.0, -9.81})});
}

// Forward kinematics of the model's own KDL chain up to segment `segments`
// (one per moving joint; −1: the whole chain and on to the tip link).
KDL::Frame Fk(const UrdfManipulator& model, const Vec& q, int segments = -1) {
  KDL::ChainFkSolverPos_recursive fk(model.chain());
  KDL::JntArray jq(static_cast<unsigned>(q.size()));
  for (int i = 0; i < q.size(); ++i) jq(i) = q(i);
  KDL::Frame f;
  EXPECT_GE(fk.JntToCart(jq, f, segments), 0);
  if (segments >= 0) return f;
  const UrdfChain& chain = model.urdf_chain();
  KDL::Frame tip;
  for (int i = 0; i < 3; ++i) {
    tip.p(i) = chain.tip_translation(i);
    for (int j = 0; j < 3; ++j) tip.M(i, j) = chain.tip_rotation(i, j);
  }
  return f * tip;
}

double MaxDiff(const Vec& a, const Vec& b) { return (a - b).cwiseAbs().maxCoeff(); }

double MaxDiff(const KDL::Vector& p, double x, double y, double z) {
  return std::max({std::fabs(p.x() - x), std::fabs(p.y() - y), std::fabs(p.z() - z)});
}

// Row-major 3×3 reference against a KDL rotation.
double MaxDiff(const KDL::Rotation& r, std::initializer_list<double> rows) {
  double worst = 0.0;
  int k = 0;
  for (double x : rows) {
    worst = std::max(worst, std::fabs(r(k / 3, k % 3) - x));
    ++k;
  }
  return worst;
}

double MinEigenvalue(const Mat& m) {
  return Eigen::SelfAdjointEigenSolver<Mat>(m).eigenvalues().minCoeff();
}

// ---------------------------------------------------------------- PUMA 560

// The nominal pose qn of RTB-P tests/test_DHRobot.py.
Vec PumaQn() { return MakeVec({0.0, M_PI / 4, M_PI, 0.0, M_PI / 4, 0.0}); }
// The first pose of RTB-M unit_test/SerialLinkTest.m (gravload_test, inertia_test).
Vec PumaSerialLinkPose1() { return MakeVec({0.0, M_PI / 4, -M_PI, 1.0, M_PI / 4, 0.0}); }

// G²·Jm per joint (RTB-M mdl_puma560.m / RTB-P Puma560.py: Jm [kg·m²] and
// gear ratio G), formed from G and Jm themselves: the 4-decimal values
// printed alongside are rounded.
Vec PumaReflectedRotorInertia() {
  const Vec gear = MakeVec({-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686});
  const Vec jm = MakeVec({200e-6, 200e-6, 200e-6, 33e-6, 33e-6, 33e-6});
  return gear.cwiseProduct(gear).cwiseProduct(jm);
}

class PumaTest : public ::testing::Test {
 protected:
  void SetUp() override { puma_ = Load(kPumaUrdf, "base_link", "tool"); }
  std::unique_ptr<UrdfManipulator> puma_;
};

TEST_F(PumaTest, ChainHasSixJoints) {
  EXPECT_EQ(puma_->dof(), 6);
  EXPECT_EQ(puma_->chain().getNrOfSegments(), 6u);  // link1..link6, the fixed tool folded in
  EXPECT_EQ(puma_->urdf_chain().bodies[5].lumped, std::vector<std::string>{"tool"});
  // The toolbox's link 1 (m = 0, Izz = 0.35 kg·m²) and link 3 (principal
  // inertias failing A + B >= C) are taken as given, with a warning each.
  ASSERT_EQ(puma_->urdf_chain().warnings.size(), 2u);
  EXPECT_NE(puma_->urdf_chain().warnings[0].find("link 'link1' <inertial> has mass 0"),
            std::string::npos);
  EXPECT_NE(puma_->urdf_chain().warnings[1].find("link 'link3' <inertial>"), std::string::npos);
}

TEST_F(PumaTest, ForwardKinematicsAtZeroIsTheToolboxPose) {
  // RTB-M README.md: fkine(qz) with d1 = 0 is R = I, p = (0.4521, −0.15, 0.4318).
  // The exact y is −d3 = −0.15005 (d3 = 150.05 mm since 1995), 5e-5 from the
  // printed −0.15, so this one entry has a 1e-4 tolerance.
  const KDL::Frame f = Fk(*puma_, Vec::Zero(6));
  EXPECT_LT(MaxDiff(f.p, 0.4521, -0.15, 0.4318), 1e-4);
  EXPECT_NEAR(f.p.y(), -0.15005, 1e-12);  // −d3, RTB-M mdl_puma560.m
  EXPECT_LT(MaxDiff(f.M, {1, 0, 0, 0, 1, 0, 0, 0, 1}), 1e-12);
}

TEST_F(PumaTest, GravityLoadAtTheNominalPose) {
  // RTB-P tests/test_DHRobot.py, test_gravload (and test_rne):
  // gravload(qn) = [0, 31.6399, 6.0351, 0, 0.0283, 0] N·m.
  const Vec g = puma_->G(PumaQn());
  EXPECT_LT(MaxDiff(g, MakeVec({0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0})), kFourDecimals)
      << g.transpose();
  // The holding torque: the inverse dynamics at rest.
  EXPECT_LT(MaxDiff(g, puma_->InverseDynamics(PumaQn(), Vec::Zero(6), Vec::Zero(6))), 1e-12);
}

TEST_F(PumaTest, GravityLoadAtTheSerialLinkTestPoses) {
  // RTB-M unit_test/SerialLinkTest.m, gravload_test.
  const Vec g1 = puma_->G(PumaSerialLinkPose1());
  EXPECT_LT(MaxDiff(g1, MakeVec({0.0, 31.6334, 6.0286, -0.0119, 0.0218, 0.0})), kFourDecimals)
      << g1.transpose();
  const Vec g2 = puma_->G(MakeVec({0.0, M_PI / 2, -M_PI, 1.0, M_PI / 2, 0.0}));
  EXPECT_LT(MaxDiff(g2, MakeVec({0.0, 7.7198, 8.7439, -0.0238, 0.0, 0.0})), kFourDecimals)
      << g2.transpose();
}

TEST_F(PumaTest, InertiaAtTheNominalPoseIsTheToolboxMatrixWithoutRotors) {
  // RTB-P tests/test_DHRobot.py, test_inertia: M(qn) including G²·Jm on the
  // diagonal (RTB adds the rotor inertia there only), printed to 4 decimals.
  Mat published(6, 6);
  published << 3.6594, -0.4044, 0.1006, -0.0025, 0.0000, -0.0000,  //
      -0.4044, 4.4137, 0.3509, 0.0000, 0.0024, 0.0000,             //
      0.1006, 0.3509, 0.9378, 0.0000, 0.0015, 0.0000,              //
      -0.0025, 0.0000, 0.0000, 0.1925, 0.0000, 0.0000,             //
      0.0000, 0.0024, 0.0015, 0.0000, 0.1713, 0.0000,              //
      -0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.1941;
  Mat rigid = published;
  rigid.diagonal() -= PumaReflectedRotorInertia();
  const Mat m = puma_->M(PumaQn());
  EXPECT_LT((m - rigid).cwiseAbs().maxCoeff(), kFourDecimals) << m;
}

TEST_F(PumaTest, InertiaAtTheSerialLinkTestPose) {
  // RTB-M unit_test/SerialLinkTest.m, inertia_test (includes G²·Jm):
  // diagonal (3.6591, 4.4128, 0.9377, 0.1925, 0.1713, 0.1941), M12 = −0.4042,
  // M13 = 0.1013, M23 = 0.3504.
  const Mat m = puma_->M(PumaSerialLinkPose1());
  const Vec diagonal = MakeVec({3.6591, 4.4128, 0.9377, 0.1925, 0.1713, 0.1941});
  EXPECT_LT(MaxDiff(m.diagonal(), diagonal - PumaReflectedRotorInertia()), kFourDecimals) << m;
  EXPECT_NEAR(m(0, 1), -0.4042, kFourDecimals);
  EXPECT_NEAR(m(0, 2), 0.1013, kFourDecimals);
  EXPECT_NEAR(m(1, 2), 0.3504, kFourDecimals);
}

TEST_F(PumaTest, InertiaIsPositiveDefiniteAtTheReferencePoses) {
  // Link 1 alone is only positive semidefinite (mass 0, one inertia entry),
  // but joint 1 still carries 0.35 kg·m² and every joint moves some inertia.
  for (const Vec& q : {Vec(Vec::Zero(6)), PumaQn(), PumaSerialLinkPose1()}) {
    const Mat m = puma_->M(q);
    EXPECT_EQ(m, m.transpose());
    EXPECT_GT(MinEigenvalue(m), 0.0) << q.transpose();
  }
}

// ------------------------------------------------------------------ Panda

// q = (1, 2, …, 7) rad of RTB-P tests/test_DHRobot.py (test_fkine_all,
// test_fkine_panda).
Vec PandaQ17() { return MakeVec({1, 2, 3, 4, 5, 6, 7}); }
// The FCI example robot state (frankaemika/docs getting_started.rst).
Vec PandaFciExampleQ() {
  return MakeVec({0.0167305, -0.762614, -0.0207622, -2.34352, -0.0305686, 1.53975, 0.753872});
}

// robots/panda.urdf with the hand link's <inertial> removed: the bare arm.
std::string PandaWithoutHand() {
  std::ifstream in(kPandaUrdf);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::size_t hand = xml.find("<link name=\"panda_hand\">");
  const std::size_t end = xml.find("</link>", hand);
  EXPECT_NE(hand, std::string::npos);
  xml.replace(hand, end + 7 - hand, "<link name=\"panda_hand\"/>");
  return xml;
}

class PandaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    arm_ = Load(kPandaUrdf, "panda_link0", "panda_link8");
    with_hand_ = Load(kPandaUrdf, "panda_link0", "panda_hand");
    without_hand_ = UrdfManipulator::FromString(
        PandaWithoutHand(), "panda without the hand",
        UrdfOptions{"panda_link0", "panda_link8", MakeVec({0.0, 0.0, -9.81})});
  }
  std::unique_ptr<UrdfManipulator> arm_;           ///< to the flange (the hand lumped in)
  std::unique_ptr<UrdfManipulator> with_hand_;     ///< to the hand's EE frame
  std::unique_ptr<UrdfManipulator> without_hand_;  ///< to the flange, no hand
};

TEST_F(PandaTest, ChainsHaveSevenJoints) {
  for (const UrdfManipulator* m : {arm_.get(), with_hand_.get()}) {
    EXPECT_EQ(m->dof(), 7);
    EXPECT_EQ(m->chain().getNrOfSegments(), 7u);  // link1..link7
    // The flange and the hand, rigidly on link 7, on the path or past the tip.
    EXPECT_EQ(m->urdf_chain().bodies[6].lumped,
              (std::vector<std::string>{"panda_link8", "panda_hand"}));
  }
}

TEST_F(PandaTest, FlangePoseAtQ1To7) {
  // RTB-P tests/test_DHRobot.py, test_fkine_all, last frame (the flange).
  const KDL::Frame f = Fk(*arm_, PandaQ17());
  EXPECT_LT(MaxDiff(f.M, {-0.5236, 0.6902, 0.4994,  //
                          0.8287, 0.5487, 0.1106,   //
                          -0.1977, 0.4718, -0.8593}),
            kFourDecimals);
  EXPECT_LT(MaxDiff(f.p, 0.08575, 0.3132, 0.5321), kFourDecimals);
}

TEST_F(PandaTest, FrameOriginsAtQ1To7) {
  // RTB-P tests/test_DHRobot.py, test_fkine_all: origins of modified-DH
  // frames 3, 4, 5 (= the tips of KDL segments panda_link3..5).
  EXPECT_LT(MaxDiff(Fk(*arm_, PandaQ17(), 3).p, 0.1552, 0.2418, 0.2015), kFourDecimals);
  EXPECT_LT(MaxDiff(Fk(*arm_, PandaQ17(), 4).p, 0.1638, 0.2767, 0.2758), kFourDecimals);
  EXPECT_LT(MaxDiff(Fk(*arm_, PandaQ17(), 5).p, 0.107, 0.2781, 0.6644), kFourDecimals);
}

TEST_F(PandaTest, ToolboxToolPoseAtQ1To7) {
  // RTB-P tests/test_DHRobot.py, test_fkine_panda: flange · Tz(0.103) · Rz(−π/4)
  // (RTB's tool, 0.103 rather than the FCI's 0.1034).
  const KDL::Frame f = Fk(*arm_, PandaQ17()) *
                       KDL::Frame(KDL::Rotation::RotZ(-M_PI / 4), KDL::Vector(0.0, 0.0, 0.103));
  EXPECT_LT(MaxDiff(f.M, {-0.8583, 0.1178, 0.4994,  //
                          0.1980, 0.9739, 0.1106,   //
                          -0.4734, 0.1938, -0.8593}),
            kFourDecimals);
  EXPECT_LT(MaxDiff(f.p, 0.1372, 0.3246, 0.4436), kFourDecimals);
}

TEST_F(PandaTest, HandFrameIsTheFciEndEffectorPose) {
  // FCI getting_started.rst, example robot state: O_T_EE at its q, with
  // F_T_EE = Tz(0.1034) Rz(−π/4) (the panda_hand joint). O_T_EE is printed to
  // 6 significant digits, but so is q: its rounding (up to 5e-6 rad on q4 and
  // q6, 1.1e-5 rad summed over the joints) moves each rotation entry, and the
  // position (lever ≤ 1 m), by at most that sum. Hence 1.5e-5.
  const KDL::Frame f = Fk(*with_hand_, PandaFciExampleQ());
  // The printed columns of O_T_EE's rotation, written here as rows of R.
  EXPECT_LT(MaxDiff(f.M, {0.998578, 0.0335224, -0.04122,    //
                          0.0328747, -0.999317, -0.016294,  //
                          -0.0417381, 0.0149157, -0.999017}),
            1.5e-5);
  EXPECT_LT(MaxDiff(f.p, 0.305468, -0.00814133, 0.483198), 1.5e-5);
}

TEST_F(PandaTest, GravityWithTheHandIsNearTheFciMeasuredTorques) {
  // FCI getting_started.rst, example robot state: τ_J measured at almost zero
  // velocity with the Franka Hand mounted. A measurement (friction, sensor
  // offsets, model error), so a loose tolerance: 1 N·m. The GAZ19 model plus
  // the hand is within 0.53 N·m (joint 2; joint 3 0.37, the others < 0.08).
  const Vec tau_j =
      MakeVec({-0.00359774, -5.08582, 0.105732, 21.8135, 0.63253, 2.18121, -0.0481953});
  const Vec g = with_hand_->G(PandaFciExampleQ());
  EXPECT_LT(MaxDiff(g, tau_j), 1.0) << g.transpose();
  // The hand hangs past the flange: lumped in, whichever link ends the chain.
  EXPECT_EQ(arm_->G(PandaFciExampleQ()), g);
  // Not vacuous: without the 0.73 kg hand, joint 4 is 3.2 N·m off.
  EXPECT_GT(MaxDiff(without_hand_->G(PandaFciExampleQ()), tau_j), 3.0);
}

TEST_F(PandaTest, ParsedInertialsReproduceGaz19Combinations) {
  // GAZ19 Supplementary Table III, π(p̂) column, from the parsed chain
  // (KDL keeps each link's inertia about its frame origin, i.e. J_i).
  const KDL::Chain& chain = without_hand_->chain();
  auto mass = [&](int link) { return chain.getSegment(link - 1).getInertia().getMass(); };
  auto com = [&](int link) { return chain.getSegment(link - 1).getInertia().getCOG(); };
  auto j = [&](int link) { return chain.getSegment(link - 1).getInertia().getRotationalInertia(); };
  // 0.0825 (m4 + m5 + m6 + m7) + c3x m3 = 0.6842 kg·m.
  EXPECT_NEAR(0.0825 * (mass(4) + mass(5) + mass(6) + mass(7)) + com(3).x() * mass(3), 0.6842,
              kFourDecimals);
  // 0.384 (m5 + m6 + m7) + c4y m4 + c5z m5 = 1.7207 kg·m.
  EXPECT_NEAR(0.384 * (mass(5) + mass(6) + mass(7)) + com(4).y() * mass(4) + com(5).z() * mass(5),
              1.7207, kFourDecimals);
  // J7zz = 0.0049 and J7xx − J7yy = 0.0024 kg·m² (data is row-major 3×3).
  EXPECT_NEAR(j(7).data[8], 0.0049, kFourDecimals);
  EXPECT_NEAR(j(7).data[0] - j(7).data[4], 0.0024, kFourDecimals);
}

TEST_F(PandaTest, InertiaIsPositiveDefiniteAtTheReferencePoses) {
  for (const Vec& q : {Vec(Vec::Zero(7)), PandaQ17(), PandaFciExampleQ()}) {
    for (const UrdfManipulator* model : {arm_.get(), with_hand_.get()}) {
      const Mat m = model->M(q);
      EXPECT_EQ(m, m.transpose());
      EXPECT_GT(MinEigenvalue(m), 0.0) << q.transpose();
    }
  }
}

TEST_F(PandaTest, HandIsTheFciConfiguredLoad) {
  // FCI getting_started.rst, example robot state: F_T_EE = Tz(0.1034) Rz(−π/4),
  // m_ee = 0.73 kg, F_x_Cee = (−0.01, 0, 0.03) m in the flange frame, I_ee =
  // diag(0.001, 0.0025, 0.0017) kg·m² about the COM. The URDF states the load
  // in the EE frame; lumped into link 7 and turned into the flange frame
  // (Tz(0.107) from link 7, same axes) it must be these.
  const Eigen::Matrix3d rotation = with_hand_->urdf_chain().tip_rotation;
  const Eigen::Vector3d translation = with_hand_->urdf_chain().tip_translation;
  EXPECT_LT((translation - Eigen::Vector3d(0.0, 0.0, 0.107 + 0.1034)).cwiseAbs().maxCoeff(), 1e-15);
  const double c = std::sqrt(0.5);
  Eigen::Matrix3d rz;
  rz << c, c, 0, -c, c, 0, 0, 0, 1;
  EXPECT_LT((rotation - rz).cwiseAbs().maxCoeff(), 1e-15);
  // The hand = link 7 with it − link 7 without it (mass, first moment and
  // inertia about link 7's origin are additive).
  const UrdfBody& both = with_hand_->urdf_chain().bodies[6];
  const UrdfBody& link7 = without_hand_->urdf_chain().bodies[6];
  auto about_origin = [](const UrdfBody& b) {
    return Eigen::Matrix3d(b.inertia + b.mass * (b.com.squaredNorm() * Eigen::Matrix3d::Identity() -
                                                 b.com * b.com.transpose()));
  };
  const double m = both.mass - link7.mass;
  const Eigen::Vector3d com_in_7 = (both.mass * both.com - link7.mass * link7.com) / m;
  const Eigen::Vector3d com = com_in_7 - Eigen::Vector3d(0.0, 0.0, 0.107);  // flange frame
  const Eigen::Matrix3d about_com =
      about_origin(both) - about_origin(link7) -
      m * (com_in_7.squaredNorm() * Eigen::Matrix3d::Identity() - com_in_7 * com_in_7.transpose());
  EXPECT_NEAR(m, 0.73, 1e-14);
  EXPECT_LT((com - Eigen::Vector3d(-0.01, 0.0, 0.03)).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((about_com - Eigen::Vector3d(0.001, 0.0025, 0.0017).asDiagonal().toDenseMatrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-13);
}

}  // namespace
}  // namespace tsm
