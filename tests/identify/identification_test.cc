// Identification with a known truth: torques of a perturbed PUMA 560 and
// Panda (masses ±20 %, centres of mass moved, inertias scaled, rotor
// inertia, viscous and Coulomb friction) along a Fourier-series excitation,
// with Gaussian torque noise; the estimate, started from the unperturbed
// model, must predict the torque on a second, different trajectory to the
// noise level, recover the friction, and leave every body a rigid body.
// (A rotor inertia is not compared: J_1 adds to body 1's inertia about the
// first axis and only their sum is identifiable.)
#include "tsm/identify/identification.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "support/fourier_motion.h"
#include "support/random_chain.h"
#include "tsm/common/error.h"
#include "tsm/common/random.h"
#include "tsm/identify/inertial_parameters.h"
#include "tsm/identify/parameter_map.h"
#include "tsm/model/rigid_body_dynamics.h"

namespace tsm {
namespace {

using test::FourierMotion;

// The truth: every body perturbed, still a rigid body.
RigidBodyChain Perturbed(Rng& rng, RigidBodyChain c) {
  for (int i = 0; i < c.n; ++i) {
    c.mass[i] = std::max(c.mass[i], 0.5) * rng.Uniform(0.8, 1.2);
    c.com[i] += test::RandomVector(rng, -0.02, 0.02);
    c.inertia_com[i] =
        test::RandomInertia(rng, c.mass[i]) * 0.02 + c.inertia_com[i] * rng.Uniform(0.8, 1.2);
    c.rotor_inertia[i] = rng.Uniform(0.05, 0.5);
  }
  return c;
}

void SetTorques(const RigidBodyChain& truth, const Friction& friction, double noise, Rng& rng,
                MotionSamples& s) {
  RigidBodyWorkspace<double> ws;
  Vec tau;
  for (long k = 0; k < s.size(); ++k) {
    const Vec q = s.q.row(k).transpose(), qd = s.qdot.row(k).transpose();
    Rnea(truth, q, qd, Vec(s.qddot.row(k).transpose()), ws, tau);
    tau += friction.Torque(qd);
    for (int j = 0; j < truth.n; ++j) s.tau(k, j) = tau(j) + noise * rng.Normal();
  }
}

void CheckRecovers(const RigidBodyChain& prior, std::uint64_t seed) {
  Rng rng(seed);
  const int n = prior.n;
  const RigidBodyChain truth = Perturbed(rng, prior);
  Friction friction = Friction::None(n);
  for (int j = 0; j < n; ++j) {
    friction.viscous(j) = rng.Uniform(0.5, 3.0);
    friction.coulomb(j) = rng.Uniform(0.5, 2.0);
  }
  constexpr double kNoise = 0.05;  // [N·m], one standard deviation
  MotionSamples identify = FourierMotion(rng, n, 30.0, 200.0, 5);
  SetTorques(truth, friction, kNoise, rng, identify);
  MotionSamples validate = FourierMotion(rng, n, 20.0, 200.0, 4);
  SetTorques(truth, friction, kNoise, rng, validate);

  IdentificationOptions options;
  options.rotor_inertia = true;
  options.friction = FrictionColumns::kViscousCoulomb;
  const IdentificationResult r = Identify(prior, Friction::None(n), identify, options);
  EXPECT_TRUE(r.refined) << r.refine_summary;
  EXPECT_GT(r.condition_number, 1.0);
  EXPECT_FALSE(r.unidentifiable.empty());  // e.g. body 1's mass: no joint before it

  // What the data cannot see is the prior's: an unidentifiable parameter's
  // uncertainty is the prior's, no σ; friction the logs excite is the data's.
  for (const ParameterEstimate& p : r.parameters) {
    EXPECT_GE(p.prior_share, 0.0) << p.name;
    EXPECT_LE(p.prior_share, 1.0) << p.name;
    EXPECT_EQ(std::isnan(p.std_dev), !p.identifiable) << p.name;
    if (!p.identifiable) {
      EXPECT_GT(p.prior_share, 0.9) << p.name;
    } else if (p.name.find("viscous") != std::string::npos) {
      EXPECT_LT(p.prior_share, 0.01) << p.name;
    }
  }
  const ResidualStatistics before = TorqueResidual(prior, Friction::None(n), validate);
  const ResidualStatistics after = TorqueResidual(r.chain, r.friction, validate);
  std::printf("rank %d of %zu, condition %.1f, refinement: %s\n", r.rank, r.parameters.size(),
              r.condition_number, r.refine_summary.c_str());
  for (int j = 0; j < n; ++j) {
    std::printf("joint %d: validation RMS residual %.4f N·m (URDF as given: %.3f)\n", j + 1,
                after.rms(j), before.rms(j));
  }
  for (int j = 0; j < n; ++j) {
    SCOPED_TRACE("joint " + std::to_string(j + 1));
    EXPECT_LT(after.rms(j), 1.5 * kNoise) << "before: " << before.rms(j);
    EXPECT_NEAR(r.friction.viscous(j), friction.viscous(j), 0.05 * friction.viscous(j) + 0.02);
    EXPECT_NEAR(r.friction.coulomb(j), friction.coulomb(j), 0.05 * friction.coulomb(j) + 0.02);
    // A rigid body, up to rounding (the optimum may lie on the boundary of the set).
    const BodyParameters pi = BodyParametersOf(r.chain, j);
    EXPECT_GT(PseudoInertiaMinEigenvalue(pi), -1e-12 * pi.cwiseAbs().maxCoeff());
  }
}

TEST(IdentificationTest, RecoversAPerturbedPuma560) { CheckRecovers(test::Puma560Chain(), 1); }

TEST(IdentificationTest, RecoversAPerturbedPanda) { CheckRecovers(test::PandaChain(), 2); }

// Torques of `truth` plus viscous friction along a Fourier motion, with noise.
MotionSamples Logged(const RigidBodyChain& truth, const Friction& friction, Rng& rng,
                     double duration, int harmonics) {
  MotionSamples s = FourierMotion(rng, truth.n, duration, 200.0, harmonics);
  SetTorques(truth, friction, 0.05, rng, s);
  return s;
}

Friction ViscousOnly(int n) {
  Friction f = Friction::None(n);
  for (int j = 0; j < n; ++j) f.viscous(j) = 1.0 + 0.1 * j;
  return f;
}

TEST(IdentificationTest, LinkScalesOfTheUrdfAreRecovered) {
  Rng rng(6);
  const RigidBodyChain prior = test::PandaChain();
  RigidBodyChain truth = prior;
  const double scales[] = {1.2, 0.85, 1.1, 0.9, 1.15, 0.8, 1.05};
  for (int i = 0; i < truth.n; ++i) {  // as WithScaledLinks: m and I_c scaled, c kept
    truth.mass[i] *= scales[i];
    truth.inertia_com[i] *= scales[i];
  }
  const Friction friction = ViscousOnly(truth.n);
  const MotionSamples identify = Logged(truth, friction, rng, 30.0, 5);
  IdentificationOptions options;
  options.parameters = EstimatedParameters::kLinkScale;
  const IdentificationResult r = Identify(prior, Friction::None(prior.n), identify, options);
  ASSERT_EQ(r.parameters.size(), 7u + 14u);
  for (int i = 1; i < truth.n; ++i) {  // body 1's only identifiable effect is its tiny Izz
    EXPECT_EQ(r.parameters[i].name, "body " + std::to_string(i + 1) + " scale");
    EXPECT_NEAR(r.parameters[i].estimate, scales[i], 0.02) << r.parameters[i].name;
  }
  const ResidualStatistics after =
      TorqueResidual(r.chain, r.friction, Logged(truth, friction, rng, 20.0, 4));
  for (int j = 0; j < truth.n; ++j) EXPECT_LT(after.rms(j), 1.5 * 0.05) << "joint " << j + 1;
}

TEST(IdentificationTest, APayloadAtTheTipIsRecovered) {
  // A 2.5 kg body at the tip, centre of mass off the flange, with its own inertia; the tip
  // link's frame is the last body's moved by (R, t).
  Rng rng(9);
  const RigidBodyChain prior = test::Puma560Chain();
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.01, -0.02, 0.05);
  RigidBodyChain payload_body = prior;
  payload_body.mass[0] = 2.5;
  payload_body.com[0] = Eigen::Vector3d(0.02, 0.01, 0.08);
  payload_body.inertia_com[0] = test::RandomInertia(rng, 2.5) * 0.01;
  const BodyParameters payload = BodyParametersOf(payload_body, 0);  // in the tip frame
  RigidBodyChain truth = prior;
  const int last = prior.n - 1;
  SetBodyParameters(truth, last,
                    BodyParametersOf(prior, last) + TransformBodyParameters(payload, r, t));
  const Friction friction = ViscousOnly(truth.n);
  const MotionSamples identify = Logged(truth, friction, rng, 30.0, 5);
  IdentificationOptions options;
  options.parameters = EstimatedParameters::kPayload;
  options.tip_rotation = r;
  options.tip_translation = t;
  const IdentificationResult res = Identify(prior, Friction::None(prior.n), identify, options);
  EXPECT_EQ(res.parameters[0].name, "payload m");
  EXPECT_NEAR(res.parameters[0].estimate, 2.5, 0.05);
  for (int k = 1; k < 4; ++k) {  // the first moments m c in the tip frame [kg·m]
    EXPECT_NEAR(res.parameters[k].estimate, payload(k), 0.01) << res.parameters[k].name;
  }
  const ResidualStatistics after =
      TorqueResidual(res.chain, res.friction, Logged(truth, friction, rng, 20.0, 4));
  for (int j = 0; j < truth.n; ++j) EXPECT_LT(after.rms(j), 1.5 * 0.05) << "joint " << j + 1;
}

TEST(IdentificationTest, HuberLossResistsOutlierSamples) {
  // 2 % of the samples carry a 30 N·m spike on one joint (a sensor glitch); the
  // validation log is clean. Plain least squares is pulled by the spikes, Huber's
  // loss (c = 1.345) is not.
  Rng rng(14);
  const RigidBodyChain prior = test::PandaChain();
  const RigidBodyChain truth = Perturbed(rng, prior);
  const Friction friction = ViscousOnly(truth.n);
  MotionSamples identify = Logged(truth, friction, rng, 30.0, 5);
  for (long k = 0; k < identify.size(); ++k) {
    if (rng.Uniform() < 0.02) identify.tau(k, k % truth.n) += rng.Uniform() < 0.5 ? 30.0 : -30.0;
  }
  const MotionSamples validate = Logged(truth, friction, rng, 20.0, 4);
  IdentificationOptions options;
  options.rotor_inertia = true;
  const IdentificationResult plain = Identify(prior, Friction::None(prior.n), identify, options);
  options.huber_threshold = 1.345;
  const IdentificationResult robust = Identify(prior, Friction::None(prior.n), identify, options);
  const ResidualStatistics p = TorqueResidual(plain.chain, plain.friction, validate);
  const ResidualStatistics h = TorqueResidual(robust.chain, robust.friction, validate);
  std::printf("validation RMS, least squares / Huber [N·m]:");
  for (int j = 0; j < truth.n; ++j) std::printf(" %.3f/%.3f", p.rms(j), h.rms(j));
  std::printf("\n");
  EXPECT_GT(p.rms.maxCoeff(), 2.0 * 0.05);  // the spikes do bias least squares
  for (int j = 0; j < truth.n; ++j) EXPECT_LT(h.rms(j), 1.5 * 0.05) << "joint " << j + 1;
}

TEST(InertialParametersTest, TransformMatchesTheBodyExpressedInTheNewFrame) {
  // π in F moved to E (p_E = R p_F + t) against π built from the centre of mass and the
  // inertia expressed in E directly: c_E = R c + t, I_c,E = R I_c Rᵀ.
  Rng rng(12);
  for (int k = 0; k < 20; ++k) {
    RigidBodyChain c = test::RandomChain(rng, 1, false), e = c;
    const Eigen::Matrix3d r = test::RandomRotation(rng);
    const Eigen::Vector3d t = test::RandomVector(rng, -0.5, 0.5);
    e.com[0] = r * c.com[0] + t;
    e.inertia_com[0] = r * c.inertia_com[0] * r.transpose();
    const BodyParameters moved = TransformBodyParameters(BodyParametersOf(c, 0), r, t);
    EXPECT_TRUE(moved.isApprox(BodyParametersOf(e, 0), 1e-12)) << moved.transpose();
  }
}

TEST(IdentificationTest, TooFewSamplesIsAnError) {
  Rng rng(4);
  MotionSamples s = FourierMotion(rng, 6, 0.05, 200.0, 2);
  EXPECT_THROW(Identify(test::Puma560Chain(), Friction::None(6), s, {}), InvalidArgument);
}

}  // namespace
}  // namespace tsm
