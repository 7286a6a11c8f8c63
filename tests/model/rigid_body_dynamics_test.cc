// Tests for the rigid-body dynamics of tsm/model/rigid_body_dynamics.h. The references:
// orocos-kdl (ChainDynParam, ChainIdSolver_RNE: an independent implementation) on random
// chains; closed forms (a pendulum; the planar elbow arm of Spong, Hutchinson & Vidyasagar,
// "Robot Modeling and Control", 2006, §7.4); identities of Lagrangian mechanics (ABA inverts
// RNEA, M is symmetric positive definite, q̇ᵀ(Ṁ − 2C)q̇ = 0, G = ∂V/∂q) checked by finite
// differences; central differences for the Jet derivatives; and the repository's URDF arms
// (robots/puma560.urdf, robots/panda.urdf through tsm::UrdfManipulator) for the hand-copied
// chains the benchmark uses.
#include "tsm/model/rigid_body_dynamics.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <memory>
#include <new>
#include <sstream>

#include "support/random_chain.h"
#include "tsm/common/random.h"
#include "tsm/model/urdf_manipulator.h"

// Heap allocations made by this test executable, to check that the dynamics calls make none.
// The replacements are not inlined: GCC would otherwise pair an inlined free with a call of
// operator new and warn of a mismatch.
static std::atomic<long> g_allocations{0};

[[gnu::noinline]] void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace tsm {
namespace {

// ‖a − b‖ / (1 + ‖b‖), Frobenius norms: b is the reference.
template <class A, class B>
double Rel(const A& a, const B& b) {
  return (a - b).norm() / (1.0 + b.norm());
}

Vec Zeros(int n) { return Vec::Zero(n); }

RigidBodyChain WithoutGravity(RigidBodyChain c) {
  c.gravity.setZero();
  return c;
}

RigidBodyChain WithoutRotors(RigidBodyChain c) {
  c.rotor_inertia.fill(0.0);
  return c;
}

Vec Rotors(const RigidBodyChain& c) {
  Vec j(c.n);
  for (int i = 0; i < c.n; ++i) j(i) = c.rotor_inertia[i];
  return j;
}

// The double-precision calls as functions of their inputs (a workspace per call: tests only).
Vec Tau(const RigidBodyChain& c, const Vec& q, const Vec& qd, const Vec& qdd) {
  RigidBodyWorkspace<double> ws;
  Vec tau;
  Rnea(c, q, qd, qdd, ws, tau);
  return tau;
}

Mat Inertia(const RigidBodyChain& c, const Vec& q) {
  RigidBodyWorkspace<double> ws;
  Mat m;
  Crba(c, q, ws, m);
  return m;
}

Vec Qdd(const RigidBodyChain& c, const Vec& q, const Vec& qd, const Vec& tau) {
  RigidBodyWorkspace<double> ws;
  Vec qdd;
  Aba(c, q, qd, tau, ws, qdd);
  return qdd;
}

// orocos-kdl's dynamics of the same chain (tests/support/random_chain.h builds it), with the
// rotor inertia J added by hand: M + diag J, and τ + J∘q̈.
class KdlDynamics {
 public:
  explicit KdlDynamics(const RigidBodyChain& c)
      : n_(c.n),
        rotors_(Rotors(c)),
        chain_(test::ToKdlChain(c)),
        dyn_(chain_, KDL::Vector(c.gravity.x(), c.gravity.y(), c.gravity.z())),
        rne_(chain_, KDL::Vector(c.gravity.x(), c.gravity.y(), c.gravity.z())),
        q_(n_),
        qd_(n_),
        qdd_(n_),
        out_(n_),
        h_(n_),
        wrenches_(n_, KDL::Wrench::Zero()) {}
  KdlDynamics(const KdlDynamics&) = delete;  // the solvers refer to chain_
  KdlDynamics& operator=(const KdlDynamics&) = delete;

  Mat M(const Vec& q) {
    Set(q_, q);
    EXPECT_GE(dyn_.JntToMass(q_, h_), 0);
    Mat m = h_.data;
    m.diagonal() += rotors_;
    return m;
  }
  Vec Coriolis(const Vec& q, const Vec& qd) {
    Set(q_, q);
    Set(qd_, qd);
    EXPECT_GE(dyn_.JntToCoriolis(q_, qd_, out_), 0);
    return out_.data;
  }
  Vec Gravity(const Vec& q) {
    Set(q_, q);
    EXPECT_GE(dyn_.JntToGravity(q_, out_), 0);
    return out_.data;
  }
  Vec Rne(const Vec& q, const Vec& qd, const Vec& qdd) {
    Set(q_, q);
    Set(qd_, qd);
    Set(qdd_, qdd);
    EXPECT_GE(rne_.CartToJnt(q_, qd_, qdd_, wrenches_, out_), 0);
    return out_.data + rotors_.cwiseProduct(qdd);
  }

 private:
  static void Set(KDL::JntArray& a, const Vec& v) { a.data = v; }
  int n_;
  Vec rotors_;
  KDL::Chain chain_;  // before the solvers, which keep a reference to it
  KDL::ChainDynParam dyn_;
  KDL::ChainIdSolver_RNE rne_;
  KDL::JntArray q_, qd_, qdd_, out_;
  KDL::JntSpaceInertiaMatrix h_;
  KDL::Wrenches wrenches_;
};

// 25 random chains of 3..7 joints with rotor inertia, 40 random states each (1,000 in all):
// M, C q̇, G and τ against KDL, and ABA's q̈ against M⁻¹ (τ − C q̇ − G) from KDL's M, C q̇, G.
TEST(RigidBodyDynamicsTest, MatchesOrocosKdlOnRandomChains) {
  Rng rng(20240611);
  double worst_m = 0, worst_c = 0, worst_g = 0, worst_tau = 0, worst_qdd = 0;
  int states = 0;
  for (int chain = 0; chain < 25; ++chain) {
    const int n = 3 + chain % 5;
    const RigidBodyChain model = test::RandomChain(rng, n, /*rotor=*/true);
    const RigidBodyChain no_gravity = WithoutGravity(model);
    KdlDynamics kdl(model);
    RigidBodyWorkspace<double> ws;
    for (int s = 0; s < 40; ++s, ++states) {
      const Vec q = test::RandomJointVec(rng, n, -M_PI, M_PI);
      const Vec qd = test::RandomJointVec(rng, n, -3.0, 3.0);
      const Vec qdd = test::RandomJointVec(rng, n, -10.0, 10.0);
      const Vec tau = test::RandomJointVec(rng, n, -30.0, 30.0);
      Mat m;
      Vec c, g, t, a;
      Crba(model, q, ws, m);
      Rnea(no_gravity, q, qd, Zeros(n), ws, c);  // C q̇ alone: no gravity, q̈ = 0
      Rnea(model, q, Zeros(n), Zeros(n), ws, g);
      Rnea(model, q, qd, qdd, ws, t);
      Aba(model, q, qd, tau, ws, a);
      const Mat m_kdl = kdl.M(q);
      const Vec c_kdl = kdl.Coriolis(q, qd);
      const Vec g_kdl = kdl.Gravity(q);
      const Vec a_kdl = m_kdl.llt().solve(tau - c_kdl - g_kdl);
      worst_m = std::max(worst_m, Rel(m, m_kdl));
      worst_c = std::max(worst_c, Rel(c, c_kdl));
      worst_g = std::max(worst_g, Rel(g, g_kdl));
      worst_tau = std::max(worst_tau, Rel(t, kdl.Rne(q, qd, qdd)));
      worst_qdd = std::max(worst_qdd, Rel(a, a_kdl));
    }
  }
  EXPECT_EQ(states, 1000);
  EXPECT_LE(worst_m, 1e-12);
  EXPECT_LE(worst_c, 1e-12);
  EXPECT_LE(worst_g, 1e-12);
  EXPECT_LE(worst_tau, 1e-12);
  EXPECT_LE(worst_qdd, 1e-12);
}

// A pendulum about x with its centre of mass l below the axis: M = I_xx + m l² (parallel
// axes), G = m g l sin q (V = −m g l cos q), no velocity term for one joint.
TEST(RigidBodyDynamicsTest, PendulumClosedForm) {
  const double m = 2.0, l = 0.7, ixx = 0.05, g = 9.81;
  RigidBodyChain c;
  c.n = 1;
  c.rotation[0].setIdentity();
  c.translation[0] = Eigen::Vector3d(0.1, -0.2, 1.0);  // where the pivot is does not matter
  c.axis[0] = Eigen::Vector3d::UnitX();
  c.mass[0] = m;
  c.com[0] = Eigen::Vector3d(0, 0, -l);
  c.inertia_com[0] = Eigen::Vector3d(ixx, 0.08, 0.03).asDiagonal();
  c.rotor_inertia[0] = 0.0;
  Rng rng(7);
  for (int k = 0; k < 20; ++k) {
    const Vec q = test::RandomJointVec(rng, 1, -M_PI, M_PI);
    const Vec qd = test::RandomJointVec(rng, 1, -3, 3);
    const Vec qdd = test::RandomJointVec(rng, 1, -10, 10);
    const double inertia = ixx + m * l * l;
    const double gravity = m * g * l * std::sin(q(0));
    EXPECT_NEAR(Inertia(c, q)(0, 0), inertia, 1e-14);
    EXPECT_NEAR(Tau(c, q, Zeros(1), Zeros(1))(0), gravity, 1e-13);
    EXPECT_NEAR(Tau(c, q, qd, qdd)(0), inertia * qdd(0) + gravity, 1e-12);
    const Vec tau = test::RandomJointVec(rng, 1, -20, 20);
    EXPECT_NEAR(Qdd(c, q, qd, tau)(0), (tau(0) - gravity) / inertia, 1e-12);
  }
}

// Spong, Hutchinson & Vidyasagar §7.4 (planar elbow manipulator): joints about z, gravity
// along −y, centres of mass on the links' x axes, I_k about the centre of mass.
//   M11 = m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 cos q2) + I1 + I2,
//   M12 = m2 (lc2² + l1 lc2 cos q2) + I2,  M22 = m2 lc2² + I2,
//   C q̇ = (h (2 q̇1 q̇2 + q̇2²), −h q̇1²) with h = −m2 l1 lc2 sin q2,
//   G = ((m1 lc1 + m2 l1) g cos q1 + m2 lc2 g cos(q1 + q2), m2 lc2 g cos(q1 + q2)).
TEST(RigidBodyDynamicsTest, PlanarElbowClosedForm) {
  const double l1 = 1.0, m1 = 10.0, m2 = 6.0, lc1 = 0.5, lc2 = 0.4, i1 = 0.83, i2 = 0.32;
  const double g = 9.81;
  RigidBodyChain c;
  c.n = 2;
  c.gravity = Eigen::Vector3d(0, -g, 0);
  for (int i = 0; i < 2; ++i) {
    c.rotation[i].setIdentity();
    c.axis[i] = Eigen::Vector3d::UnitZ();
    c.rotor_inertia[i] = 0.0;
  }
  c.translation[0].setZero();
  c.translation[1] = Eigen::Vector3d(l1, 0, 0);
  c.mass = {m1, m2};
  c.com[0] = Eigen::Vector3d(lc1, 0, 0);
  c.com[1] = Eigen::Vector3d(lc2, 0, 0);
  // The x and y moments do not enter the planar dynamics; they are set, not zero, to show it.
  c.inertia_com[0] = Eigen::Vector3d(0.1, 0.7, i1).asDiagonal();
  c.inertia_com[1] = Eigen::Vector3d(0.05, 0.3, i2).asDiagonal();
  const RigidBodyChain no_gravity = WithoutGravity(c);
  Rng rng(11);
  for (int k = 0; k < 20; ++k) {
    const Vec q = test::RandomJointVec(rng, 2, -M_PI, M_PI);
    const Vec qd = test::RandomJointVec(rng, 2, -3, 3);
    const double c2 = std::cos(q(1)), h = -m2 * l1 * lc2 * std::sin(q(1));
    Mat m(2, 2);
    m(0, 0) = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + i1 + i2;
    m(0, 1) = m(1, 0) = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
    m(1, 1) = m2 * lc2 * lc2 + i2;
    Vec cq(2), gq(2);
    cq << h * (2 * qd(0) * qd(1) + qd(1) * qd(1)), -h * qd(0) * qd(0);
    gq << (m1 * lc1 + m2 * l1) * g * std::cos(q(0)) + m2 * lc2 * g * std::cos(q(0) + q(1)),
        m2 * lc2 * g * std::cos(q(0) + q(1));
    EXPECT_LE(Rel(Inertia(c, q), m), 1e-14);
    EXPECT_LE(Rel(Tau(c, q, Zeros(2), Zeros(2)), gq), 1e-14);
    EXPECT_LE(Rel(Tau(no_gravity, q, qd, Zeros(2)), cq), 1e-14);
    const Vec tau = test::RandomJointVec(rng, 2, -50, 50);
    EXPECT_LE(Rel(Qdd(c, q, qd, tau), Vec(m.llt().solve(tau - cq - gq))), 1e-13);
  }
}

// Identities that hold for any chain, on random 7-joint chains with rotor inertia.
class RigidBodyIdentityTest : public ::testing::Test {
 protected:
  static constexpr int kChains = 5;
  static constexpr int kStates = 20;
  Rng rng_{4242};
};

// q̈ = ABA(q, q̇, RNEA(q, q̇, q̈)); M = CRBA is symmetric (exactly) and positive definite; its
// columns are RNEA(q, 0, e_j) − G.
TEST_F(RigidBodyIdentityTest, AbaInvertsRneaAndCrbaIsSpd) {
  for (int k = 0; k < kChains; ++k) {
    const RigidBodyChain c = test::RandomChain(rng_, 7, /*rotor=*/true);
    for (int s = 0; s < kStates; ++s) {
      const Vec q = test::RandomJointVec(rng_, 7, -M_PI, M_PI);
      const Vec qd = test::RandomJointVec(rng_, 7, -3, 3);
      const Vec qdd = test::RandomJointVec(rng_, 7, -10, 10);
      EXPECT_LE(Rel(Qdd(c, q, qd, Tau(c, q, qd, qdd)), qdd), 1e-12);
      const Mat m = Inertia(c, q);
      EXPECT_EQ(m, m.transpose());
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat>(m).eigenvalues().minCoeff(), 0.0);
      const Vec g = Tau(c, q, Zeros(7), Zeros(7));
      for (int j = 0; j < 7; ++j) {
        EXPECT_LE(Rel(Vec(Tau(c, q, Zeros(7), Vec::Unit(7, j)) - g), Vec(m.col(j))), 1e-13);
      }
    }
  }
}

// The power balance d/dt (½ q̇ᵀ M q̇) = q̇ᵀ (τ − G) means q̇ᵀ (Ṁ − 2C) q̇ = 0 for the Coriolis
// vector C q̇ whatever the C matrix. Ṁ = dM/dt along q̇ by central differences.
TEST_F(RigidBodyIdentityTest, CoriolisIsPowerFree) {
  const double h = 1e-6;
  for (int k = 0; k < kChains; ++k) {
    const RigidBodyChain c = test::RandomChain(rng_, 7, /*rotor=*/true);
    const RigidBodyChain no_gravity = WithoutGravity(c);
    for (int s = 0; s < kStates; ++s) {
      const Vec q = test::RandomJointVec(rng_, 7, -M_PI, M_PI);
      const Vec qd = test::RandomJointVec(rng_, 7, -3, 3);
      const Mat m_dot = (Inertia(c, q + h * qd) - Inertia(c, q - h * qd)) / (2 * h);
      const double quad_m_dot = qd.dot(m_dot * qd);
      const double quad_c = qd.dot(Tau(no_gravity, q, qd, Zeros(7)));
      EXPECT_NEAR(quad_m_dot, 2 * quad_c, 1e-6 * (1 + std::abs(quad_m_dot)));
    }
  }
}

// The potential energy V = −Σ m_i gᵀ p_i from forward kinematics in RigidBodyChain's stated
// convention (body i = (rotation_i, translation_i) ∘ Rot(axis_i, q_i) in its parent), and
// G = ∂V/∂q by central differences: this checks the joint convention itself, which the KDL
// comparison takes from the same hand-written mapping.
double PotentialEnergy(const RigidBodyChain& c, const Vec& q) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double v = 0.0;
  for (int i = 0; i < c.n; ++i) {
    Eigen::Isometry3d joint = Eigen::Isometry3d::Identity();
    joint.linear() = c.rotation[i] * Eigen::AngleAxisd(q(i), c.axis[i]).toRotationMatrix();
    joint.translation() = c.translation[i];
    pose = pose * joint;
    v -= c.mass[i] * c.gravity.dot(pose * c.com[i]);
  }
  return v;
}

TEST_F(RigidBodyIdentityTest, GravityIsTheGradientOfThePotential) {
  const double h = 1e-6;
  for (int k = 0; k < kChains; ++k) {
    const RigidBodyChain c = test::RandomChain(rng_, 7, /*rotor=*/false);
    for (int s = 0; s < kStates; ++s) {
      const Vec q = test::RandomJointVec(rng_, 7, -M_PI, M_PI);
      Vec grad(7);
      for (int j = 0; j < 7; ++j) {
        const Vec step = h * Vec::Unit(7, j);
        grad(j) = (PotentialEnergy(c, q + step) - PotentialEnergy(c, q - step)) / (2 * h);
      }
      EXPECT_LE(Rel(Tau(c, q, Zeros(7), Zeros(7)), grad), 1e-6);
    }
  }
}

// The rotor inertia J adds J∘q̈ to τ and J to M's diagonal, and nothing else; ABA solves
// (M + diag J) q̈ = τ − C q̇ − G.
TEST(RigidBodyDynamicsTest, RotorInertiaTerm) {
  Rng rng(99);
  for (int k = 0; k < 10; ++k) {
    const RigidBodyChain c = test::RandomChain(rng, 3 + k % 5, /*rotor=*/true);
    const RigidBodyChain bare = WithoutRotors(c);
    const int n = c.n;
    const Vec j = Rotors(c);
    const Vec q = test::RandomJointVec(rng, n, -M_PI, M_PI);
    const Vec qd = test::RandomJointVec(rng, n, -3, 3);
    const Vec qdd = test::RandomJointVec(rng, n, -10, 10);
    const Vec tau = Tau(c, q, qd, qdd);
    EXPECT_LE(Rel(tau, Vec(Tau(bare, q, qd, qdd) + j.cwiseProduct(qdd))), 1e-15);
    Mat with = Inertia(c, q);
    const Mat without = Inertia(bare, q);
    EXPECT_LE(Rel(Vec(with.diagonal()), Vec(without.diagonal() + j)), 1e-15);
    with.diagonal() = without.diagonal();
    EXPECT_EQ(with, without);
    const Vec bias = Tau(c, q, qd, Zeros(n));
    EXPECT_LE(Rel(Qdd(c, q, qd, tau), Vec(Inertia(c, q).llt().solve(tau - bias))), 1e-12);
  }
}

// Automatic derivatives: RNEA, CRBA and ABA instantiated with ceres::Jet. The derivatives must
// match central differences of the double versions (step 1e-6), and the Jets' values the
// double results.
using Jet = ceres::Jet<double, kMaxDof>;

VecS<Jet> Seeded(const Vec& x) {
  VecS<Jet> out(x.size());
  for (int i = 0; i < x.size(); ++i) out(i) = Jet(x(i), i);
  return out;
}

VecS<Jet> Constant(const Vec& x) {
  VecS<Jet> out(x.size());
  for (int i = 0; i < x.size(); ++i) out(i) = Jet(x(i));
  return out;
}

Vec Values(const VecS<Jet>& y) {
  Vec out(y.size());
  for (int i = 0; i < y.size(); ++i) out(i) = y(i).a;
  return out;
}

Mat Jacobian(const VecS<Jet>& y, int n) {
  Mat out(y.size(), n);
  for (int i = 0; i < y.size(); ++i) out.row(i) = y(i).v.head(n).transpose();
  return out;
}

Mat CentralDifferences(const std::function<Vec(const Vec&)>& f, const Vec& x) {
  const double h = 1e-6;
  const int n = static_cast<int>(x.size());
  Mat out(n, n);
  for (int j = 0; j < n; ++j) {
    const Vec step = h * Vec::Unit(n, j);
    out.col(j) = (f(x + step) - f(x - step)) / (2 * h);
  }
  return out;
}

TEST(RigidBodyDynamicsTest, JetDerivativesMatchCentralDifferences) {
  Rng rng(31337);
  const RigidBodyChain c = test::RandomChain(rng, 7, /*rotor=*/true);
  RigidBodyWorkspace<Jet> ws;
  for (int s = 0; s < 5; ++s) {
    const Vec q = test::RandomJointVec(rng, 7, -M_PI, M_PI);
    const Vec qd = test::RandomJointVec(rng, 7, -3, 3);
    const Vec qdd = test::RandomJointVec(rng, 7, -10, 10);
    const Vec tau = test::RandomJointVec(rng, 7, -30, 30);
    VecS<Jet> out;
    // ∂τ/∂q.
    Rnea(c, Seeded(q), Constant(qd), Constant(qdd), ws, out);
    EXPECT_LE(Rel(Values(out), Tau(c, q, qd, qdd)), 1e-15);
    const Mat dtau_dq = CentralDifferences([&](const Vec& x) { return Tau(c, x, qd, qdd); }, q);
    EXPECT_LE(Rel(Jacobian(out, 7), dtau_dq), 1e-6);
    // ∂τ/∂q̇.
    Rnea(c, Constant(q), Seeded(qd), Constant(qdd), ws, out);
    const Mat dtau_dqd = CentralDifferences([&](const Vec& x) { return Tau(c, q, x, qdd); }, qd);
    EXPECT_LE(Rel(Jacobian(out, 7), dtau_dqd), 1e-6);
    // ∂τ/∂q̈ = M (+ diag J), exactly: τ is linear in q̈.
    Rnea(c, Constant(q), Constant(qd), Seeded(qdd), ws, out);
    EXPECT_LE(Rel(Jacobian(out, 7), Inertia(c, q)), 1e-13);
    // ∂q̈/∂q from ABA.
    Aba(c, Seeded(q), Constant(qd), Constant(tau), ws, out);
    EXPECT_LE(Rel(Values(out), Qdd(c, q, qd, tau)), 1e-15);
    const Mat dqdd_dq = CentralDifferences([&](const Vec& x) { return Qdd(c, x, qd, tau); }, q);
    EXPECT_LE(Rel(Jacobian(out, 7), dqdd_dq), 1e-6);
    // ∂q̈/∂τ = M⁻¹, against the inverse of CRBA's M.
    Aba(c, Constant(q), Constant(qd), Seeded(tau), ws, out);
    EXPECT_LE(Rel(Jacobian(out, 7), Mat(Inertia(c, q).inverse())), 1e-12);
    // ∂M_ij/∂q_k from CRBA, one column of M at a time.
    MatS<Jet> m;
    Crba(c, Seeded(q), ws, m);
    for (int j = 0; j < 7; ++j) {
      const Mat dm_dq =
          CentralDifferences([&](const Vec& x) { return Vec(Inertia(c, x).col(j)); }, q);
      EXPECT_LE(Rel(Jacobian(VecS<Jet>(m.col(j)), 7), dm_dq), 1e-6);
    }
  }
}

// The calls run in the caller's workspace and write fixed-capacity vectors: no heap.
TEST(RigidBodyDynamicsTest, CallsDoNotAllocate) {
  Rng rng(5);
  const RigidBodyChain c = test::RandomChain(rng, 7, /*rotor=*/true);
  const Vec q = test::RandomJointVec(rng, 7, -M_PI, M_PI);
  const Vec qd = test::RandomJointVec(rng, 7, -3, 3);
  const Vec qdd = test::RandomJointVec(rng, 7, -10, 10);
  RigidBodyWorkspace<double> ws;
  Vec tau, a;
  Mat m;
  const long before = g_allocations.load();
  Rnea(c, q, qd, qdd, ws, tau);
  Crba(c, q, ws, m);
  Aba(c, q, qd, tau, ws, a);
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_LE(Rel(a, qdd), 1e-12);
  const auto jet_ws = std::make_unique<RigidBodyWorkspace<Jet>>();
  const VecS<Jet> jq = Seeded(q), jqd = Constant(qd), jqdd = Constant(qdd);
  VecS<Jet> jtau;
  const long before_jet = g_allocations.load();
  Rnea(c, jq, jqd, jqdd, *jet_ws, jtau);
  EXPECT_EQ(g_allocations.load(), before_jet);
}

// The hand-copied arms of the benchmark (tests/support/random_chain.h) are the repository's
// URDFs: their M, G and τ equal those of UrdfManipulator (orocos-kdl through kdl_parser).
// `without` names a link whose <inertial> is dropped first (the Panda's hand,
// which hangs past panda_link8 and would be lumped in).
void ExpectSameAsUrdf(const RigidBodyChain& c, const char* path, const char* base, const char* tip,
                      const std::string& without = "") {
  UrdfOptions options;
  options.base_link = base;
  options.tip_link = tip;
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  if (!without.empty()) {
    const std::size_t at = xml.find("<link name=\"" + without + "\">");
    ASSERT_NE(at, std::string::npos);
    xml.replace(at, xml.find("</link>", at) + 7 - at, "<link name=\"" + without + "\"/>");
  }
  const std::unique_ptr<UrdfManipulator> urdf = UrdfManipulator::FromString(xml, path, options);
  ASSERT_EQ(urdf->dof(), c.n);
  Rng rng(3);
  for (int s = 0; s < 20; ++s) {
    const Vec q = test::RandomJointVec(rng, c.n, -M_PI, M_PI);
    const Vec qd = test::RandomJointVec(rng, c.n, -2, 2);
    const Vec qdd = test::RandomJointVec(rng, c.n, -5, 5);
    EXPECT_LE(Rel(Inertia(c, q), urdf->M(q)), 1e-12) << path;
    EXPECT_LE(Rel(Tau(c, q, Zeros(c.n), Zeros(c.n)), urdf->G(q)), 1e-12) << path;
    EXPECT_LE(Rel(Tau(c, q, qd, qdd), urdf->InverseDynamics(q, qd, qdd)), 1e-12) << path;
  }
}

TEST(RigidBodyDynamicsTest, BenchmarkArmsAreTheRepositoryUrdfs) {
  ExpectSameAsUrdf(test::Puma560Chain(), "robots/puma560.urdf", "base_link", "tool");
  ExpectSameAsUrdf(test::PandaChain(), "robots/panda.urdf", "panda_link0", "panda_link8",
                   "panda_hand");
}

}  // namespace
}  // namespace tsm
