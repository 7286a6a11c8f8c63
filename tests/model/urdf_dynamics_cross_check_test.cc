// The URDF model's own recursive algorithms (UrdfDynamics::kTsm, the
// default) against orocos-kdl's solvers (kKdl) on the same chain: M, C q̇, G,
// q̈ and τ equal to 1e-12 relative at 1,000 random states on every arm of
// robots/ (with joint inertia and scaled links) and on random arms with
// rotated axes and inertial frames, fixed links and side branches
// (tests/support/random_urdf.h). MuJoCo, the third implementation, is
// compared in tests/sim/urdf_features_test.cc and tests/study/.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "support/random_urdf.h"
#include "tsm/common/random.h"
#include "tsm/model/urdf_manipulator.h"

namespace tsm {
namespace {

struct Arm {
  std::string name;
  std::string xml;  ///< empty: read `file`
  std::string file;
  UrdfOptions options;
};

Vec Uniform(Rng& rng, int n, double lo, double hi) {
  Vec v(n);
  for (int i = 0; i < n; ++i) v(i) = rng.Uniform(lo, hi);
  return v;
}

std::unique_ptr<Manipulator> Make(const Arm& arm, UrdfDynamics dynamics, const Vec& scale) {
  UrdfOptions o = arm.options;
  o.dynamics = dynamics;
  const std::unique_ptr<UrdfManipulator> m =
      arm.xml.empty() ? UrdfManipulator::FromFile(arm.file, o)
                      : UrdfManipulator::FromString(arm.xml, arm.name, o);
  EXPECT_EQ(m->dynamics(), dynamics);
  if (scale.size() == 0)
    return std::unique_ptr<Manipulator>(m->WithScaledLinks(Vec::Ones(m->dof())));
  return m->WithScaledLinks(scale);
}

std::vector<Arm> Arms() {
  std::vector<Arm> arms;
  UrdfOptions planar{"base", "tip", Vec::Zero(3)};
  planar.gravity(1) = -9.81;
  arms.push_back({"planar_2r", "", "robots/planar_2r.urdf", planar});
  UrdfOptions puma{"base_link", "tool", Vec()};
  puma.joint_inertia = Vec::LinSpaced(6, 0.2, 1.2);
  arms.push_back({"puma560", "", "robots/puma560.urdf", puma});
  arms.push_back(
      {"panda_with_hand", "", "robots/panda.urdf", {"panda_link0", "panda_hand", Vec()}});
  UrdfOptions vendor{"panda_link0", "panda_hand", Vec()};
  vendor.joint_inertia_from_file = true;
  arms.push_back({"vendor_panda", "", "robots/vendor/panda_arm_hand.urdf", vendor});
  Rng rng(26);
  for (int k = 0; k < 6; ++k) {
    const test::RandomUrdf r = test::MakeRandomUrdf(rng, 3 + k % 5);
    UrdfOptions o{"base", "tip", Vec()};
    for (const std::string& j : r.side_joints) o.locked_positions[j] = rng.Uniform(-2.0, 2.0);
    o.joint_inertia = Uniform(rng, r.dof, 0.0, 0.5);
    arms.push_back({"random_" + std::to_string(k), r.xml, "", o});
  }
  return arms;
}

double Relative(const Vec& a, const Vec& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}
double Relative(const Mat& a, const Mat& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

TEST(UrdfDynamicsCrossCheck, OwnAlgorithmsEqualKdlOnEveryArm) {
  const std::vector<Arm> arms = Arms();
  const int per_arm = 1000 / static_cast<int>(arms.size()) + 1;
  Rng rng(1000);
  for (const Arm& arm : arms) {
    SCOPED_TRACE(arm.name);
    const int n = Make(arm, UrdfDynamics::kTsm, Vec())->dof();
    const Vec scale = Uniform(rng, n, 0.8, 1.2);
    const auto own = Make(arm, UrdfDynamics::kTsm, scale);
    const auto kdl = Make(arm, UrdfDynamics::kKdl, scale);
    const auto own_data = own->CreateData(), kdl_data = kdl->CreateData();
    double worst[5] = {0, 0, 0, 0, 0};
    for (int k = 0; k < per_arm; ++k) {
      const Vec q = Uniform(rng, n, -M_PI, M_PI), qdot = Uniform(rng, n, -2.0, 2.0);
      const Vec qddot = Uniform(rng, n, -5.0, 5.0), tau = Uniform(rng, n, -30.0, 30.0);
      worst[0] = std::max(worst[0], Relative(own->M(q, *own_data), kdl->M(q, *kdl_data)));
      worst[1] = std::max(worst[1], Relative(own->CoriolisTorque(q, qdot, *own_data),
                                             kdl->CoriolisTorque(q, qdot, *kdl_data)));
      worst[2] = std::max(worst[2], Relative(own->G(q, *own_data), kdl->G(q, *kdl_data)));
      worst[3] = std::max(worst[3], Relative(own->ForwardDynamics(q, qdot, tau, *own_data),
                                             kdl->ForwardDynamics(q, qdot, tau, *kdl_data)));
      worst[4] = std::max(worst[4], Relative(own->InverseDynamics(q, qdot, qddot, *own_data),
                                             kdl->InverseDynamics(q, qdot, qddot, *kdl_data)));
    }
    std::printf("%-16s M %.2g, C qdot %.2g, G %.2g, qddot %.2g, tau %.2g\n", arm.name.c_str(),
                worst[0], worst[1], worst[2], worst[3], worst[4]);
    for (double w : worst) EXPECT_LT(w, 1e-12);
  }
}

TEST(UrdfDynamicsCrossCheck, TheDefaultIsTheOwnAlgorithms) {
  UrdfOptions o{"base_link", "tool", Vec()};
  EXPECT_EQ(UrdfManipulator::FromFile("robots/puma560.urdf", o)->dynamics(), UrdfDynamics::kTsm);
}

}  // namespace
}  // namespace tsm
