#include "tsm/study/spec_simulation.h"

#include "tsm/control/law_registry.h"
#include "tsm/json/spec_error.h"
#include "tsm/robust/sampling.h"
#include "tsm/sim/trajectory.h"
#include "tsm/spec/design_spec.h"

namespace tsm {

Vec SBand(const ProblemSpec& spec) {
  if (spec.s_band) return *spec.s_band;
  Vec band = Vec::Constant(spec.dof, 1e-6);
  const ControllerSpec& c = spec.controller;
  const bool bounded = FindLaw(c.law)->paper_bounds_apply;  // Δ of eq. (33) is for (45)
  if (!bounded || !c.Find("k1") || !c.Find("k2") || !c.Find("rho")) return band;
  try {
    const Analysis a = Analyze(spec);
    for (int i = 0; i < spec.dof; ++i) {
      if (a.joints[i].bounds.delta > 0.0) band(i) = a.joints[i].bounds.delta;
    }
  } catch (const SpecError&) {
    // Margins invalid for the analytic bounds: keep the numerical floor.
  }
  return band;
}

MetricThresholds SpecThresholds(const ProblemSpec& spec) {
  return {spec.q_error, spec.qdot_error, SBand(spec), spec.final_window, spec.hf_cutoff_hz};
}

namespace {

SpecSimulation Run(const ProblemSpec& spec, const std::string& law, const ClosedLoop& loop,
                   const SimulationOptions& options, bool record,
                   const std::vector<Observer*>& extra) {
  SpecSimulation out;
  out.law = law;
  out.thresholds = SpecThresholds(spec);
  MetricsAccumulator metrics(out.thresholds, spec.torque_limit, options.horizon);
  TrajectoryRecorder recorder(spec.record_interval);
  std::vector<Observer*> observers = {&metrics};
  if (record) observers.push_back(&recorder);
  observers.insert(observers.end(), extra.begin(), extra.end());
  out.result = Simulate(loop, options, observers);
  out.time_resolution = options.ObservationInterval();
  out.joints = metrics.Finish(out.result.ok());
  if (record) out.trajectory = recorder.records();
  return out;
}

}  // namespace

SpecSimulation SimulateSpec(const ProblemSpec& spec, const std::string& law, bool record,
                            const SimulationOptions* override_options) {
  const std::string name = law.empty() ? spec.controller.law : law;
  const SimulationOptions& options = override_options ? *override_options : spec.simulation;
  return Run(spec, name, MakeClosedLoop(spec, name), options, record, {});
}

SpecSimulation SimulateSample(const ProblemSpec& spec, const Sample& sample, bool record,
                              const std::vector<Observer*>& extra) {
  const ClosedLoop base = MakeClosedLoop(spec, spec.controller.law);
  const std::shared_ptr<const Manipulator> plant = base.plant->WithScaledLinks(sample.link_factors);
  ClosedLoop loop = ApplySample(base, sample, plant);
  if (loop.engine) loop.engine = loop.engine->ForPlant(*plant);
  return Run(spec, spec.controller.law, loop, ApplySample(spec.simulation, sample), record, extra);
}

}  // namespace tsm
