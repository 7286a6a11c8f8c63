#pragma once
// One closed-loop run of a problem spec, with its metrics, as the
// `simulate` command reports it.
#include <string>
#include <vector>

#include "tsm/robust/sampling.h"
#include "tsm/sim/metrics.h"
#include "tsm/sim/simulator.h"
#include "tsm/spec/problem_spec.h"

namespace tsm {

struct SpecSimulation {
  std::string law;
  SimulationResult result;
  MetricThresholds thresholds;
  double time_resolution = 0.0;  ///< observation interval [s]
  std::vector<JointMetrics> joints;
  std::vector<StepRecord> trajectory;  ///< empty unless recorded
};

/// The |s| band for reach times: specs.s_band if given, else Δ of eq. (33)
/// when the spec has the continuous law's gains and Δ > 0, else 1e-6.
Vec SBand(const ProblemSpec& spec);

/// The metric thresholds of the spec: its accuracy bands, SBand(spec), its
/// final window and high-frequency cutoff.
MetricThresholds SpecThresholds(const ProblemSpec& spec);

/// Simulates the spec with `law` (its own when empty). `record` keeps the
/// trajectory at spec.record_interval.
SpecSimulation SimulateSpec(const ProblemSpec& spec, const std::string& law, bool record,
                            const SimulationOptions* override_options = nullptr);

/// SimulateSpec with its own law under a drawn realisation of the uncertainty: the
/// plant's links scaled, the spec's disturbance replaced by the scenario's,
/// its initial offsets and (sampled) noise, as a robustness study applies a
/// sample. `extra` observers see the run too.
/// A scenario (robust/scenario.h) runs as ToSample(scenario).
SpecSimulation SimulateSample(const ProblemSpec& spec, const Sample& sample, bool record,
                              const std::vector<Observer*>& extra = {});

}  // namespace tsm
