// Tests for the inverse-dynamics TSM controller, eq. (24) (tsm/control/tsm_controller.h):
//   v = q̈_d − r(s) − (1/(βγ)) sig(q̃̇)^(2−γ),  τ = M0 v + C0 q̇ + G0.
// With the nominal model equal to the plant, q̈ = M⁻¹(τ − C q̇ − G) = v exactly, i.e.
// q̈ − q̈_d = −r(s) − (1/(βγ)) sig(ė)^(2−γ) (closed-loop identity of docs/paper.md).
#include "tsm/control/tsm_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <tuple>

#include "support/test_vectors.h"
#include "tsm/common/error.h"
#include "tsm/common/random.h"
#include "tsm/control/reaching_laws/boundary_layer.h"
#include "tsm/control/reaching_laws/continuous.h"
#include "tsm/control/reaching_laws/discontinuous.h"
#include "tsm/model/hong2002_two_link.h"
#include "tsm/model/planar_2r.h"
#include "tsm/reference/sinusoid_reference.h"

namespace {

using tsm::ReferenceSample;
using tsm::SlidingSurface;
using tsm::TsmController;
using tsm::Vec;

using tsm::test::Vec2;

// |x|^a sign(x), written out here rather than taken from tsm/common.
double SignedPow(double x, double a) {
  const double m = std::pow(std::fabs(x), a);
  return x < 0 ? -m : m;
}

// Gains per joint, different on the two joints so a mix-up would show.
const double kBeta[2] = {0.5, 0.8};
const double kGamma[2] = {1.5, 1.3};
const double kK[2] = {10.0, 7.0};
const double kEps[2] = {1.0, 0.3};
const double kK1[2] = {10.0, 16.0};
const double kK2[2] = {30.0, 16.0};
const double kRho[2] = {0.2, 0.5};

std::shared_ptr<const tsm::ReachingLaw> MakeLaw(const std::string& name) {
  if (name == "discontinuous") {
    return std::make_shared<tsm::DiscontinuousReaching>(Vec2(kK[0], kK[1]));
  }
  if (name == "boundary_layer") {
    return std::make_shared<tsm::BoundaryLayerReaching>(Vec2(kK[0], kK[1]), Vec2(kEps[0], kEps[1]));
  }
  return std::make_shared<tsm::ContinuousReaching>(
      tsm::ContinuousGains{Vec2(kK1[0], kK1[1]), Vec2(kK2[0], kK2[1]), Vec2(kRho[0], kRho[1])});
}

// r_i(s) by the table of docs/paper.md (eqs. 43, 44, 45), written out.
double ExpectedR(const std::string& law, int i, double s) {
  if (law == "discontinuous") return kK[i] * ((s > 0) - (s < 0));
  if (law == "boundary_layer") return kK[i] * std::max(-1.0, std::min(1.0, s / kEps[i]));
  return kK1[i] * s + kK2[i] * SignedPow(s, kRho[i]);
}

std::shared_ptr<const tsm::Manipulator> MakeModel(const std::string& name) {
  if (name == "hong2002") return std::make_shared<tsm::Hong2002TwoLink>(tsm::Hong2002Parameters{});
  return std::make_shared<tsm::Planar2R>(tsm::Planar2RParameters{});
}

// The paper's Section 5 trajectory q_d = [0.6 sin 1.5t, sin 2t].
tsm::SinusoidReference PaperReference() {
  return tsm::SinusoidReference(Vec::Zero(2), {{Vec2(0.6, 1.0), Vec2(1.5, 2.0), Vec2(0.0, 0.0)}});
}

class ClosedLoopIdentityTest
    : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(ClosedLoopIdentityTest, PlantAccelerationFollowsTheTsmErrorDynamics) {
  const std::string law_name = std::get<0>(GetParam());
  const auto plant = MakeModel(std::get<1>(GetParam()));
  const TsmController controller(
      plant, SlidingSurface(Vec2(kBeta[0], kBeta[1]), Vec2(kGamma[0], kGamma[1])),
      MakeLaw(law_name));
  EXPECT_EQ(controller.dof(), 2);
  EXPECT_EQ(&controller.nominal(), plant.get());
  const tsm::SinusoidReference reference = PaperReference();
  tsm::Rng rng(51);
  int negative_edot = 0;
  for (int k = 0; k < 300; ++k) {
    const double t = rng.Uniform(0.0, 10.0);
    const ReferenceSample ref = reference.Evaluate(t);
    const Vec q = Vec2(rng.Uniform(-3.5, 3.5), rng.Uniform(-3.5, 3.5));
    const Vec qdot = Vec2(rng.Uniform(-4.0, 4.0), rng.Uniform(-4.0, 4.0));
    const tsm::ControlOutput out = controller.Compute(q, qdot, ref);
    ASSERT_EQ(out.tau.size(), 2);
    ASSERT_EQ(out.s.size(), 2);
    const Vec qddot = plant->ForwardDynamics(q, qdot, out.tau);
    for (int i = 0; i < 2; ++i) {
      const double e = q(i) - ref.q(i), edot = qdot(i) - ref.qdot(i);
      if (edot < 0) ++negative_edot;
      const double s = e + kBeta[i] * SignedPow(edot, kGamma[i]);  // eq. (13)
      EXPECT_NEAR(out.s(i), s, 1e-13);
      const double expected =
          -ExpectedR(law_name, i, s) - SignedPow(edot, 2.0 - kGamma[i]) / (kBeta[i] * kGamma[i]);
      EXPECT_NEAR(qddot(i) - ref.qddot(i), expected, 1e-10 * (1.0 + std::fabs(expected)))
          << "joint " << i << " e=" << e << " edot=" << edot;
    }
  }
  EXPECT_GT(negative_edot, 100);  // both signs of ė were exercised
}

TEST_P(ClosedLoopIdentityTest, OnTheSurfaceOnlyTheEquivalentTermActs) {
  // β = 0.5, γ = 1.5, ė = [0.25, −4], e = [−0.0625, 4]: s = 0 exactly, so r(s) = 0
  // for every law and q̈ − q̈_d = −(4/3) sig(ė)^0.5 = [−2/3, 8/3] (hand computation).
  const std::string law_name = std::get<0>(GetParam());
  const auto plant = MakeModel(std::get<1>(GetParam()));
  const TsmController controller(plant, SlidingSurface(Vec2(0.5, 0.5), Vec2(1.5, 1.5)),
                                 MakeLaw(law_name));
  // q_d = q̇_d = 0 so that e and ė are exact and s is exactly 0 (sig(s)^ρ is not
  // Lipschitz at 0: a rounding-level s would give a visible r(s)).
  const ReferenceSample ref{Vec::Zero(2), Vec::Zero(2), Vec2(1.0, -2.0)};
  const Vec q = Vec2(-0.0625, 4.0);
  const Vec qdot = Vec2(0.25, -4.0);
  const tsm::ControlOutput out = controller.Compute(q, qdot, ref);
  EXPECT_EQ(out.s(0), 0.0);
  EXPECT_EQ(out.s(1), 0.0);
  const Vec qddot = plant->ForwardDynamics(q, qdot, out.tau);
  EXPECT_NEAR(qddot(0) - ref.qddot(0), -2.0 / 3.0, 1e-9);
  EXPECT_NEAR(qddot(1) - ref.qddot(1), 8.0 / 3.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    LawsTimesModels, ClosedLoopIdentityTest,
    ::testing::Combine(::testing::Values("discontinuous", "boundary_layer", "continuous"),
                       ::testing::Values("hong2002", "planar_2r")),
    [](const ::testing::TestParamInfo<ClosedLoopIdentityTest::ParamType>& info) {
      return std::get<0>(info.param) + "_" + std::get<1>(info.param);
    });

TEST(TsmControllerTest, Hong2002TorqueAtThePapersInitialState) {
  // Fig. 4 design (docs/paper.md): k1 = k2 = 16, ρ = 0.2, β = 0.5, γ = 1.48; q0 = [3, 3],
  // q̇0 = 0, t = 0 so q_d = 0, q̇_d = [0.9, 2], q̈_d = 0. Eq. (45) with M = diag(32, 13.2),
  // G = [0, 9.8 · 13.2 · q2]: τ_i = M_ii v_i + G_i.
  const auto plant = std::make_shared<tsm::Hong2002TwoLink>(tsm::Hong2002Parameters{});
  const TsmController controller(plant, SlidingSurface(Vec2(0.5, 0.5), Vec2(1.48, 1.48)),
                                 std::make_shared<tsm::ContinuousReaching>(tsm::ContinuousGains{
                                     Vec2(16.0, 16.0), Vec2(16.0, 16.0), Vec2(0.2, 0.2)}));
  const ReferenceSample ref = PaperReference().Evaluate(0.0);
  const tsm::ControlOutput out = controller.Compute(Vec2(3.0, 3.0), Vec2(0.0, 0.0), ref);
  const double edot[2] = {-0.9, -2.0};
  const double m[2] = {32.0, 13.2}, g[2] = {0.0, 9.8 * 13.2 * 3.0};
  for (int i = 0; i < 2; ++i) {
    const double s = 3.0 + 0.5 * SignedPow(edot[i], 1.48);
    const double v = -(16.0 * s + 16.0 * std::pow(s, 0.2)) - SignedPow(edot[i], 0.52) / 0.74;
    EXPECT_NEAR(out.s(i), s, 1e-14);
    EXPECT_NEAR(out.tau(i), m[i] * v + g[i], 1e-10);
  }
  // docs/paper.md: "the paper's gains ask for close to 2 kN·m on joint 1 at t = 0".
  EXPECT_GT(std::fabs(out.tau(0)), 1800.0);
  EXPECT_LT(std::fabs(out.tau(0)), 2000.0);
}

TEST(TsmControllerTest, TorqueUsesTheNominalModelNotThePlant) {
  // Nominal = plant with masses ×1.2 and ×0.8: M0 = diag(1.2·18.8 + 0.8·13.2, 0.8·13.2),
  // G0 = [0, 9.8 · 0.8 · 13.2 · q2]; τ = M0 v + G0 (eq. 24).
  const tsm::Hong2002TwoLink plant{tsm::Hong2002Parameters{}};
  std::shared_ptr<const tsm::Manipulator> nominal = plant.WithScaledLinks(Vec2(1.2, 0.8));
  const TsmController controller(nominal, SlidingSurface(Vec2(0.5, 0.5), Vec2(1.5, 1.5)),
                                 std::make_shared<tsm::DiscontinuousReaching>(Vec2(10.0, 10.0)));
  // q_d = 0 set-point: e = q, ė = q̇; ė = [0.25, −4] gives sig^1.5 = [0.125, −8].
  ReferenceSample ref{Vec::Zero(2), Vec::Zero(2), Vec2(1.0, -2.0)};
  const Vec q = Vec2(0.5, -0.5), qdot = Vec2(0.25, -4.0);
  const tsm::ControlOutput out = controller.Compute(q, qdot, ref);
  // s = [0.5 + 0.0625, −0.5 − 4] = [0.5625, −4.5]; r = [10, −10];
  // equivalent term (4/3) sig(ė)^0.5 = [2/3, −8/3]; v = q̈_d − r − eq.
  const double v0 = 1.0 - 10.0 - 2.0 / 3.0, v1 = -2.0 + 10.0 + 8.0 / 3.0;
  const double m0 = 1.2 * 18.8 + 0.8 * 13.2, m1 = 0.8 * 13.2;
  EXPECT_NEAR(out.s(0), 0.5625, 1e-15);
  EXPECT_NEAR(out.s(1), -4.5, 1e-15);
  EXPECT_NEAR(out.tau(0), m0 * v0, 1e-11);
  EXPECT_NEAR(out.tau(1), m1 * v1 + 9.8 * m1 * -0.5, 1e-11);
}

TEST(TsmControllerTest, JointCountMismatchThrows) {
  const auto plant = std::make_shared<tsm::Hong2002TwoLink>(tsm::Hong2002Parameters{});
  Vec three(3);
  three << 1.0, 1.0, 1.0;
  const SlidingSurface surface3(0.5 * three, 1.5 * three);
  const SlidingSurface surface2(Vec2(0.5, 0.5), Vec2(1.5, 1.5));
  try {
    TsmController c(plant, surface3, std::make_shared<tsm::DiscontinuousReaching>(10.0 * three));
    ADD_FAILURE() << "expected InvalidArgument";
  } catch (const tsm::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "controller");
    EXPECT_NE(std::string(e.what()).find("2 joints"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      TsmController(plant, surface2, std::make_shared<tsm::DiscontinuousReaching>(10.0 * three)),
      tsm::InvalidArgument);
  EXPECT_NO_THROW(TsmController(plant, surface2,
                                std::make_shared<tsm::DiscontinuousReaching>(Vec2(10.0, 10.0))));
}

TEST(TsmControllerTest, Accessors) {
  const auto plant = std::make_shared<tsm::Planar2R>(tsm::Planar2RParameters{});
  const TsmController controller(plant, SlidingSurface(Vec2(0.5, 0.7), Vec2(1.5, 1.6)),
                                 MakeLaw("continuous"));
  EXPECT_EQ(controller.law().name(), "continuous_tsm");
  EXPECT_EQ(controller.nominal().name(), "planar_2r");
  EXPECT_EQ(controller.surface().beta(), Vec2(0.5, 0.7));
}

}  // namespace
