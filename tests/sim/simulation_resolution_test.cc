#include "tsm/sim/simulation_resolution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tsm/reference/sinusoid_reference.h"

namespace tsm {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

Vec Vec2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

// The paper's Fig. 4 reference: q_d = (0.6 sin 1.5t, sin 2t) from q(0) = (3, 3).
SinusoidReference Fig4Reference() {
  return SinusoidReference(Vec::Zero(2), {{Vec2(0.6, 1.0), Vec2(1.5, 2.0), Vec::Zero(2)}});
}

TEST(SimulationResolutionTest, Rk4FloorIsEpsilonTimesTheScaleTimesRootSteps) {
  SimulationOptions o;  // RK4, dt 1e-4, 6 s: N = 60000
  const SimulationResolution r = ResolutionOf(Fig4Reference(), Vec2(3.0, 3.0), Vec2(0.0, 0.0), o);
  // S_q = |q(0)| = |q(0) − q_d(0)| = 3 (> max |q_d| = 0.6, 1); S_qdot = max |q̇_d| = Aω at t = 0.
  EXPECT_DOUBLE_EQ(r.q.At(0), kEps * 3.0 * std::sqrt(60000.0));
  EXPECT_DOUBLE_EQ(r.qdot.At(0), kEps * 0.9 * std::sqrt(60000.0));
  EXPECT_DOUBLE_EQ(r.qdot.At(1), kEps * 2.0 * std::sqrt(60000.0));
  EXPECT_EQ(r.q.integrator(0), 0.0);
  EXPECT_NE(r.q.Explain(0, "rad").find("machine epsilon"), std::string::npos);
}

TEST(SimulationResolutionTest, Dopri5FloorIsItsTolerance) {
  SimulationOptions o;
  o.method = IntegratorMethod::kDopri5;
  o.abs_tol = 1e-9;
  o.rel_tol = 1e-8;
  const SimulationResolution r = ResolutionOf(Fig4Reference(), Vec2(3.0, 3.0), Vec2(0.0, 0.0), o);
  EXPECT_DOUBLE_EQ(r.q.At(1), 1e-9 + 1e-8 * 3.0);
  EXPECT_DOUBLE_EQ(r.qdot.At(1), 1e-9 + 1e-8 * 2.0);
  EXPECT_NE(r.q.Explain(1, "rad").find("dopri5"), std::string::npos);
}

TEST(SimulationResolutionTest, TheScaleIsTheLargestOverTheHorizonAndTheInitialError) {
  SimulationOptions o;
  // Starting on the reference, |q_d| peaks at the amplitudes (within the
  // 2000-point sampling of the horizon: cos(ω·1.5 ms) of them).
  const SimulationResolution r = ResolutionOf(Fig4Reference(), Vec2(0.0, 0.0), Vec2(0.9, 2.0), o);
  EXPECT_NEAR(r.q.scale(0), 0.6, 0.6 * 1e-5);
  EXPECT_NEAR(r.q.scale(1), 1.0, 1e-5);
  const SimulationResolution far =
      ResolutionOf(Fig4Reference(), Vec2(0.0, 0.0), Vec2(-5.0, 2.0), o);
  EXPECT_DOUBLE_EQ(far.qdot.scale(0), 5.9);  // |q̇(0) − q̇_d(0)| = |−5 − 0.9|
  const SimulationResolution both = Coarser(r, far);
  EXPECT_DOUBLE_EQ(both.qdot.scale(0), 5.9);
  EXPECT_DOUBLE_EQ(both.qdot.scale(1), 2.0);
}

}  // namespace
}  // namespace tsm
