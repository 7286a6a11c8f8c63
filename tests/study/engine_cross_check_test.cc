// MuJoCo against the project's own KDL plant on the real arms (robots/):
//   - open loop: q̈ of MuJoCo's recursive dynamics equals KDL's forward
//     dynamics to 1e-9 relative at 1,000 random states, when MuJoCo is given
//     the chain's inertials (the default); with MuJoCo's own reading of the
//     URDF (inertials "urdf") the PUMA's unphysical links are changed by
//     balanceinertia and the mass bound, and the difference is measured;
//   - closed loop: the 6 s tracking runs of problems/puma560_track.json and
//     problems/panda_track.json settle on both engines within two
//     observation intervals of each other, joint by joint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "support/mujoco_difference.h"
#include "tsm/model/urdf_manipulator.h"
#include "tsm/sim/mujoco_engine.h"
#include "tsm/spec/engine_spec.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/study/spec_simulation.h"

namespace tsm {
namespace {

// The plant of a problem spec (a UrdfManipulator: the spec says "urdf").
const UrdfManipulator& Plant(const ProblemSpec& spec) {
  return dynamic_cast<const UrdfManipulator&>(*spec.plant);
}

// Over 1,000 random states (tests/support/mujoco_difference.h).
double LargestAccelerationDifference(const UrdfManipulator& model, const MujocoOptions& o) {
  return test::LargestMujocoDifference(model, o, 1000);
}

class RobotCrossCheck : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override { spec_ = LoadProblemSpec(GetParam()); }
  ProblemSpec spec_;
};

TEST_P(RobotCrossCheck, OpenLoopAccelerationsAgree) {
  const double d = LargestAccelerationDifference(Plant(spec_), MujocoOptions{});
  std::printf("%s: max relative q̈ difference, model inertials: %.3g\n", GetParam(), d);
  EXPECT_LT(d, 1e-9);
  // The spec's nominal model (scaled links) too.
  const double scaled = LargestAccelerationDifference(
      dynamic_cast<const UrdfManipulator&>(*spec_.nominal), MujocoOptions{});
  EXPECT_LT(scaled, 1e-9);
}

TEST_P(RobotCrossCheck, MujocosOwnReadingOfTheUrdf) {
  MujocoOptions o;
  o.inertials = MujocoInertials::kCompiled;
  const double d = LargestAccelerationDifference(Plant(spec_), o);
  std::printf("%s: max relative q̈ difference, MuJoCo's own inertials: %.3g\n", GetParam(), d);
  // The PUMA's link 3 is balanced (its principal inertias fail the triangle
  // inequality and are replaced by their mean) and its massless link 1 gets
  // 1e-6 kg: a real change of the arm, measured 4.7e-2. The Panda's links
  // compile unchanged (the generated model gives MuJoCo their principal
  // axes): measured 1.4e-14.
  const bool puma = std::string(GetParam()).find("puma") != std::string::npos;
  EXPECT_LT(d, puma ? 0.1 : 1e-9);
}

// Both engines integrate the same equations, the disturbance evaluated at
// every RK4 stage on both: the transient agrees to rounding, the settle
// times to two intervals, and the final errors to 1 % of the spec's band.
TEST_P(RobotCrossCheck, ClosedLoopSettlesAlike) {
  SpecSimulation runs[2];
  for (int e = 0; e < 2; ++e) {
    SelectEngine(spec_, e == 0 ? "tsm" : "mujoco");
    runs[e] = SimulateSpec(spec_, spec_.controller.law, /*record=*/true);
    ASSERT_TRUE(runs[e].result.ok()) << runs[e].result.message;
  }
  // Over the first 0.5 s (before the sliding regime's chattering can
  // amplify rounding), state and torque within 1e-9 (relative to 1 + the
  // value): a disturbance held over each step would differ by O(h) there.
  double state = 0.0, torque = 0.0;
  for (std::size_t k = 0; k < runs[0].trajectory.size() && runs[0].trajectory[k].t <= 0.5; ++k) {
    const StepRecord &a = runs[0].trajectory[k], &b = runs[1].trajectory[k];
    state = std::max(state, (a.q - b.q).cwiseAbs().maxCoeff());
    torque = std::max(torque, (a.tau - b.tau).cwiseAbs().maxCoeff() / (1.0 + a.tau.norm()));
  }
  std::printf("%s: first 0.5 s, max |q| difference %.3g rad, max relative tau difference %.3g\n",
              GetParam(), state, torque);
  EXPECT_LT(state, 1e-9);
  EXPECT_LT(torque, 1e-9);
  const double interval = runs[0].time_resolution;
  for (int j = 0; j < spec_.dof; ++j) {
    for (auto settle : {&JointMetrics::settle_time_q, &JointMetrics::settle_time_qdot}) {
      const auto& a = runs[0].joints[j].*settle;
      const auto& b = runs[1].joints[j].*settle;
      ASSERT_TRUE(a && b) << "joint " << j + 1;
      EXPECT_LE(std::abs(*a - *b), 2.0 * interval + 1e-12) << "joint " << j + 1;
    }
    EXPECT_NEAR(runs[1].joints[j].final_abs_q_error, runs[0].joints[j].final_abs_q_error,
                0.01 * spec_.q_error(j));
  }
  // Peak torques within 2 %: over the whole run on the PUMA; on the Panda
  // over the first second, its transient. After it the Panda's law at 1 kHz
  // chatters in a regime that rounding alone reshuffles: a 1e-9 rad change of
  // q0 moves joint 1's RMS torque over [1, 6] s from 18.4 to 22.4 N·m on the
  // own engine, and it is 10.5 to 28.8 N·m over such runs on either engine
  // (README, MuJoCo as the plant engine), so its spikes' peaks are no engine
  // property.
  const bool panda = std::string(GetParam()).find("panda") != std::string::npos;
  const double window = panda ? 1.0 : 1e300;
  for (int j = 0; j < spec_.dof; ++j) {
    double peak[2] = {0.0, 0.0};
    for (int e = 0; e < 2; ++e) {
      for (const StepRecord& r : runs[e].trajectory) {
        if (r.t <= window) peak[e] = std::max(peak[e], std::abs(r.tau(j)));
      }
    }
    EXPECT_NEAR(peak[1], peak[0], 0.02 * peak[0]) << "joint " << j + 1;
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, RobotCrossCheck,
                         ::testing::Values("problems/puma560_track.json",
                                           "problems/panda_track.json"),
                         [](const auto& info) {
                           return std::string(info.param).find("puma") != std::string::npos
                                      ? "Puma560"
                                      : "Panda";
                         });

}  // namespace
}  // namespace tsm
