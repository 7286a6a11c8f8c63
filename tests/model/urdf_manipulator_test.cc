// Tests for URDF arms (tsm/model/urdf_manipulator.h): robots/planar_2r.urdf
// is the planar_2r model with its default parameters, so orocos-kdl's M(q),
// C(q, q̇) q̇ and G(q) must equal the closed forms of tsm/model/planar_2r.h
// (Spong, Hutchinson & Vidyasagar §7.4) to rounding, at random states.
#include "tsm/model/urdf_manipulator.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "support/expect_invalid.h"
#include "support/test_vectors.h"
#include "tsm/common/random.h"
#include "tsm/model/planar_2r.h"

namespace tsm {
namespace {

const char* kPlanarUrdf = "robots/planar_2r.urdf";

UrdfOptions PlanarOptions() {
  UrdfOptions o;
  o.base_link = "base";
  o.tip_link = "tip";
  o.gravity = Vec::Zero(3);
  o.gravity(1) = -9.81;  // planar_2r's gravity acts along −y
  return o;
}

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

TEST(UrdfManipulatorTest, BadInputNamesTheFileAndTheField) {
  test::ExpectInvalid([] { UrdfManipulator::FromFile("robots/none.urdf", PlanarOptions()); },
                      "file", "cannot open robots/none.urdf", test::Message::kContains);
  test::ExpectInvalid([] { UrdfManipulator::FromString("<robot", "x.urdf", PlanarOptions()); },
                      "file", "x.urdf: not a URDF", test::Message::kContains);
  UrdfOptions wrong_tip = PlanarOptions();
  wrong_tip.tip_link = "hand";
  test::ExpectInvalid([&] { UrdfManipulator::FromFile(kPlanarUrdf, wrong_tip); },
                      "base_link/tip_link", "no chain from link 'base' to link 'hand'",
                      test::Message::kContains);
  UrdfOptions flat = PlanarOptions();
  flat.gravity = test::Vec2(0.0, -9.81);
  test::ExpectInvalid([&] { UrdfManipulator::FromFile(kPlanarUrdf, flat); }, "gravity",
                      "expected 3 values", test::Message::kContains);
}

}  // namespace
}  // namespace tsm
