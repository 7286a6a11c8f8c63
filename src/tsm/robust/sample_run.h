#pragma once
// One Monte-Carlo sample run on every variant (controller × implementation)
// of a study, with common random numbers: all variants see the same plant,
// disturbance, initial state and noise of the sample.
#include <array>
#include <string>
#include <vector>

#include "tsm/robust/sampling.h"
#include "tsm/sim/metrics.h"
#include "tsm/sim/simulator.h"

namespace tsm {

/// One controller under one implementation.
struct Variant {
  std::string controller;      ///< e.g. "spec", or a gains file's name
  std::string implementation;  ///< e.g. "continuous", "sampled 1000 Hz"
  ClosedLoop loop;             ///< the spec's loop with this controller
  SimulationOptions options;
  MetricThresholds thresholds;

  std::string label() const { return controller + " / " + implementation; }
};

/// Signals whose envelopes a study reports.
enum EnvelopeSignal { kEnvelopeQError = 0, kEnvelopeQdotError = 1, kEnvelopeS = 2 };
inline constexpr int kEnvelopeSignals = 3;

/// Per joint and signal, max |x| over each of `bins` equal time bins of
/// [0, horizon] (the data of the envelope figures).
class EnvelopeTrace final : public Observer {
 public:
  EnvelopeTrace(int dof, int bins, double horizon);
  void Observe(const StepRecord& r) override;
  /// values()[joint][signal][bin].
  const std::vector<std::array<std::vector<double>, kEnvelopeSignals>>& values() const {
    return values_;
  }

 private:
  int bins_;
  double horizon_;
  std::vector<std::array<std::vector<double>, kEnvelopeSignals>> values_;
};

/// Max over the run of the lumped disturbance the controller sees,
/// |q̈ − M0⁻¹(τ_cmd − C0 q̇ − G0)| per joint (q̈ the simulation's own): the paper's M0⁻¹(τ_d − F) of
/// eq. (25) including the model error F of the sample's plant (and any
/// saturation deficit).
class LumpedDisturbanceMonitor final : public Observer {
 public:
  explicit LumpedDisturbanceMonitor(const ClosedLoop& loop);
  void Observe(const StepRecord& r) override;
  const Vec& max_abs() const { return max_abs_; }

 private:
  const ClosedLoop& loop_;
  std::unique_ptr<ManipulatorData> nominal_data_;  ///< the nominal model's workspace
  Vec max_abs_;
};

struct VariantOutcome {
  SimulationStatus status = SimulationStatus::kOk;
  std::vector<JointMetrics> joints;
  Vec max_lumped_disturbance;  ///< per joint [rad/s²]
  std::vector<std::array<std::vector<double>, kEnvelopeSignals>> envelope;
};

struct SampleOutcome {
  Sample sample;
  std::vector<VariantOutcome> variants;  ///< in the order of the variants
};

/// Runs sample `index` of the study on every variant. `recorders`, when
/// given, holds one extra observer per variant (e.g. a trajectory recorder
/// for a replay).
SampleOutcome RunSample(const std::vector<Variant>& variants, const SamplingConfig& config,
                        const Vec& bound, std::uint64_t seed, std::uint64_t index, int trace_bins,
                        const std::vector<Observer*>& recorders = {});

}  // namespace tsm
