// The contract every Manipulator keeps, checked on every model (Crocoddyl's
// factory-style suite): a new model passes it by being added to Models().
//   - M(q) symmetric positive definite;
//   - Ṁ − 2C skew-symmetric, and C(q, q̇) q̇ the Coriolis torque (where the
//     model has C as a matrix); q̇ᵀ(Ṁ − 2C)q̇ = 0 from C q̇ alone (every model);
//   - G the gradient of the potential energy (where the model has one);
//   - inverse ∘ forward dynamics = identity, both ways;
//   - a reused workspace gives the one-off results bit for bit;
//   - WithScaledLinks(1) is the model;
//   - a free run (τ = 0) conserves T + V (where the model has V), or, with
//     viscous and Coulomb friction, loses it and never gains any.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "support/random_spd.h"
#include "support/random_urdf.h"
#include "tsm/common/random.h"
#include "tsm/model/frictional_manipulator.h"
#include "tsm/model/hong2002_two_link.h"
#include "tsm/model/planar_2r.h"
#include "tsm/model/urdf_manipulator.h"

namespace {

using tsm::Manipulator;
using tsm::Mat;
using tsm::Rng;
using tsm::Vec;

struct ModelCase {
  std::string name;
  std::function<std::shared_ptr<const Manipulator>()> make;
};

std::shared_ptr<const Manipulator> RandomArm(int dof, std::uint64_t seed) {
  Rng rng(seed);
  const tsm::test::RandomUrdf arm = tsm::test::MakeRandomUrdf(rng, dof);
  tsm::UrdfOptions o{"base", "tip", Vec()};
  for (const std::string& j : arm.side_joints) o.locked_positions[j] = rng.Uniform(-1.0, 1.0);
  return std::shared_ptr<const Manipulator>(
      tsm::UrdfManipulator::FromString(arm.xml, "random arm", o));
}

std::vector<ModelCase> Models() {
  tsm::Planar2RParameters heavy_tip;  // a long, heavy second link: strong coupling
  heavy_tip.l2 = 1.2;
  heavy_tip.lc2 = 1.1;
  heavy_tip.m2 = 25.0;
  return {
      {"hong2002_two_link",
       [] { return std::make_shared<tsm::Hong2002TwoLink>(tsm::Hong2002Parameters{}); }},
      {"planar_2r", [] { return std::make_shared<tsm::Planar2R>(tsm::Planar2RParameters{}); }},
      {"planar_2r_heavy_tip", [heavy_tip] { return std::make_shared<tsm::Planar2R>(heavy_tip); }},
      {"urdf_planar_2r",
       [] {
         tsm::UrdfOptions o{"base", "tip", Vec::Zero(3)};
         o.gravity(1) = -9.81;
         return std::shared_ptr<const Manipulator>(
             tsm::UrdfManipulator::FromFile("robots/planar_2r.urdf", o));
       }},
      {"urdf_puma560",
       [] {
         return std::shared_ptr<const Manipulator>(tsm::UrdfManipulator::FromFile(
             "robots/puma560.urdf", tsm::UrdfOptions{"base_link", "tool", Vec()}));
       }},
      {"urdf_panda_with_hand",
       [] {
         return std::shared_ptr<const Manipulator>(tsm::UrdfManipulator::FromFile(
             "robots/panda.urdf", tsm::UrdfOptions{"panda_link0", "panda_hand", Vec()}));
       }},
      // Random arms (tests/support/random_urdf.h): rotated axes and inertial
      // frames, fixed links between the joints, side branches locked and lumped.
      {"urdf_random_5", [] { return RandomArm(5, 1); }},
      {"urdf_random_7", [] { return RandomArm(7, 2); }},
      // Viscous and smoothed Coulomb friction (no offset: a constant torque is
      // no dissipation) on a closed form and on a URDF arm.
      {"planar_2r_with_friction",
       [] {
         return std::make_shared<const tsm::FrictionalManipulator>(
             std::make_shared<const tsm::Planar2R>(tsm::Planar2RParameters{}),
             tsm::Friction{Vec::Constant(2, 0.8), Vec::Constant(2, 1.5), Vec::Zero(2),
                           Vec::Constant(2, 0.05)});
       }},
      {"urdf_panda_with_friction",
       [] {
         return std::make_shared<const tsm::FrictionalManipulator>(
             std::shared_ptr<const Manipulator>(tsm::UrdfManipulator::FromFile(
                 "robots/panda.urdf", tsm::UrdfOptions{"panda_link0", "panda_hand", Vec()})),
             tsm::Friction{Vec::Constant(7, 0.3), Vec::Constant(7, 0.5), Vec::Zero(7),
                           Vec::Constant(7, 0.02)});
       }},
      {"urdf_vendor_jaco",
       [] {
         tsm::UrdfOptions o{"base", "j2s7s300_end_effector", Vec()};
         return std::shared_ptr<const Manipulator>(
             tsm::UrdfManipulator::FromFile("robots/vendor/j2s7s300.urdf", o));
       }},
  };
}

class ModelContractTest : public ::testing::TestWithParam<ModelCase> {
 protected:
  void SetUp() override { model_ = GetParam().make(); }

  // A random state: q in [−π, π], q̇ in [−2, 2] rad/s.
  Vec RandomQ() { return Uniform(-M_PI, M_PI); }
  Vec RandomQdot() { return Uniform(-2.0, 2.0); }
  Vec Uniform(double lo, double hi) {
    Vec v(model_->dof());
    for (int i = 0; i < v.size(); ++i) v(i) = rng_.Uniform(lo, hi);
    return v;
  }
  // Largest |entry| of M over the sampled state: the scale of tolerances.
  double Scale(const Vec& q) const { return model_->M(q).cwiseAbs().maxCoeff(); }

  std::shared_ptr<const Manipulator> model_;
  Rng rng_{2005};
};

TEST_P(ModelContractTest, InertiaIsSymmetricPositiveDefinite) {
  for (int k = 0; k < 500; ++k) {
    const Vec q = RandomQ();
    const Mat m = model_->M(q);
    ASSERT_EQ(m.rows(), model_->dof());
    ASSERT_EQ(m, m.transpose()) << "q = " << q.transpose();
    const Eigen::SelfAdjointEigenSolver<Mat> eig(m);
    ASSERT_GT(eig.eigenvalues().minCoeff(), 0.0) << "q = " << q.transpose();
  }
}

TEST_P(ModelContractTest, MdotMinusTwoCIsSkewSymmetric) {
  if (!model_->CoriolisMatrix(RandomQ(), RandomQdot())) GTEST_SKIP() << "no C matrix";
  const double h = 1e-6;
  for (int k = 0; k < 200; ++k) {
    const Vec q = RandomQ(), qdot = RandomQdot();
    const Mat mdot = (model_->M(q + h * qdot) - model_->M(q - h * qdot)) / (2.0 * h);
    const Mat n = mdot - 2.0 * model_->CoriolisMatrix(q, qdot).value();
    EXPECT_LT((n + n.transpose()).cwiseAbs().maxCoeff(), 1e-7 * Scale(q)) << q.transpose();
  }
}

// The quadratic form of the skew-symmetry, q̇ᵀ(Ṁ − 2C)q̇ = 0, needs only the
// Coriolis torque C q̇: it checks it against M on every model, those without
// a C matrix (the URDF models, whose C q̇ comes from KDL) included.
TEST_P(ModelContractTest, CoriolisTorqueIsPassive) {
  const double h = 1e-6;
  for (int k = 0; k < 200; ++k) {
    const Vec q = RandomQ(), qdot = RandomQdot();
    const Mat mdot = (model_->M(q + h * qdot) - model_->M(q - h * qdot)) / (2.0 * h);
    const double form = qdot.dot(mdot * qdot) - 2.0 * qdot.dot(model_->CoriolisTorque(q, qdot));
    EXPECT_LT(std::abs(form), 1e-7 * Scale(q) * (1.0 + qdot.squaredNorm())) << q.transpose();
  }
}

TEST_P(ModelContractTest, CoriolisTorqueIsCTimesQdot) {
  if (!model_->CoriolisMatrix(RandomQ(), RandomQdot())) GTEST_SKIP() << "no C matrix";
  for (int k = 0; k < 200; ++k) {
    const Vec q = RandomQ(), qdot = RandomQdot();
    const Vec c_qdot = model_->CoriolisMatrix(q, qdot).value() * qdot;
    EXPECT_LT((model_->CoriolisTorque(q, qdot) - c_qdot).cwiseAbs().maxCoeff(), 1e-12 * Scale(q));
  }
}

TEST_P(ModelContractTest, GravityIsTheGradientOfThePotential) {
  if (!model_->PotentialEnergy(RandomQ())) GTEST_SKIP() << "no potential energy";
  const double h = 1e-6;
  for (int k = 0; k < 200; ++k) {
    const Vec q = RandomQ(), g = model_->G(q);
    for (int i = 0; i < model_->dof(); ++i) {
      const Vec dq = h * Vec::Unit(model_->dof(), i);
      const double fd =
          (*model_->PotentialEnergy(q + dq) - *model_->PotentialEnergy(q - dq)) / (2.0 * h);
      EXPECT_NEAR(g(i), fd, 1e-6 * (1.0 + g.cwiseAbs().maxCoeff())) << "joint " << i;
    }
  }
}

TEST_P(ModelContractTest, InverseAndForwardDynamicsAreInverses) {
  for (int k = 0; k < 500; ++k) {
    const Vec q = RandomQ(), qdot = RandomQdot(), tau = Uniform(-200.0, 200.0);
    const Vec qddot = model_->ForwardDynamics(q, qdot, tau);
    const Vec back = model_->InverseDynamics(q, qdot, qddot);
    EXPECT_LT((back - tau).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + tau.cwiseAbs().maxCoeff()));
    const Vec a = Uniform(-50.0, 50.0);
    const Vec forward = model_->ForwardDynamics(q, qdot, model_->InverseDynamics(q, qdot, a));
    EXPECT_LT((forward - a).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + a.cwiseAbs().maxCoeff()));
  }
}

TEST_P(ModelContractTest, InverseDynamicsIsMQddotPlusCoriolisPlusGravity) {
  for (int k = 0; k < 200; ++k) {
    const Vec q = RandomQ(), qdot = RandomQdot(), a = Uniform(-50.0, 50.0);
    // + τ_f(q̇) for a model with friction (zero for the others).
    const Vec expected = model_->M(q) * a + model_->CoriolisTorque(q, qdot) + model_->G(q) +
                         tsm::FrictionTorque(*model_, qdot);
    EXPECT_LT((model_->InverseDynamics(q, qdot, a) - expected).cwiseAbs().maxCoeff(),
              1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()));
  }
}

TEST_P(ModelContractTest, ReusedWorkspaceGivesTheOneOffResultsBitForBit) {
  const std::unique_ptr<tsm::ManipulatorData> data = model_->CreateData();
  for (int k = 0; k < 200; ++k) {
    const Vec q = RandomQ(), qdot = RandomQdot(), tau = Uniform(-200.0, 200.0);
    ASSERT_TRUE(tsm::test::SameBits(model_->ForwardDynamics(q, qdot, tau, *data),
                                    model_->ForwardDynamics(q, qdot, tau)));
    ASSERT_TRUE(tsm::test::SameBits(model_->InverseDynamics(q, qdot, tau, *data),
                                    model_->InverseDynamics(q, qdot, tau)));
    ASSERT_EQ(model_->M(q, *data), model_->M(q));
    ASSERT_TRUE(tsm::test::SameBits(model_->G(q, *data), model_->G(q)));
  }
}

TEST_P(ModelContractTest, LinksScaledByOneAreTheModel) {
  const std::unique_ptr<Manipulator> same = model_->WithScaledLinks(Vec::Ones(model_->dof()));
  EXPECT_EQ(same->name(), model_->name());
  EXPECT_EQ(same->dof(), model_->dof());
  for (int k = 0; k < 100; ++k) {
    const Vec q = RandomQ(), qdot = RandomQdot(), tau = Uniform(-200.0, 200.0);
    ASSERT_EQ(same->M(q), model_->M(q));
    ASSERT_TRUE(tsm::test::SameBits(same->G(q), model_->G(q)));
    ASSERT_TRUE(
        tsm::test::SameBits(same->CoriolisTorque(q, qdot), model_->CoriolisTorque(q, qdot)));
    ASSERT_TRUE(tsm::test::SameBits(same->ForwardDynamics(q, qdot, tau),
                                    model_->ForwardDynamics(q, qdot, tau)));
  }
}

TEST_P(ModelContractTest, FreeRunConservesEnergy) {
  // τ = 0: E = T + V is constant without friction; with viscous and Coulomb
  // friction, dE/dt = −q̇ᵀ τ_f(q̇) <= 0: it decays and never grows. Own RK4
  // at dt = 1e-4 over 2 s.
  if (!model_->PotentialEnergy(RandomQ())) GTEST_SKIP() << "no potential energy";
  const bool friction = dynamic_cast<const tsm::FrictionalManipulator*>(model_.get()) != nullptr;
  const int n = model_->dof();
  const Vec zero = Vec::Zero(n);
  const Vec q0 = Uniform(-1.0, 1.0);
  Vec q = q0, qdot = RandomQdot();
  const std::unique_ptr<tsm::ManipulatorData> data = model_->CreateData();
  auto accel = [&](const Vec& x, const Vec& v) {
    return model_->ForwardDynamics(x, v, zero, *data);
  };
  auto energy = [&](const Vec& x, const Vec& v) {
    return model_->KineticEnergy(x, v) + *model_->PotentialEnergy(x);
  };
  const double e0 = energy(q, qdot);
  const double scale = std::fabs(e0) + model_->KineticEnergy(q, qdot);
  const double dt = 1e-4;
  double max_drift = 0.0, max_growth = 0.0, previous = e0;
  for (int step = 0; step < 20000; ++step) {
    const Vec a1 = accel(q, qdot);
    const Vec q2 = q + 0.5 * dt * qdot, v2 = qdot + 0.5 * dt * a1;
    const Vec a2 = accel(q2, v2);
    const Vec q3 = q + 0.5 * dt * v2, v3 = qdot + 0.5 * dt * a2;
    const Vec a3 = accel(q3, v3);
    const Vec q4 = q + dt * v3, v4 = qdot + dt * a3;
    const Vec a4 = accel(q4, v4);
    q += dt / 6.0 * (qdot + 2.0 * v2 + 2.0 * v3 + v4);
    qdot += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    const double e = energy(q, qdot);
    max_drift = std::max(max_drift, std::fabs(e - e0) / scale);
    max_growth = std::max(max_growth, (e - previous) / scale);
    previous = e;
  }
  if (friction) {
    EXPECT_LT(max_growth, 1e-9);           // never grows, to the integrator's error
    EXPECT_LT(previous, e0 - 1e-3 * scale);  // and decays
  } else {
    EXPECT_LT(max_drift, 1e-6);
  }
  EXPECT_GT((q - q0).norm(), 0.1);  // the arm really moved: the check is not vacuous
}

INSTANTIATE_TEST_SUITE_P(EveryModel, ModelContractTest, ::testing::ValuesIn(Models()),
                         [](const ::testing::TestParamInfo<ModelCase>& info) {
                           return info.param.name;
                         });

}  // namespace
