#pragma once
// How far MuJoCo's forward dynamics is from the model's own: the largest
// |q̈_MuJoCo − q̈_own| / (1 + max |q̈_own|) over random states (q in [−π, π],
// q̇ in [−2, 2] rad/s) and torques (in [−20, 20] N·m).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "tsm/common/random.h"
#include "tsm/model/urdf_manipulator.h"
#include "tsm/sim/mujoco_engine.h"

namespace tsm::test {

inline double LargestMujocoDifference(const UrdfManipulator& model,
                                      const MujocoOptions& options = {}, int states = 200,
                                      std::uint64_t seed = 560) {
  const MujocoEngine engine(model, options);
  const std::unique_ptr<PlantStepper> stepper = engine.CreateStepper(options.timestep);
  const std::unique_ptr<ManipulatorData> data = model.CreateData();
  Rng rng(seed);
  double largest = 0.0;
  const int n = model.dof();
  for (int k = 0; k < states; ++k) {
    Vec q(n), qdot(n), tau(n);
    for (int i = 0; i < n; ++i) {
      q(i) = rng.Uniform(-M_PI, M_PI);
      qdot(i) = rng.Uniform(-2.0, 2.0);
      tau(i) = rng.Uniform(-20.0, 20.0);
    }
    const Vec expected = model.ForwardDynamics(q, qdot, tau, *data);
    stepper->SetState(q, qdot);
    const Vec got = stepper->Load(0.0, tau);
    largest = std::max(
        largest, (got - expected).cwiseAbs().maxCoeff() / (1.0 + expected.cwiseAbs().maxCoeff()));
  }
  return largest;
}

}  // namespace tsm::test
