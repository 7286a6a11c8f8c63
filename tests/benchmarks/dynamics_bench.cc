// One dynamics call of tsm/model/rigid_body_dynamics.h against orocos-kdl, on the 6-joint
// PUMA 560 and the 7-joint Panda of robots/puma560.urdf and robots/panda.urdf (their joint
// origins and published inertials, copied into tests/support/random_chain.h; the test checks
// them against the URDFs), cycling through 64 random states:
//   BM_Rnea  — inverse dynamics τ = M q̈ + C q̇ + G   vs BM_KdlRne (ChainIdSolver_RNE::CartToJnt);
//   BM_Crba  — M(q)                                  vs BM_KdlMass (ChainDynParam::JntToMass);
//   BM_Aba   — forward dynamics q̈                    vs BM_KdlForward (JntToMass, an LLT solve on
//              the stack and CartToJnt at q̈ = 0 for C q̇ + G, as tsm::UrdfManipulator does).
// Run: build/tests/benchmarks/tsm_bench_dynamics --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <vector>

#include "support/random_chain.h"
#include "tsm/common/random.h"
#include "tsm/model/planar_2r.h"
#include "tsm/model/rigid_body_dynamics.h"
#include "tsm/model/urdf_manipulator.h"

namespace {

using tsm::Mat;
using tsm::RigidBodyChain;
using tsm::Vec;

enum class Arm { kPuma560, kPanda };

RigidBodyChain Chain(Arm arm) {
  return arm == Arm::kPuma560 ? tsm::test::Puma560Chain() : tsm::test::PandaChain();
}

// Random states of the arm, cycled through by every benchmark: KDL::Joint caches the rotation
// of its last q, so a loop at one state would time KDL without its sines and cosines.
struct State {
  Vec q, qd, qdd, tau;
};
constexpr int kStates = 64;

std::vector<State> RandomStates(int n) {
  tsm::Rng rng(2024);
  std::vector<State> states;
  for (int k = 0; k < kStates; ++k) {
    // A braced list evaluates left to right: q, q̇, q̈, τ in this order.
    states.push_back(State{tsm::test::RandomJointVec(rng, n, -3.0, 3.0),
                           tsm::test::RandomJointVec(rng, n, -2.0, 2.0),
                           tsm::test::RandomJointVec(rng, n, -5.0, 5.0),
                           tsm::test::RandomJointVec(rng, n, -20.0, 20.0)});
  }
  return states;
}

// Times `call(state, workspace, output)` cycling through the arm's random states.
template <class Output, class Call>
void Cycle(benchmark::State& state, Arm arm, Call call) {
  const RigidBodyChain chain = Chain(arm);
  const std::vector<State> states = RandomStates(chain.n);
  tsm::RigidBodyWorkspace<double> ws;
  Output out;
  int k = 0;
  for (auto _ : state) {
    call(chain, states[k++ % kStates], ws, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}

void BM_Rnea(benchmark::State& state, Arm arm) {
  Cycle<Vec>(state, arm, [](const RigidBodyChain& c, const State& s, auto& ws, Vec& tau) {
    tsm::Rnea(c, s.q, s.qd, s.qdd, ws, tau);
  });
}

void BM_Crba(benchmark::State& state, Arm arm) {
  Cycle<Mat>(state, arm, [](const RigidBodyChain& c, const State& s, auto& ws, Mat& m) {
    tsm::Crba(c, s.q, ws, m);
  });
}

void BM_Aba(benchmark::State& state, Arm arm) {
  Cycle<Vec>(state, arm, [](const RigidBodyChain& c, const State& s, auto& ws, Vec& qdd) {
    tsm::Aba(c, s.q, s.qd, s.tau, ws, qdd);
  });
}

// The same states as KDL arrays, and KDL's solvers and outputs, all built before the timed
// loop (no allocation in it but KDL's own).
struct Kdl {
  explicit Kdl(const RigidBodyChain& c)
      : chain(tsm::test::ToKdlChain(c)),
        dyn(chain, KDL::Vector(c.gravity.x(), c.gravity.y(), c.gravity.z())),
        rne(chain, KDL::Vector(c.gravity.x(), c.gravity.y(), c.gravity.z())),
        zero(c.n),
        out(c.n),
        h(c.n),
        wrenches(c.n, KDL::Wrench::Zero()) {
    for (const State& s : RandomStates(c.n)) {
      q.emplace_back(c.n);
      q.back().data = s.q;
      qd.emplace_back(c.n);
      qd.back().data = s.qd;
      qdd.emplace_back(c.n);
      qdd.back().data = s.qdd;
      tau.push_back(s.tau);
    }
  }
  KDL::Chain chain;  // before the solvers, which keep a reference to it
  KDL::ChainDynParam dyn;
  KDL::ChainIdSolver_RNE rne;
  std::vector<KDL::JntArray> q, qd, qdd;
  std::vector<Vec> tau;
  KDL::JntArray zero, out;
  KDL::JntSpaceInertiaMatrix h;
  KDL::Wrenches wrenches;
};

void BM_KdlRne(benchmark::State& state, Arm arm) {
  Kdl kdl(Chain(arm));
  int k = 0;
  for (auto _ : state) {
    const int s = k++ % kStates;
    kdl.rne.CartToJnt(kdl.q[s], kdl.qd[s], kdl.qdd[s], kdl.wrenches, kdl.out);
    benchmark::DoNotOptimize(kdl.out.data.data());
    benchmark::ClobberMemory();
  }
}

void BM_KdlMass(benchmark::State& state, Arm arm) {
  Kdl kdl(Chain(arm));
  int k = 0;
  for (auto _ : state) {
    kdl.dyn.JntToMass(kdl.q[k++ % kStates], kdl.h);
    benchmark::DoNotOptimize(kdl.h.data.data());
    benchmark::ClobberMemory();
  }
}

void BM_KdlForward(benchmark::State& state, Arm arm) {
  Kdl kdl(Chain(arm));
  Eigen::LLT<Mat> llt(static_cast<int>(kdl.zero.rows()));
  Vec qdd;
  int k = 0;
  for (auto _ : state) {
    const int s = k++ % kStates;
    kdl.dyn.JntToMass(kdl.q[s], kdl.h);
    llt.compute(Mat(kdl.h.data));
    kdl.rne.CartToJnt(kdl.q[s], kdl.qd[s], kdl.zero, kdl.wrenches, kdl.out);  // C q̇ + G
    qdd = llt.solve(kdl.tau[s] - Vec(kdl.out.data));
    benchmark::DoNotOptimize(qdd.data());
    benchmark::ClobberMemory();
  }
}

BENCHMARK_CAPTURE(BM_Rnea, puma560, Arm::kPuma560);
BENCHMARK_CAPTURE(BM_KdlRne, puma560, Arm::kPuma560);
BENCHMARK_CAPTURE(BM_Crba, puma560, Arm::kPuma560);
BENCHMARK_CAPTURE(BM_KdlMass, puma560, Arm::kPuma560);
BENCHMARK_CAPTURE(BM_Aba, puma560, Arm::kPuma560);
BENCHMARK_CAPTURE(BM_KdlForward, puma560, Arm::kPuma560);
BENCHMARK_CAPTURE(BM_Rnea, panda, Arm::kPanda);
BENCHMARK_CAPTURE(BM_KdlRne, panda, Arm::kPanda);
BENCHMARK_CAPTURE(BM_Crba, panda, Arm::kPanda);
BENCHMARK_CAPTURE(BM_KdlMass, panda, Arm::kPanda);
BENCHMARK_CAPTURE(BM_Aba, panda, Arm::kPanda);
BENCHMARK_CAPTURE(BM_KdlForward, panda, Arm::kPanda);

// The 2-joint arm: the closed form (tsm::Planar2R, 2 × 2 solve) against the
// URDF model of the same arm on the own algorithms, through the Manipulator
// interface the simulator calls.
template <class Call>
void Planar(benchmark::State& state, const tsm::Manipulator& model, Call call) {
  const std::vector<State> states = RandomStates(2);
  const auto data = model.CreateData();
  int k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(call(model, states[k++ % kStates], *data));
}
Vec Forward(const tsm::Manipulator& m, const State& s, tsm::ManipulatorData& d) {
  return m.ForwardDynamics(s.q, s.qd, s.tau, d);
}
Vec Inverse(const tsm::Manipulator& m, const State& s, tsm::ManipulatorData& d) {
  return m.InverseDynamics(s.q, s.qd, s.qdd, d);
}
const tsm::Planar2R& ClosedForm() {
  static const tsm::Planar2R model{tsm::Planar2RParameters{}};
  return model;
}
const tsm::UrdfManipulator& PlanarUrdf() {
  static const auto model = [] {
    tsm::UrdfOptions o{"base", "tip", Vec::Zero(3)};
    o.gravity(1) = -9.81;
    return tsm::UrdfManipulator::FromFile(TSM_SOURCE_DIR "/robots/planar_2r.urdf", o);
  }();
  return *model;
}
void BM_Planar2RClosedFormForward(benchmark::State& s) { Planar(s, ClosedForm(), Forward); }
void BM_Planar2RUrdfForward(benchmark::State& s) { Planar(s, PlanarUrdf(), Forward); }
void BM_Planar2RClosedFormInverse(benchmark::State& s) { Planar(s, ClosedForm(), Inverse); }
void BM_Planar2RUrdfInverse(benchmark::State& s) { Planar(s, PlanarUrdf(), Inverse); }
BENCHMARK(BM_Planar2RClosedFormForward);
BENCHMARK(BM_Planar2RUrdfForward);
BENCHMARK(BM_Planar2RClosedFormInverse);
BENCHMARK(BM_Planar2RUrdfInverse);

}  // namespace

BENCHMARK_MAIN();
