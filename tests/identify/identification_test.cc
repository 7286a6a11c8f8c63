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

#include <cmath>
#include <cstdio>

#include "support/random_chain.h"
#include "tsm/common/error.h"
#include "tsm/common/random.h"
#include "tsm/identify/inertial_parameters.h"
#include "tsm/model/rigid_body_dynamics.h"

namespace tsm {
namespace {

// q_j(t) = Σ_l a_jl sin(l ω t) + b_jl cos(l ω t) (Swevers et al. 1997's finite
// Fourier series), random coefficients; analytic q̇, q̈.
MotionSamples FourierMotion(Rng& rng, int n, double duration, double rate, int harmonics) {
  const double omega = 2.0 * M_PI * 0.1;
  Eigen::MatrixXd a(n, harmonics), b(n, harmonics);
  for (int j = 0; j < n; ++j) {
    for (int l = 0; l < harmonics; ++l) {
      a(j, l) = rng.Uniform(-0.5, 0.5) / (l + 1);
      b(j, l) = rng.Uniform(-0.5, 0.5) / (l + 1);
    }
  }
  const long m = std::lround(duration * rate);
  MotionSamples s{Eigen::MatrixXd(m, n), Eigen::MatrixXd(m, n), Eigen::MatrixXd(m, n),
                  Eigen::MatrixXd::Zero(m, n)};
  for (long k = 0; k < m; ++k) {
    const double t = k / rate;
    for (int j = 0; j < n; ++j) {
      double q = 0.0, qd = 0.0, qdd = 0.0;
      for (int l = 0; l < harmonics; ++l) {
        const double w = (l + 1) * omega, sn = std::sin(w * t), cs = std::cos(w * t);
        q += a(j, l) * sn + b(j, l) * cs;
        qd += w * (a(j, l) * cs - b(j, l) * sn);
        qdd -= w * w * (a(j, l) * sn + b(j, l) * cs);
      }
      s.q(k, j) = q;
      s.qdot(k, j) = qd;
      s.qddot(k, j) = qdd;
    }
  }
  return s;
}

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

TEST(IdentificationTest, TooFewSamplesIsAnError) {
  Rng rng(4);
  MotionSamples s = FourierMotion(rng, 6, 0.05, 200.0, 2);
  EXPECT_THROW(Identify(test::Puma560Chain(), Friction::None(6), s, {}), InvalidArgument);
}

}  // namespace
}  // namespace tsm
