// Tests for URDF arms (tsm/model/urdf_manipulator.h): robots/planar_2r.urdf
// is the planar_2r model with its default parameters, so orocos-kdl's M(q),
// C(q, q̇) q̇ and G(q) must equal the closed forms of tsm/model/planar_2r.h
// (Spong, Hutchinson & Vidyasagar §7.4) to rounding, at random states.
#include "tsm/model/urdf_manipulator.h"

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/expect_invalid.h"
#include "support/planar_urdf_options.h"
#include "support/test_vectors.h"
#include "tsm/common/random.h"
#include "tsm/model/planar_2r.h"

namespace tsm {
namespace {

const char* kPlanarUrdf = "robots/planar_2r.urdf";

UrdfOptions PlanarOptions() { return test::PlanarUrdfOptions(); }

// max |a − b| / (1 + max |b|)
double RelativeError(const Mat& a, const Mat& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

class PlanarUrdfTest : public ::testing::Test {
 protected:
  void SetUp() override { urdf_ = UrdfManipulator::FromFile(kPlanarUrdf, PlanarOptions()); }
  Vec Random(double lo, double hi) {
    return test::Vec2(rng_.Uniform(lo, hi), rng_.Uniform(lo, hi));
  }

  std::unique_ptr<UrdfManipulator> urdf_;
  const Planar2R closed_{Planar2RParameters{}};
  Rng rng_{560};
};

TEST_F(PlanarUrdfTest, ChainHasTwoJoints) {
  EXPECT_EQ(urdf_->dof(), 2);
  EXPECT_EQ(urdf_->name(), "urdf");
}

TEST_F(PlanarUrdfTest, DynamicsEqualTheClosedFormsAtRandomStates) {
  const std::unique_ptr<ManipulatorData> data = urdf_->CreateData();
  for (int k = 0; k < 1000; ++k) {
    const Vec q = Random(-M_PI, M_PI), qdot = Random(-3.0, 3.0);
    ASSERT_LT(RelativeError(urdf_->M(q, *data), closed_.M(q)), 1e-12) << q.transpose();
    ASSERT_LT(RelativeError(urdf_->CoriolisTorque(q, qdot, *data), closed_.CoriolisTorque(q, qdot)),
              1e-12)
        << q.transpose() << " / " << qdot.transpose();
    ASSERT_LT(RelativeError(urdf_->G(q, *data), closed_.G(q)), 1e-12) << q.transpose();
    ASSERT_LT(std::abs(*urdf_->PotentialEnergy(q) - *closed_.PotentialEnergy(q)), 1e-10);
  }
}

TEST_F(PlanarUrdfTest, NewtonEulerIsMQddotPlusCoriolisPlusGravity) {
  for (int k = 0; k < 200; ++k) {
    const Vec q = Random(-M_PI, M_PI), qdot = Random(-3.0, 3.0), qddot = Random(-20.0, 20.0);
    const Vec expected = closed_.M(q) * qddot + closed_.CoriolisTorque(q, qdot) + closed_.G(q);
    EXPECT_LT(RelativeError(urdf_->InverseDynamics(q, qdot, qddot), expected), 1e-12);
  }
}

TEST_F(PlanarUrdfTest, ScaledLinksEqualTheClosedFormsScaled) {
  const Vec factors = test::Vec2(2.0, 0.5);
  const std::unique_ptr<Manipulator> scaled = urdf_->WithScaledLinks(factors);
  const std::unique_ptr<Manipulator> expected = closed_.WithScaledLinks(factors);
  for (int k = 0; k < 100; ++k) {
    const Vec q = Random(-M_PI, M_PI), qdot = Random(-3.0, 3.0);
    EXPECT_LT(RelativeError(scaled->M(q), expected->M(q)), 1e-12);
    EXPECT_LT(RelativeError(scaled->CoriolisTorque(q, qdot), expected->CoriolisTorque(q, qdot)),
              1e-12);
    EXPECT_LT(RelativeError(scaled->G(q), expected->G(q)), 1e-12);
  }
  test::ExpectInvalid([&] { urdf_->WithScaledLinks(test::Vec2(1.0, 0.0)); }, "factors[1]", "0",
                      test::Message::kContains);
}

// The planar URDF's text with `from` replaced by `to` (one bad element).
std::string EditedPlanar(const std::string& from, const std::string& to) {
  std::ifstream in(kPlanarUrdf);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const size_t at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? xml : xml.replace(at, from.size(), to);
}

void ExpectBadUrdf(const std::string& xml, const std::string& field, const std::string& what,
                   UrdfOptions options = PlanarOptions()) {
  test::ExpectInvalid([&] { UrdfManipulator::FromString(xml, "edited.urdf", options); }, field,
                      "edited.urdf: " + what, test::Message::kContains);
}

TEST(UrdfManipulatorTest, MissingOrMalformedFileNamesTheFile) {
  test::ExpectInvalid([] { UrdfManipulator::FromFile("robots/none.urdf", PlanarOptions()); },
                      "file", "cannot open robots/none.urdf", test::Message::kContains);
  ExpectBadUrdf("<robot", "file", "not a valid URDF");
  ExpectBadUrdf("<robot name=\"r\"/>", "file", "not a valid URDF");
  // urdfdom's own reason is quoted: here, a joint whose child link does not exist.
  ExpectBadUrdf(EditedPlanar("<child link=\"link2\"/>", "<child link=\"link9\"/>"), "file",
                "not a valid URDF (");
}

TEST(UrdfManipulatorTest, LinkNotInTheFileNamesTheLink) {
  UrdfOptions wrong_tip = PlanarOptions();
  wrong_tip.tip_link = "hand";
  test::ExpectInvalid([&] { UrdfManipulator::FromFile(kPlanarUrdf, wrong_tip); }, "tip_link",
                      "robots/planar_2r.urdf: no link named 'hand' in robot 'planar_2r'",
                      test::Message::kContains);
  UrdfOptions wrong_base = PlanarOptions();
  wrong_base.base_link = "world";
  test::ExpectInvalid([&] { UrdfManipulator::FromFile(kPlanarUrdf, wrong_base); }, "base_link",
                      "no link named 'world'", test::Message::kContains);
  UrdfOptions reversed = PlanarOptions();
  reversed.base_link = "link2";
  reversed.tip_link = "link1";
  test::ExpectInvalid([&] { UrdfManipulator::FromFile(kPlanarUrdf, reversed); }, "base_link",
                      "link 'link2' is not on the path from the root to link 'link1'",
                      test::Message::kContains);
}

TEST(UrdfManipulatorTest, UnsupportedJointTypesAreNamed) {
  ExpectBadUrdf(
      EditedPlanar("name=\"joint2\" type=\"revolute\"", "name=\"joint2\" type=\"prismatic\""),
      "file",
      "joint 'joint2' on the chain is prismatic; only revolute, continuous and fixed joints "
      "are supported on the chain");
  ExpectBadUrdf(
      EditedPlanar("name=\"joint1\" type=\"revolute\"", "name=\"joint1\" type=\"floating\""),
      "file", "joint 'joint1' on the chain is floating");
}

TEST(UrdfManipulatorTest, AChainOfFixedJointsOnlyIsRefused) {
  UrdfOptions tool_only = PlanarOptions();
  tool_only.base_link = "link2";
  test::ExpectInvalid([&] { UrdfManipulator::FromFile(kPlanarUrdf, tool_only); }, "tip_link",
                      "the chain from link 'link2' to link 'tip' has 0 moving joints; 1 to 7 are "
                      "supported",
                      test::Message::kContains);
}

TEST(UrdfManipulatorTest, NegativeMassOrIndefiniteInertiaNamesTheLink) {
  ExpectBadUrdf(EditedPlanar("<mass value=\"6.0\"/>", "<mass value=\"-6.0\"/>"), "file",
                "link 'link2' <inertial>: mass -6, expected a number >= 0 kg");
  // Eigenvalues of [[0.83, 2, 0], [2, 0.83, 0], [0, 0, 0.83]]: 0.83 ± 2 and 0.83.
  ExpectBadUrdf(EditedPlanar("ixx=\"0.83\" ixy=\"0\"", "ixx=\"0.83\" ixy=\"2\""), "file",
                "link 'link1' <inertial>: the inertia is not positive semidefinite (smallest "
                "eigenvalue -1.17");
}

TEST(UrdfManipulatorTest, BadOptionsNameTheField) {
  UrdfOptions flat = PlanarOptions();
  flat.gravity = test::Vec2(0.0, -9.81);
  test::ExpectInvalid([&] { UrdfManipulator::FromFile(kPlanarUrdf, flat); }, "gravity",
                      "expected 3 values", test::Message::kContains);
  UrdfOptions armature = PlanarOptions();
  armature.joint_inertia = Vec::Ones(3);
  test::ExpectInvalid([&] { UrdfManipulator::FromFile(kPlanarUrdf, armature); }, "joint_inertia",
                      "expected 2 values (one per joint), got 3", test::Message::kContains);
  armature.joint_inertia = test::Vec2(0.5, -1.0);
  test::ExpectInvalid([&] { UrdfManipulator::FromFile(kPlanarUrdf, armature); }, "joint_inertia",
                      "expected values >= 0 kg·m², found -1 for joint 'joint2'",
                      test::Message::kContains);
}

TEST(UrdfManipulatorTest, JointsCarryTheirNamesAndLimits) {
  const auto urdf = UrdfManipulator::FromFile(kPlanarUrdf, PlanarOptions());
  ASSERT_EQ(urdf->joints().size(), 2u);
  EXPECT_EQ(urdf->joints()[0].name, "joint1");
  EXPECT_EQ(urdf->joints()[1].name, "joint2");
  EXPECT_DOUBLE_EQ(urdf->joints()[1].lower, -3.14159);  // robots/planar_2r.urdf <limit>
  EXPECT_DOUBLE_EQ(urdf->joints()[1].upper, 3.14159);
  EXPECT_DOUBLE_EQ(urdf->joints()[0].effort, 500.0);
  EXPECT_EQ(urdf->link_scale(), Vec::Ones(2));
  const auto scaled = urdf->WithScaledLinks(test::Vec2(2.0, 0.5));
  EXPECT_EQ(static_cast<const UrdfManipulator&>(*scaled).link_scale(), test::Vec2(2.0, 0.5));
  EXPECT_EQ(static_cast<const UrdfManipulator&>(*scaled).xml(), urdf->xml());
}

// One model, one workspace per thread: results must not depend on what the
// other thread computes (KDL joints about an arbitrary axis cache their last
// rotation; each workspace holds its own copy of the chain).
TEST(UrdfManipulatorTest, ConcurrentRunsOnOneModelGiveTheSequentialResults) {
  const auto urdf = UrdfManipulator::FromFile(kPlanarUrdf, PlanarOptions());
  Rng rng(7);
  std::vector<Vec> qs;
  for (int k = 0; k < 4000; ++k) qs.push_back(test::Vec2(rng.Uniform(-3, 3), rng.Uniform(-3, 3)));
  std::vector<Mat> expected;
  for (const Vec& q : qs) expected.push_back(urdf->M(q));
  std::atomic<int> mismatches{0};
  auto run = [&](bool reverse) {
    const auto data = urdf->CreateData();
    for (size_t k = 0; k < qs.size(); ++k) {
      const size_t i = reverse ? qs.size() - 1 - k : k;
      if (urdf->M(qs[i], *data) != expected[i]) ++mismatches;
      urdf->ForwardDynamics(qs[i], qs[i], qs[i], *data);
    }
  };
  std::thread a(run, false), b(run, true);
  a.join();
  b.join();
  EXPECT_EQ(mismatches.load(), 0);
}

// The reflected actuator inertia J adds J to M's diagonal and J q̈ to the
// inverse dynamics, nothing else (the toolboxes' model of G²·Jm).
TEST(UrdfManipulatorTest, JointInertiaAddsToTheDiagonalOnly) {
  UrdfOptions o = PlanarOptions();
  o.joint_inertia = test::Vec2(0.7, 2.3);
  const auto with = UrdfManipulator::FromFile(kPlanarUrdf, o);
  const auto without = UrdfManipulator::FromFile(kPlanarUrdf, PlanarOptions());
  const Vec q = test::Vec2(0.3, -1.1), qdot = test::Vec2(0.4, 2.0), qddot = test::Vec2(-3.0, 5.0);
  const Mat dm = with->M(q) - without->M(q);
  EXPECT_NEAR(dm(0, 0), 0.7, 1e-12);
  EXPECT_NEAR(dm(1, 1), 2.3, 1e-12);
  EXPECT_EQ(dm(0, 1), 0.0);
  EXPECT_EQ(with->G(q), without->G(q));
  EXPECT_EQ(with->CoriolisTorque(q, qdot), without->CoriolisTorque(q, qdot));
  EXPECT_LT((with->InverseDynamics(q, qdot, qddot) - without->InverseDynamics(q, qdot, qddot) -
             test::Vec2(0.7 * -3.0, 2.3 * 5.0))
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
}

}  // namespace
}  // namespace tsm
