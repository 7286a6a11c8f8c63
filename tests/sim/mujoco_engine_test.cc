// Tests for MuJoCo as the plant engine (tsm/sim/mujoco_engine.h): MuJoCo's
// forward dynamics of a URDF equal orocos-kdl's (UrdfManipulator) at random
// states, with reflected actuator inertia and scaled links, also for links
// MuJoCo's compiler refuses (massless, failing the triangle inequality); a
// closed loop on either engine settles alike; bad inputs are refused;
// concurrent runs on one engine match serial ones; failure statuses hold.
#include "tsm/sim/mujoco_engine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "paper_example.h"
#include "support/expect_invalid.h"
#include "support/planar_urdf_loop.h"
#include "tsm/common/random.h"
#include "tsm/sim/trajectory.h"

namespace tsm {
namespace {

using test::V2;

const char* kPlanarUrdf = "robots/planar_2r.urdf";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A spatial 3R arm with rotated joint frames and inertial frames, a fixed
// bracket with mass in mid-chain, a massless link 1 (MuJoCo refuses it) and a
// link 2 whose principal inertias 0.066, 0.086, 0.0125 fail A + B >= C (so
// does MuJoCo), as the PUMA 560's links 1 and 3 do.
const char* kSpatialUrdf = R"(<?xml version="1.0"?>
<!-- a comment naming <robot> before the root -->
<robot name="spatial_3r">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.35"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.3 0.02 -0.05" rpy="0.3 -0.2 0.5"/>
      <mass value="17.4"/>
      <inertia ixx="0.066" ixy="0" ixz="0" iyy="0.086" iyz="0" izz="0.0125"/>
    </inertial>
  </link>
  <link name="bracket">
    <inertial>
      <origin xyz="0.05 0 0.01" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.006"/>
    </inertial>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="0 0.1 0.02" rpy="0.1 0.2 0.3"/>
      <mass value="4.8"/>
      <inertia ixx="0.3" ixy="0.01" ixz="-0.02" iyy="0.25" iyz="0.015" izz="0.12"/>
    </inertial>
  </link>
  <link name="tip"/>
  <joint name="joint1" type="continuous">
    <parent link="base"/> <child link="link1"/>
    <origin xyz="0 0 0.5" rpy="0 0 0.1"/> <axis xyz="0 0 1"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/> <child link="link2"/>
    <origin xyz="0 0.2 0" rpy="-1.5708 0 0"/> <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="100" velocity="5"/>
  </joint>
  <joint name="mount" type="fixed">
    <parent link="link2"/> <child link="bracket"/>
    <origin xyz="0.43 0 0" rpy="0 0.4 0"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="bracket"/> <child link="link3"/>
    <origin xyz="0.1 0 0.02" rpy="1.5708 0 0"/> <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="50" velocity="5"/>
  </joint>
  <joint name="tool" type="fixed">
    <parent link="link3"/> <child link="tip"/>
    <origin xyz="0 0.3 0" rpy="0 0 0"/>
  </joint>
</robot>
)";

// kSpatialUrdf with links 1 and 2 made acceptable to MuJoCo's compiler.
std::string ValidSpatialUrdf() {
  std::string xml = kSpatialUrdf;
  const auto replace = [&xml](const std::string& from, const std::string& to) {
    xml.replace(xml.find(from), from.size(), to);
  };
  replace(R"(<mass value="0"/>)", R"(<mass value="1.5"/>)");
  replace(R"(ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.35")",
          R"(ixx="0.2" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.35")");
  replace(R"(iyy="0.086")", R"(iyy="0.07")");
  return xml;
}

UrdfOptions SpatialOptions() {
  UrdfOptions o;
  o.base_link = "base";
  o.tip_link = "tip";
  return o;
}

// max |a − b| / (1 + max |b|)
double RelativeError(const Vec& a, const Vec& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

Vec Uniform(Rng& rng, int n, double lo, double hi) {
  Vec v(n);
  for (int i = 0; i < n; ++i) v(i) = rng.Uniform(lo, hi);
  return v;
}

const UrdfManipulator& AsUrdf(const Manipulator& m) {
  return dynamic_cast<const UrdfManipulator&>(m);
}

// The largest relative difference of MuJoCo's q̈ from KDL's at 1,000 random
// states and torques (and of the acceleration-level load from KDL's q̈ + a).
double LargestAccelerationDifference(const UrdfManipulator& model, const MujocoOptions& options) {
  const MujocoEngine engine(model, options);
  const std::unique_ptr<PlantStepper> stepper = engine.CreateStepper(options.timestep);
  const std::unique_ptr<ManipulatorData> data = model.CreateData();
  const int n = model.dof();
  Rng rng(2202);
  double largest = 0.0;
  Vec a = Vec::Zero(n);  // the stage force's acceleration-level part
  stepper->SetStageForce([&a](double, const Vec&, const Vec&, Vec&, Vec& acc) { acc += a; });
  for (int k = 0; k < 1000; ++k) {
    const Vec q = Uniform(rng, n, -M_PI, M_PI), qdot = Uniform(rng, n, -3.0, 3.0);
    const Vec tau = Uniform(rng, n, -100.0, 100.0);
    const Vec expected = model.ForwardDynamics(q, qdot, tau, *data);
    stepper->SetState(q, qdot);
    a.setZero();
    largest = std::max(largest, RelativeError(stepper->Load(0.0, tau), expected));
    a = Uniform(rng, n, -5.0, 5.0);
    largest = std::max(largest, RelativeError(stepper->Load(0.0, tau), expected + a));
  }
  return largest;
}

// ------------------------------------------- (1) open-loop forward dynamics

class MujocoDynamicsTest : public ::testing::TestWithParam<MujocoInertials> {
 protected:
  // kCompiled: no bounds, which would also raise the massless tip frame
  // that MuJoCo then lumps into link 2.
  MujocoOptions Options() const {
    MujocoOptions o;
    o.inertials = GetParam();
    if (o.inertials == MujocoInertials::kCompiled) o.bound_mass = o.bound_inertia = 0.0;
    return o;
  }
  // LargestAccelerationDifference, printed.
  static double Measured(const char* what, const UrdfManipulator& model,
                         const MujocoOptions& options) {
    const double d = LargestAccelerationDifference(model, options);
    std::printf("%s, %s inertials: max relative q̈ difference %.3g\n", what,
                options.inertials == MujocoInertials::kModel ? "model" : "compiled", d);
    return d;
  }
};

TEST_P(MujocoDynamicsTest, PlanarEqualsKdl) {
  const auto planar = UrdfManipulator::FromFile(kPlanarUrdf, test::PlanarUrdfOptions());
  EXPECT_LT(Measured("planar", *planar, Options()), 1e-9);
}

TEST_P(MujocoDynamicsTest, PlanarWithJointInertiaAndScaledLinksEqualsKdl) {
  UrdfOptions o = test::PlanarUrdfOptions();
  o.joint_inertia = V2(0.8, 0.3);
  const auto planar = UrdfManipulator::FromFile(kPlanarUrdf, o);
  EXPECT_LT(Measured("planar, joint inertia", *planar, Options()), 1e-9);
  const std::unique_ptr<Manipulator> scaled = planar->WithScaledLinks(V2(1.3, 0.7));
  const std::unique_ptr<Manipulator> twice = scaled->WithScaledLinks(V2(0.9, 2.0));
  EXPECT_LT(Measured("planar, scaled", AsUrdf(*scaled), Options()), 1e-9);
  EXPECT_LT(Measured("planar, scaled twice", AsUrdf(*twice), Options()), 1e-9);
}

// Rotated joint and inertial frames and a lumped fixed link: MuJoCo's own
// reading of the inertials (kCompiled) agrees with kdl_parser's to the
// accuracy of the principal axes MuJoCo's compiler finds (its full inertia
// of link 2 is 3e-8 kg·m² off; measured 3.2e-8 in q̈).
TEST_P(MujocoDynamicsTest, SpatialArmEqualsKdl) {
  UrdfOptions o = SpatialOptions();
  o.joint_inertia = Vec::Constant(3, 0.05);
  const auto arm = UrdfManipulator::FromString(ValidSpatialUrdf(), "spatial_3r", o);
  const double tolerance = GetParam() == MujocoInertials::kModel ? 1e-9 : 1e-7;
  EXPECT_LT(Measured("spatial_3r", *arm, Options()), tolerance);
  const std::unique_ptr<Manipulator> scaled = arm->WithScaledLinks(Vec::Constant(3, 1.2));
  EXPECT_LT(Measured("spatial_3r scaled", AsUrdf(*scaled), Options()), tolerance);
}

INSTANTIATE_TEST_SUITE_P(Inertials, MujocoDynamicsTest,
                         ::testing::Values(MujocoInertials::kModel, MujocoInertials::kCompiled),
                         [](const auto& info) {
                           return info.param == MujocoInertials::kModel ? "Model" : "Compiled";
                         });

// A massless link and one failing the triangle inequality compile with the
// bounds and balancing, and the model's inertials put back are KDL's exactly.
TEST(MujocoFallbackTest, RefusedLinksCompileAndKeepTheModelsInertials) {
  const auto arm = UrdfManipulator::FromString(kSpatialUrdf, "spatial_3r", SpatialOptions());
  const double d = LargestAccelerationDifference(*arm, MujocoOptions{});
  std::printf("spatial_3r, massless link, unbalanced link: max relative q̈ difference %.3g\n", d);
  EXPECT_LT(d, 1e-9);
  MujocoOptions compiled;
  compiled.inertials = MujocoInertials::kCompiled;  // balanced, bounded: another arm
  EXPECT_GT(LargestAccelerationDifference(*arm, compiled), 1e-3);
}

TEST(MujocoFallbackTest, WithoutTheFixesMuJoCoRefusesTheLinks) {
  const auto arm = UrdfManipulator::FromString(kSpatialUrdf, "spatial_3r", SpatialOptions());
  MujocoOptions unbalanced;
  unbalanced.balance_inertia = false;
  test::ExpectInvalid(
      [&] { MujocoEngine engine(*arm, unbalanced); }, "file",
      "spatial_3r: MuJoCo cannot compile it: Error: inertia must satisfy A + B >= C",
      test::Message::kStartsWithFieldHas);
  MujocoOptions unbounded;
  unbounded.bound_mass = 0.0;
  test::ExpectInvalid([&] { MujocoEngine engine(*arm, unbounded); }, "file",
                      "mass and inertia of moving bodies must be larger than mjMINVAL",
                      test::Message::kStartsWithFieldHas);
}

// ----------------------------------------------------- (2) the closed loop

void ExpectSettleAlike(const SimulationOptions& options, double timestep) {
  const test::PlanarUrdfLoop planar;
  const MetricThresholds bands = test::PlanarUrdfThresholds();
  const test::Outcome own = test::RunWithMetrics(planar.loop, options, bands);
  const test::Outcome mujoco = test::RunWithMetrics(planar.WithMujoco(timestep), options, bands);
  ASSERT_TRUE(own.result.ok()) << own.result.message;
  ASSERT_TRUE(mujoco.result.ok()) << mujoco.result.message;
  EXPECT_EQ(mujoco.result.steps, own.result.steps);
  const double resolution = options.ObservationInterval();
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    const JointMetrics &a = own.metrics[i], &b = mujoco.metrics[i];
    ASSERT_TRUE(a.settle_time_q && b.settle_time_q && a.settle_time_qdot && b.settle_time_qdot);
    EXPECT_LE(std::fabs(*a.settle_time_q - *b.settle_time_q), 2 * resolution + 1e-12)
        << *a.settle_time_q << " vs " << *b.settle_time_q;
    EXPECT_LE(std::fabs(*a.settle_time_qdot - *b.settle_time_qdot), 2 * resolution + 1e-12)
        << *a.settle_time_qdot << " vs " << *b.settle_time_qdot;
    EXPECT_NEAR(b.final_abs_q_error, a.final_abs_q_error, 0.01 * a.final_abs_q_error);
    EXPECT_NEAR(b.final_abs_qdot_error, a.final_abs_qdot_error, 0.01 * a.final_abs_qdot_error);
    EXPECT_NEAR(b.rms_torque, a.rms_torque, 1e-3 * a.rms_torque);
    std::printf("joint %d settle q %.4f / %.4f s, qdot %.4f / %.4f s; final |e| %.3g / %.3g\n",
                i + 1, *a.settle_time_q, *b.settle_time_q, *a.settle_time_qdot, *b.settle_time_qdot,
                a.final_abs_q_error, b.final_abs_q_error);
  }
}

TEST(MujocoClosedLoopTest, Sampled1kHzSettlesAsTheOwnIntegrator) {
  ExpectSettleAlike(test::SampledOptions(1000.0, 1e-3), 1e-3);
}

TEST(MujocoClosedLoopTest, ContinuousSettlesAsTheOwnIntegrator) {
  ExpectSettleAlike(test::ContinuousOptions(1e-4), 1e-4);
}

// A run whose step is not the engine's timestep steps a private copy of the
// model: bit for bit the run on an engine compiled with that step.
TEST(MujocoClosedLoopTest, AnotherStepEqualsAnEngineCompiledForIt) {
  const test::PlanarUrdfLoop planar;
  const SimulationOptions options = test::SampledOptions(1000.0, 5e-4);
  TrajectoryRecorder copied(0.1), compiled(0.1);
  ASSERT_TRUE(Simulate(planar.WithMujoco(1e-3), options, {&copied}).ok());
  ASSERT_TRUE(Simulate(planar.WithMujoco(5e-4), options, {&compiled}).ok());
  ASSERT_EQ(copied.records().size(), compiled.records().size());
  for (std::size_t k = 0; k < copied.records().size(); ++k) {
    EXPECT_EQ(copied.records()[k].q, compiled.records()[k].q);
    EXPECT_EQ(copied.records()[k].qddot, compiled.records()[k].qddot);
  }
}

// The observed q̈ is the engine's: the plant's forward dynamics at the
// observed state under the applied torque and the disturbance.
TEST(MujocoClosedLoopTest, ObservedAccelerationIsThePlants) {
  test::PlanarUrdfLoop planar;
  planar.loop.disturbance.level = DisturbanceLevel::kAcceleration;
  TrajectoryRecorder rec(0.25);
  ASSERT_TRUE(Simulate(planar.WithMujoco(1e-3), test::SampledOptions(), {&rec}).ok());
  ASSERT_GT(rec.records().size(), 20u);
  for (const StepRecord& r : rec.records()) {
    const Vec expected = planar.plant->ForwardDynamics(r.q, r.qdot, r.tau) + r.disturbance;
    EXPECT_LT(RelativeError(r.qddot, expected), 1e-9) << "t = " << r.t;
  }
}

// ------------------------------------------------------- (3) bad input

// A side branch through a revolute joint: locked, lumped into link 1, and
// MuJoCo simulates the same lumped bodies as KDL.
TEST(MujocoDynamicsOfLumpedBodies, ASideBranchIsLumpedOnBothEngines) {
  std::string xml = ReadFile(kPlanarUrdf);
  const std::string branch = R"(
  <link name="side"><inertial><origin xyz="0.1 0.2 0"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="side_joint" type="revolute"><parent link="link1"/><child link="side"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
  xml.replace(xml.rfind("</robot>"), 8, branch);
  UrdfOptions o = test::PlanarUrdfOptions();
  o.locked_positions["side_joint"] = 0.5;
  const auto arm = UrdfManipulator::FromString(xml, "branched.urdf", o);
  ASSERT_EQ(arm->dof(), 2);
  ASSERT_EQ(arm->urdf_chain().locked.size(), 1u);
  EXPECT_EQ(arm->urdf_chain().locked[0].body, "link1");
  const double d = LargestAccelerationDifference(*arm, MujocoOptions{});
  std::printf("planar with a locked side branch: max relative q̈ difference %.3g\n", d);
  EXPECT_LT(d, 1e-9);
}

TEST(MujocoBadInputTest, InvalidOptionsAreRefused) {
  const auto planar = UrdfManipulator::FromFile(kPlanarUrdf, test::PlanarUrdfOptions());
  MujocoOptions o;
  o.timestep = 0.0;
  test::ExpectInvalid([&] { MujocoEngine engine(*planar, o); }, "timestep",
                      "timestep: 0 must be finite and > 0");
  o = MujocoOptions{};
  o.bound_mass = -1.0;
  test::ExpectInvalid([&] { MujocoEngine engine(*planar, o); }, "bound_mass",
                      "bound_mass: -1 must be finite and >= 0");
}

TEST(MujocoBadInputTest, Dopri5CannotDriveTheEngine) {
  const test::PlanarUrdfLoop planar;
  test::ExpectInvalid(
      [&] {
        Simulate(planar.WithMujoco(1e-4), test::ContinuousOptions(1e-4, IntegratorMethod::kDopri5),
                 {});
      },
      "simulation.integrator.method",
      "simulation.integrator.method: dopri5 cannot drive the mujoco plant engine, which steps at "
      "a fixed h; use rk4 or the sampled implementation");
}

TEST(MujocoBadInputTest, AnEngineOfAnotherArmIsRefused) {
  test::PlanarUrdfLoop planar;
  const auto arm = UrdfManipulator::FromString(ValidSpatialUrdf(), "spatial_3r", SpatialOptions());
  planar.loop.engine = std::make_shared<MujocoEngine>(*arm);
  test::ExpectInvalid([&] { Simulate(planar.loop, test::SampledOptions(), {}); }, "engine",
                      "engine: the mujoco engine has 3 joints, the plant 2");
}

// A robustness sample's plant (scaled links, the same chain) gets a copy of
// the compiled model with its own inertials: the same q̈, bit for bit, as an
// engine compiled for it; another chain is compiled anew.
TEST(MujocoForPlantTest, AScaledPlantEqualsItsOwnCompilation) {
  UrdfOptions o = SpatialOptions();
  o.joint_inertia = Vec::Constant(3, 0.05);
  const auto arm = UrdfManipulator::FromString(ValidSpatialUrdf(), "spatial_3r", o);
  const std::unique_ptr<Manipulator> scaled = arm->WithScaledLinks(Vec::LinSpaced(3, 0.8, 1.3));
  for (const MujocoInertials inertials : {MujocoInertials::kModel, MujocoInertials::kCompiled}) {
    MujocoOptions options;
    options.inertials = inertials;
    const MujocoEngine base(*arm, options);
    const std::shared_ptr<const PlantEngine> copied = base.ForPlant(*scaled);
    const MujocoEngine compiled(AsUrdf(*scaled), options);
    const auto a = copied->CreateStepper(1e-3), b = compiled.CreateStepper(1e-3);
    Rng rng(7);
    for (int k = 0; k < 100; ++k) {
      const Vec q = Uniform(rng, 3, -M_PI, M_PI), qdot = Uniform(rng, 3, -3.0, 3.0);
      const Vec tau = Uniform(rng, 3, -20.0, 20.0);
      a->SetState(q, qdot);
      b->SetState(q, qdot);
      ASSERT_EQ(a->Load(0.0, tau), b->Load(0.0, tau)) << "q = " << q.transpose();
    }
    // Not vacuous: the base engine's arm is another.
    const auto c = base.CreateStepper(1e-3);
    c->SetState(Vec::Zero(3), Vec::Zero(3));
    a->SetState(Vec::Zero(3), Vec::Zero(3));
    EXPECT_NE(c->Load(0.0, Vec::Zero(3)), a->Load(0.0, Vec::Zero(3)));
  }
  const auto planar = UrdfManipulator::FromFile(kPlanarUrdf, test::PlanarUrdfOptions());
  const MujocoEngine spatial(*arm);
  EXPECT_EQ(spatial.ForPlant(*planar)->dof(), 2);
}

// ----------------------------------------------------- (4) thread safety

TEST(MujocoThreadTest, ConcurrentRunsOnOneEngineMatchSerial) {
  const test::PlanarUrdfLoop planar;
  const ClosedLoop loop = planar.WithMujoco(1e-3);
  SimulationOptions noisy = test::SampledOptions();
  noisy.noise_sigma_q = V2(1e-4, 1e-4);
  noisy.noise_seed = 7;
  for (const SimulationOptions& o : {test::SampledOptions(), noisy}) {
    auto run = [&](std::vector<StepRecord>& records) {
      TrajectoryRecorder rec(0.01);
      ASSERT_TRUE(Simulate(loop, o, {&rec}).ok());
      records = rec.records();
    };
    std::vector<StepRecord> serial, a, b;
    run(serial);
    std::thread ta([&] { run(a); }), tb([&] { run(b); });
    ta.join();
    tb.join();
    for (const std::vector<StepRecord>* r : {&a, &b}) {
      ASSERT_EQ(r->size(), serial.size());
      for (std::size_t k = 0; k < serial.size(); ++k) {
        EXPECT_EQ((*r)[k].q, serial[k].q);
        EXPECT_EQ((*r)[k].qdot, serial[k].qdot);
        EXPECT_EQ((*r)[k].tau, serial[k].tau);
        EXPECT_EQ((*r)[k].qddot, serial[k].qddot);
      }
    }
  }
}

// ------------------------------------------------- (5) failure statuses

/// NaN from t_bad on.
class PoisonSignal final : public DisturbanceSignal {
 public:
  explicit PoisonSignal(double t_bad) : t_bad_(t_bad) {}
  int dof() const override { return 2; }
  Vec Bound() const override { return Vec::Constant(2, std::numeric_limits<double>::infinity()); }

 protected:
  void DoEvaluate(double t, double* out) const override {
    out[0] = out[1] = t >= t_bad_ ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  }

 private:
  double t_bad_;
};

// MuJoCo's mj_step would reset the state at a value beyond 1e10 or NaN; the
// engine steps without those checks, so the simulator's statuses hold.
TEST(MujocoStatusTest, DivergenceNonFiniteAndStepLimitAreReported) {
  test::PlanarUrdfLoop planar;
  planar.loop.torque_limit = TorqueLimit::None(2);
  planar.loop.disturbance.signals = {std::make_shared<ConstantDisturbance>(V2(1e12, 1e12))};
  SimulationResult r = Simulate(planar.WithMujoco(1e-3), test::SampledOptions(), {});
  EXPECT_EQ(r.status, SimulationStatus::kDiverged) << r.message;

  planar.loop.disturbance.signals = {std::make_shared<PoisonSignal>(0.5)};
  r = Simulate(planar.WithMujoco(1e-3), test::SampledOptions(), {});
  EXPECT_EQ(r.status, SimulationStatus::kNonFinite) << r.message;
  EXPECT_NEAR(r.t_end, 0.5, 1.5e-3);

  planar.loop.disturbance.signals.clear();
  SimulationOptions few = test::SampledOptions();
  few.max_steps = 100;
  r = Simulate(planar.WithMujoco(1e-3), few, {});
  EXPECT_EQ(r.status, SimulationStatus::kStepLimit) << r.message;
}

}  // namespace
}  // namespace tsm
