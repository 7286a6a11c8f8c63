// The regressor against the recursive Newton–Euler algorithm it linearises:
// Y(q, q̇, q̈) φ(chain) = Rnea(chain, q, q̇, q̈) + τ_f(q̇) on random chains
// (random axes, offsets, inertias with products of inertia, rotor inertia)
// at random states; and the inertial-parameter conversions.
#include "tsm/identify/regressor.h"

#include <gtest/gtest.h>

#include "support/random_chain.h"
#include "tsm/common/error.h"
#include "tsm/common/random.h"
#include "tsm/identify/inertial_parameters.h"
#include "tsm/model/friction.h"
#include "tsm/model/rigid_body_dynamics.h"

namespace tsm {
namespace {

TEST(RegressorTest, TimesParametersIsInverseDynamicsWithFriction) {
  Rng rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 1 + trial % kMaxDof;
    const RigidBodyChain chain = test::RandomChain(rng, n, /*rotor=*/true);
    Friction friction;
    friction.viscous = test::RandomJointVec(rng, n, 0.0, 2.0);
    friction.coulomb = test::RandomJointVec(rng, n, 0.0, 3.0);
    friction.offset = test::RandomJointVec(rng, n, -1.0, 1.0);
    friction.coulomb_velocity = test::RandomJointVec(rng, n, 0.0, 0.05);
    RegressorLayout layout{n, true, FrictionColumns::kViscousCoulombOffset,
                           friction.coulomb_velocity};
    const Eigen::VectorXd phi =
        ParametersOf(chain, layout, friction.viscous, friction.coulomb, friction.offset);
    RigidBodyWorkspace<double> ws;
    Eigen::MatrixXd y(n, layout.Columns());
    for (int k = 0; k < 30; ++k) {
      const Vec q = test::RandomJointVec(rng, n, -3.0, 3.0);
      const Vec qd = test::RandomJointVec(rng, n, -2.0, 2.0);
      const Vec qdd = test::RandomJointVec(rng, n, -5.0, 5.0);
      InverseDynamicsRegressor(chain, layout, q, qd, qdd, y);
      Vec tau;
      Rnea(chain, q, qd, qdd, ws, tau);
      tau += friction.Torque(qd);
      const Vec predicted = y * phi;
      for (int j = 0; j < n; ++j) {
        ASSERT_NEAR(predicted(j), tau(j), 1e-12 * (1.0 + tau.cwiseAbs().maxCoeff()))
            << "n " << n << " joint " << j;
      }
    }
  }
}

TEST(RegressorTest, ColumnsAreNamedInLayoutOrder) {
  const RegressorLayout layout{2, true, FrictionColumns::kViscousCoulomb, {}};
  EXPECT_EQ(layout.Columns(), 2 * 10 + 2 + 4);
  EXPECT_EQ(layout.ColumnName(0), "body 1 m");
  EXPECT_EQ(layout.ColumnName(13), "body 2 mcz");
  EXPECT_EQ(layout.ColumnName(21), "joint 2 rotor_inertia");
  EXPECT_EQ(layout.ColumnName(24), "joint 2 viscous");
  EXPECT_EQ(layout.ColumnUnit(25), "N·m");
  EXPECT_EQ(layout.ColumnUnit(19), "kg·m²");
}

TEST(InertialParametersTest, RoundTripsAndLogCholesky) {
  Rng rng(3);
  const RigidBodyChain chain = test::RandomChain(rng, kMaxDof, false);
  for (int i = 0; i < kMaxDof; ++i) {
    const BodyParameters pi = BodyParametersOf(chain, i);
    RigidBodyChain copy = chain;
    SetBodyParameters(copy, i, pi);
    EXPECT_NEAR(copy.mass[i], chain.mass[i], 1e-12);
    EXPECT_TRUE(copy.com[i].isApprox(chain.com[i], 1e-12));
    EXPECT_TRUE(copy.inertia_com[i].isApprox(chain.inertia_com[i], 1e-10));
    EXPECT_GT(PseudoInertiaMinEigenvalue(pi), 0.0);  // a random rigid body
    const BodyParameters theta = LogCholeskyOf(pi);
    const auto back = BodyParametersFromLogCholesky(theta.data());
    for (int k = 0; k < kBodyParameters; ++k) {
      EXPECT_NEAR(back[k], pi(k), 1e-12 * (1.0 + std::fabs(pi(k)))) << BodyParameterName(k);
    }
  }
}

TEST(InertialParametersTest, AnyThetaIsARigidBody) {
  // Rucker & Wensing (2022): every θ maps to a positive definite pseudo-inertia.
  Rng rng(8);
  for (int k = 0; k < 1000; ++k) {
    BodyParameters theta;
    for (int j = 0; j < kBodyParameters; ++j) theta(j) = rng.Uniform(-3.0, 3.0);
    const auto p = BodyParametersFromLogCholesky(theta.data());
    const BodyParameters pi = Eigen::Map<const BodyParameters>(p.data());
    EXPECT_GT(pi(0), 0.0);
    EXPECT_GT(PseudoInertiaMinEigenvalue(pi), -1e-12 * pi.cwiseAbs().maxCoeff());
  }
}

TEST(InertialParametersTest, PointMassOffsetFailsTheTriangleInequalityCheck) {
  // A body whose inertia about its centre of mass violates Ixx + Iyy >= Izz is no rigid
  // body: its pseudo-inertia has a negative eigenvalue (Wensing et al. 2018, Theorem 1).
  BodyParameters pi;
  pi << 1.0, 0.0, 0.0, 0.0, 0.01, 0.0, 0.0, 0.01, 0.0, 0.05;
  EXPECT_LT(PseudoInertiaMinEigenvalue(pi), 0.0);
  EXPECT_THROW(LogCholeskyOf(pi), InvalidArgument);
}

}  // namespace
}  // namespace tsm
