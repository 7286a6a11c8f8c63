// Joint friction (tsm/model/friction.h) and a model with it
// (tsm/model/frictional_manipulator.h): the friction torque against its
// closed form, the validation of the coefficients, and the planar arm's
// forward and inverse dynamics with friction against the closed form
// M⁻¹ (τ − C q̇ − G − τ_f) of src/tsm/model/planar_2r.h.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "support/expect_invalid.h"
#include "support/test_vectors.h"
#include "tsm/common/random.h"
#include "tsm/model/frictional_manipulator.h"
#include "tsm/model/planar_2r.h"

namespace tsm {
namespace {

using test::Vec2;

Friction Some() { return {Vec2(0.5, 0.2), Vec2(2.0, 1.0), Vec2(0.1, -0.3), Vec2(0.0, 0.05)}; }

TEST(FrictionTest, TorqueIsViscousPlusCoulombPlusOffset) {
  const Friction f = Some();
  // Joint 1: exact sign; joint 2: tanh(q̇ / 0.05).
  const Vec t = f.Torque(Vec2(0.4, 0.02));
  EXPECT_DOUBLE_EQ(t(0), 0.5 * 0.4 + 2.0 * 1.0 + 0.1);
  EXPECT_DOUBLE_EQ(t(1), 0.2 * 0.02 + 1.0 * std::tanh(0.02 / 0.05) - 0.3);
  const Vec back = f.Torque(Vec2(-0.4, -0.02));  // Coulomb and viscous turn with q̇
  EXPECT_DOUBLE_EQ(back(0), -0.5 * 0.4 - 2.0 + 0.1);
  EXPECT_DOUBLE_EQ(f.Torque(Vec2(0.0, 0.0))(0), 0.1);  // sign(0) = 0: the offset alone
  EXPECT_EQ(Friction::None(3).Torque(Vec::Constant(3, 2.0)), Vec::Zero(3));
}

TEST(FrictionTest, CoefficientsAreValidated) {
  Friction f = Some();
  f.coulomb(1) = -1.0;
  test::ExpectInvalid([&] { f.Validate(2); }, "friction.coulomb[1]",
                      "expected a finite value >= 0, found -1", test::Message::kContains);
  f = Some();
  f.viscous = Vec::Zero(3);
  test::ExpectInvalid([&] { f.Validate(2); }, "friction.viscous", "expected 2 values",
                      test::Message::kContains);
  f = Some();
  f.offset(0) = NAN;
  test::ExpectInvalid([&] { f.Validate(2); }, "friction.offset[0]", "expected a finite value",
                      test::Message::kContains);
}

TEST(FrictionalManipulatorTest, PlanarDynamicsWithFrictionEqualTheClosedForm) {
  const auto rigid = std::make_shared<const Planar2R>(Planar2RParameters{});
  const FrictionalManipulator arm(rigid, Some());
  Rng rng(10);
  for (int k = 0; k < 200; ++k) {
    const Vec q = Vec2(rng.Uniform(-3, 3), rng.Uniform(-3, 3));
    const Vec qdot = Vec2(rng.Uniform(-2, 2), rng.Uniform(-2, 2));
    const Vec tau = Vec2(rng.Uniform(-50, 50), rng.Uniform(-50, 50));
    const Vec expected = rigid->M(q).llt().solve(tau - rigid->CoriolisTorque(q, qdot) -
                                                 rigid->G(q) - Some().Torque(qdot));
    EXPECT_LT((arm.ForwardDynamics(q, qdot, tau) - expected).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((arm.InverseDynamics(q, qdot, expected) - tau).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_EQ(arm.M(q), rigid->M(q));  // the rigid part is the rigid model's
  }
  const std::unique_ptr<Manipulator> scaled = arm.WithScaledLinks(Vec2(1.2, 0.8));
  EXPECT_EQ(FrictionTorque(*scaled, Vec2(0.3, -0.1)), Some().Torque(Vec2(0.3, -0.1)));
  EXPECT_EQ(RigidPart(arm).name(), "planar_2r");
  EXPECT_EQ(&RigidPart(*rigid), rigid.get());
  EXPECT_EQ(FrictionTorque(*rigid, Vec2(1.0, 1.0)), Vec::Zero(2));
  test::ExpectInvalid([&] { FrictionalManipulator(rigid, Friction::None(3)); }, "friction.viscous",
                      "expected 2 values", test::Message::kContains);
}

}  // namespace
}  // namespace tsm
