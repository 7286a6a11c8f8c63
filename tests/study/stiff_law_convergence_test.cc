// The continuous-time torque metrics of a stiff non-Lipschitz law against a
// converged reference computed independently.
//
// Loop: problems/planar_2r_tune.json (planar 2R arm, quintic move,
// torque-level sinusoidal disturbance, nominal model 10 % light) with the
// task's best-known gains of reports/tuner/ when this test was written:
// ρ = 0.30 / 0.21, the stiffest continuous law in the repository
// (|dr/ds| = ρ k2 |s|^(ρ−1) is unbounded at s = 0).
//
// Reference: implicit (backward) Euler of the same equations, written out
// here (the planar arm's M, C, G in the Christoffel form, e.g. Spong,
// Hutchinson & Vidyasagar, Robot Modeling and Control, 2006, §7.4; the law of
// eqs. (13), (24), (45)), Newton's method on each step, torque evaluated at
// the accepted points, h = 2e-5. Implicit Euler is L-stable, so it follows the quasi-
// static equilibrium of the sliding variable instead of chattering around
// it; its RMS torques at h = 2e-5, 1e-5 and 1e-6 agree to 0.2 %
// (README, "Checked against an implicit reference"), a fifth of the tolerance held here. Explicit
// RK4 with the torque sampled at each step's start is not a reference: the stiffness exceeds its
// stability bound wherever s crosses 0, and the samples at the step starts of the resulting
// period-two chatter stay 13 % below the mean torque even at h = 1e-6 (same section).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/spec/problem_spec.h"
#include "tsm/study/spec_simulation.h"

namespace tsm {
namespace {

constexpr int kJoints = 2;
using Pair = std::array<double, kJoints>;
using State = std::array<double, 2 * kJoints>;  // q1, q2, q̇1, q̇2

// The gains (continuous_tsm, eqs. 13, 45).
constexpr Pair kK1 = {13.895081628554314, 44.609492895892906};
constexpr Pair kK2 = {120.20815869434169, 403.7928068092491};
constexpr Pair kRho = {0.295584795861876, 0.21035732794848602};
constexpr Pair kBeta = {1.9976886944544368, 0.3571792257478389};
constexpr Pair kGamma = {1.3123285283188737, 1.5601544369893228};

struct Arm {
  double l1, m1, m2, lc1, lc2, I1, I2, g;
};
// problems/planar_2r_tune.json: the plant and the controller's model.
constexpr Arm kPlant = {1.0, 10.0, 6.0, 0.5, 0.4, 0.83, 0.32, 9.81};
constexpr Arm kNominal = {1.0, 9.0, 5.4, 0.5, 0.4, 0.747, 0.288, 9.81};
constexpr Pair kTorqueLimit = {600.0, 300.0};
constexpr double kHorizon = 3.0, kMoveDuration = 2.0;
constexpr Pair kMove = {1.2, -0.8};

double Sig(double x, double a) {
  return x == 0.0 ? 0.0 : std::copysign(std::pow(std::fabs(x), a), x);
}

// M(q) and C(q, q̇) q̇ + G(q) of the planar arm, angles from the horizontal.
void Dynamics(const Arm& a, const State& x, double m[2][2], Pair& h) {
  const double c2 = std::cos(x[1]), s2 = std::sin(x[1]);
  const double m22 = a.m2 * a.lc2 * a.lc2 + a.I2;
  const double m12 = m22 + a.m2 * a.l1 * a.lc2 * c2;
  m[0][0] = a.m1 * a.lc1 * a.lc1 + a.I1 +
            a.m2 * (a.l1 * a.l1 + a.lc2 * a.lc2 + 2.0 * a.l1 * a.lc2 * c2) + a.I2;
  m[0][1] = m[1][0] = m12;
  m[1][1] = m22;
  const double k = -a.m2 * a.l1 * a.lc2 * s2;  // Christoffel coefficient
  const double c12 = std::cos(x[0] + x[1]);
  h[0] = k * x[3] * x[2] + k * (x[2] + x[3]) * x[3] +
         (a.m1 * a.lc1 + a.m2 * a.l1) * a.g * std::cos(x[0]) + a.m2 * a.lc2 * a.g * c12;
  h[1] = -k * x[2] * x[2] + a.m2 * a.lc2 * a.g * c12;
}

// The law's saturated torque at (t, x): eq. (24) on the nominal model.
Pair Torque(double t, const State& x) {
  const double u = std::min(t / kMoveDuration, 1.0);  // quintic q_d, zero rate at both ends
  const double p = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
  const double dp = u < 1.0 ? 30.0 * u * u * (1.0 - u) * (1.0 - u) / kMoveDuration : 0.0;
  const double ddp =
      u < 1.0 ? 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (kMoveDuration * kMoveDuration) : 0.0;
  Pair v;
  for (int i = 0; i < kJoints; ++i) {
    const double e = x[i] - p * kMove[i], edot = x[2 + i] - dp * kMove[i];
    const double s = e + kBeta[i] * Sig(edot, kGamma[i]);
    v[i] = ddp * kMove[i] - (kK1[i] * s + kK2[i] * Sig(s, kRho[i])) -
           Sig(edot, 2.0 - kGamma[i]) / (kBeta[i] * kGamma[i]);
  }
  double m[2][2];
  Pair h, tau;
  Dynamics(kNominal, x, m, h);
  for (int i = 0; i < kJoints; ++i) {
    tau[i] = std::clamp(m[i][0] * v[0] + m[i][1] * v[1] + h[i], -kTorqueLimit[i], kTorqueLimit[i]);
  }
  return tau;
}

// dx/dt of the closed loop, with the torque-level disturbance (5 sin 3t, 3 sin 5t).
State Rhs(double t, const State& x) {
  const Pair tau = Torque(t, x);
  double m[2][2];
  Pair h;
  Dynamics(kPlant, x, m, h);
  const double b0 = tau[0] + 5.0 * std::sin(3.0 * t) - h[0];
  const double b1 = tau[1] + 3.0 * std::sin(5.0 * t) - h[1];
  const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
  return {x[2], x[3], (m[1][1] * b0 - m[0][1] * b1) / det, (m[0][0] * b1 - m[1][0] * b0) / det};
}

// Solves A y = b (4 x 4, partial pivoting) in place; false when singular.
bool Solve(std::array<State, 4>& a, State& b) {
  for (int c = 0; c < 4; ++c) {
    int p = c;
    for (int r = c + 1; r < 4; ++r) {
      if (std::fabs(a[r][c]) > std::fabs(a[p][c])) p = r;
    }
    if (a[p][c] == 0.0) return false;
    std::swap(a[c], a[p]);
    std::swap(b[c], b[p]);
    for (int r = c + 1; r < 4; ++r) {
      const double f = a[r][c] / a[c][c];
      for (int k = c; k < 4; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int c = 3; c >= 0; --c) {
    for (int k = c + 1; k < 4; ++k) b[c] -= a[c][k] * b[k];
    b[c] /= a[c][c];
  }
  return true;
}

double Norm2(const State& r) { return r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]; }

// One backward-Euler step: y = x + h f(t + h, y) by damped Newton with a
// finite-difference Jacobian (the law is not differentiable at s = 0 or
// q̃̇ = 0), keeping the best iterate.
State ImplicitStep(const State& x, double t1, double h) {
  auto residual = [&](const State& y) {
    const State f = Rhs(t1, y);
    State r;
    for (int j = 0; j < 4; ++j) r[j] = y[j] - x[j] - h * f[j];
    return r;
  };
  const State f0 = Rhs(t1 - h, x);
  State y;
  for (int j = 0; j < 4; ++j) y[j] = x[j] + h * f0[j];  // explicit predictor
  State r = residual(y);
  double norm = Norm2(r);
  for (int it = 0; it < 15 && norm > 1e-26; ++it) {
    std::array<State, 4> jac;
    for (int c = 0; c < 4; ++c) {
      State yc = y;
      const double step = 1e-9 * (1.0 + std::fabs(y[c]));
      yc[c] += step;
      const State rc = residual(yc);
      for (int j = 0; j < 4; ++j) jac[j][c] = (rc[j] - r[j]) / step;
    }
    State delta = r;
    if (!Solve(jac, delta)) break;
    bool improved = false;
    for (double lambda = 1.0; lambda > 1e-6; lambda /= 2.0) {
      State trial;
      for (int j = 0; j < 4; ++j) trial[j] = y[j] - lambda * delta[j];
      const State rt = residual(trial);
      if (Norm2(rt) < norm) {
        y = trial;
        r = rt;
        norm = Norm2(rt);
        improved = true;
        break;
      }
    }
    if (!improved || Norm2(delta) < 1e-28) break;
  }
  return y;
}

struct TorqueFigures {
  Pair rms{}, peak{};
};

TorqueFigures ImplicitReference(double h) {
  State x = {0.1, -0.1, 0.0, 0.0};
  const long steps = std::lround(kHorizon / h);
  Pair sum2{};
  TorqueFigures out;
  for (long k = 0; k < steps; ++k) {
    const double t1 = (k + 1) * h;
    x = ImplicitStep(x, t1, h);
    const Pair tau = Torque(t1, x);
    for (int i = 0; i < kJoints; ++i) {
      sum2[i] += h * tau[i] * tau[i];
      out.peak[i] = std::max(out.peak[i], std::fabs(tau[i]));
    }
  }
  for (int i = 0; i < kJoints; ++i) out.rms[i] = std::sqrt(sum2[i] / kHorizon);
  return out;
}

ProblemSpec PlanarSpecWithGains() {
  nlohmann::json j = ReadJsonFile("problems/planar_2r_tune.json");
  j["controller"] = {{"law", "continuous_tsm"}, {"k1", kK1},      {"k2", kK2}, {"rho", kRho},
                     {"beta", kBeta},           {"gamma", kGamma}};
  return ParseProblemSpec(j, "problems/planar_2r_tune.json");
}

TEST(StiffLawConvergence, ContinuousRunMatchesImplicitReferenceWithinOnePercent) {
  const ProblemSpec spec = PlanarSpecWithGains();
  ASSERT_DOUBLE_EQ(spec.simulation.dt, 1e-4);  // the task's own step
  const SpecSimulation run = SimulateSpec(spec, "", false);
  ASSERT_TRUE(run.result.ok()) << run.result.message;

  const TorqueFigures ref = ImplicitReference(2e-5);
  for (int i = 0; i < kJoints; ++i) {
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    EXPECT_NEAR(run.joints[i].rms_torque, ref.rms[i], 0.01 * ref.rms[i]);
    EXPECT_NEAR(run.joints[i].peak_torque, ref.peak[i], 0.01 * ref.peak[i]);
  }
  std::printf("rms torque: run %.3f / %.3f, implicit Euler h=2e-5 %.3f / %.3f N·m\n",
              run.joints[0].rms_torque, run.joints[1].rms_torque, ref.rms[0], ref.rms[1]);
  std::printf("peak torque: run %.3f / %.3f, implicit Euler h=2e-5 %.3f / %.3f N·m\n",
              run.joints[0].peak_torque, run.joints[1].peak_torque, ref.peak[0], ref.peak[1]);
}

}  // namespace
}  // namespace tsm
