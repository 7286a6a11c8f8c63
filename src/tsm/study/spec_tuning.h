#pragma once
// The single-objective tuning of a problem spec, as `tsm-tune SPEC.json`
// runs it: the search (tune/tuner.h), the spec's own controller evaluated
// the same way, and the sample-rate sweeps of both for the gains file.
#include <atomic>
#include <functional>
#include <optional>

#include "tsm/common/run_control.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/tuning_spec.h"
#include "tsm/study/falsifier.h"
#include "tsm/study/gains_file.h"

namespace tsm {

struct SpecTuningOptions
    : RunControl {  ///< stop: the search or the rate sweep; progress: (candidates, budget)
  std::function<void(int, int)> rate_progress;  ///< (rates done, to run)
  /// tuning.falsify: (evaluations done, budget) of each round's falsification.
  std::function<void(int, int)> falsify_progress;
  /// Sweep the sample rate of the answer and of the spec's own gains for the
  /// gains file (false: `rates` stays empty).
  bool sweep_rates = true;
};

struct SpecTuning {
  /// The setup of the last tuning: the spec's, with the scenarios the
  /// falsification rounds added (tuning.falsify).
  TuningSetup setup;
  TuningResult result;
  std::optional<Evaluation> baseline;  ///< the spec's own gains, when it has them
  GainsRates rates;                    ///< on success
  bool interrupted = false;            ///< in the search or the rate sweep
  std::vector<FalsifyRound> falsify_rounds;
};

/// The sample-rate sweeps of the tuned gains and the spec's own (README,
/// "tsm-tune rates").
GainsRates SweepGainsRates(const ProblemSpec& spec, const TuningSetup& setup, const Gains& tuned,
                           const std::atomic<bool>* stop,
                           const std::function<void(int, int)>& progress);

/// Tunes `spec` with `setup` (single-objective: setup.pareto empty). With
/// setup.falsify, each answer is falsified (on the deployment when there is
/// one, with the spec's robustness section) and the worst case found becomes
/// a tuning scenario ("falsified_R") for the next round, which starts from
/// that answer; the rounds end when the falsifier finds no violation or
/// after setup.falsify->rounds tunings.
SpecTuning TuneSpec(const ProblemSpec& spec, TuningSetup setup, const SpecTuningOptions& options);

}  // namespace tsm
