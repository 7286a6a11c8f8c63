#pragma once
// Shared fixture: the closed loop of the paper's Section 5 example, Fig. 4
// (see docs/paper.md, "The paper's Section 5 example").
//
// Plant = nominal = Hong2002TwoLink{m1 = 18.8, m2 = 13.2, g = 9.8};
// q_d = [0.6 sin 1.5t, sin 2t]; q0 = [3, 3], q̇0 = [0, 0];
// acceleration-level disturbance M0⁻¹(τ_d − F) = 3 sin t on both joints;
// continuous law k1 = k2 = 16, ρ = 0.2; surface β = 0.5, γ = 1.48;
// horizon 6 s; bands |q̃| ≤ 0.001, |q̃̇| ≤ 0.01 (misprint 3), |s| ≤ Δ = 0.00032
// (eq. 47).
#include <memory>
#include <utility>
#include <vector>

#include "support/test_vectors.h"
#include "tsm/control/reaching_laws/boundary_layer.h"
#include "tsm/control/reaching_laws/continuous.h"
#include "tsm/control/reaching_laws/discontinuous.h"
#include "tsm/control/tsm_controller.h"
#include "tsm/model/hong2002_two_link.h"
#include "tsm/reference/sinusoid_reference.h"
#include "tsm/sim/closed_loop.h"
#include "tsm/sim/disturbance.h"
#include "tsm/sim/metrics.h"
#include "tsm/sim/simulation_options.h"
#include "tsm/sim/simulator.h"

namespace tsm::test {

/// The 2-vector (a, b) (support/test_vectors.h's Vec2, under this fixture's short name).
inline Vec V2(double a, double b) { return Vec2(a, b); }

inline std::shared_ptr<const Manipulator> PaperPlant() {
  return std::make_shared<Hong2002TwoLink>(Hong2002Parameters{18.8, 13.2, 9.8});
}

/// q_d = [0.6 sin 1.5t, sin 2t] (docs/paper.md, Section 5 example).
inline std::shared_ptr<const Reference> PaperReference() {
  return std::make_shared<SinusoidReference>(
      V2(0.0, 0.0), std::vector<SinusoidTerm>{{V2(0.6, 1.0), V2(1.5, 2.0), V2(0.0, 0.0)}});
}

/// Fig. 4 reaching law: k1 = k2 = 16, ρ = 0.2.
inline std::shared_ptr<const ReachingLaw> Fig4Law() {
  return std::make_shared<ContinuousReaching>(
      ContinuousGains{V2(16.0, 16.0), V2(16.0, 16.0), V2(0.2, 0.2)});
}

/// Fig. 1 reaching law: k sign(s), k = 10.
inline std::shared_ptr<const ReachingLaw> Fig1Law() {
  return std::make_shared<DiscontinuousReaching>(V2(10.0, 10.0));
}

/// Fig. 2 reaching law: k sat(s/ε), k = 10, ε = 1.
inline std::shared_ptr<const ReachingLaw> Fig2Law() {
  return std::make_shared<BoundaryLayerReaching>(V2(10.0, 10.0), V2(1.0, 1.0));
}

/// Fig. 3 reaching law: k1 = 10, k2 = 30, ρ = 0.2.
inline std::shared_ptr<const ReachingLaw> Fig3Law() {
  return std::make_shared<ContinuousReaching>(
      ContinuousGains{V2(10.0, 10.0), V2(30.0, 30.0), V2(0.2, 0.2)});
}

/// The Section 5 loop with any law and β = 0.5; plant = nominal. Figs. 1–3
/// have no disturbance (`disturbed` = false); Fig. 4 has d = 3 sin t.
inline ClosedLoop PaperLoop(std::shared_ptr<const ReachingLaw> law, double gamma = 1.48,
                            bool disturbed = true) {
  const double beta = 0.5;
  ClosedLoop loop;
  loop.plant = PaperPlant();
  loop.torque_limit = TorqueLimit::None(2);
  loop.reference = PaperReference();
  loop.controller = std::make_shared<TsmController>(
      PaperPlant(), SlidingSurface(V2(beta, beta), V2(gamma, gamma)), std::move(law));
  loop.disturbance.level = DisturbanceLevel::kAcceleration;
  if (disturbed) {
    loop.disturbance.signals.push_back(
        std::make_shared<SinusoidDisturbance>(V2(3.0, 3.0), V2(1.0, 1.0), V2(0.0, 0.0)));
  }
  loop.q0 = V2(3.0, 3.0);
  loop.qdot0 = V2(0.0, 0.0);
  return loop;
}

/// The Fig. 4 loop.
inline ClosedLoop Fig4Loop(double gamma = 1.48) { return PaperLoop(Fig4Law(), gamma); }

/// Fig. 4 bands: |q̃| ≤ 0.001, |q̃̇| ≤ 0.01, |s| ≤ Δ = 0.00032.
inline MetricThresholds Fig4Thresholds() {
  MetricThresholds th;
  th.q_band = V2(0.001, 0.001);
  th.qdot_band = V2(0.01, 0.01);
  th.s_band = V2(0.00032, 0.00032);
  return th;
}

inline SimulationOptions ContinuousOptions(double dt = 1e-4,
                                           IntegratorMethod method = IntegratorMethod::kRk4) {
  SimulationOptions o;
  o.horizon = 6.0;
  o.implementation = Implementation::kContinuous;
  o.method = method;
  o.dt = dt;
  return o;
}

inline SimulationOptions SampledOptions(double rate_hz = 1000.0, double dt = 1e-3) {
  SimulationOptions o;
  o.horizon = 6.0;
  o.implementation = Implementation::kSampled;
  o.sample_rate_hz = rate_hz;
  o.dt = dt;
  return o;
}

struct Outcome {
  SimulationResult result;
  std::vector<JointMetrics> metrics;
};

/// One simulation with a MetricsAccumulator (plus any extra observers).
inline Outcome RunWithMetrics(const ClosedLoop& loop, const SimulationOptions& options,
                              const MetricThresholds& thresholds = Fig4Thresholds(),
                              std::vector<Observer*> extra = {}) {
  MetricsAccumulator acc(thresholds, loop.torque_limit, options.horizon);
  extra.push_back(&acc);
  Outcome out;
  out.result = Simulate(loop, options, extra);
  out.metrics = acc.Finish(out.result.ok());
  return out;
}

inline double ValueOr(const std::optional<double>& x, double fallback = -1.0) {
  return x ? *x : fallback;
}

}  // namespace tsm::test
